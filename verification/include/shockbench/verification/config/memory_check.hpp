#pragma once
// A run that cannot fit in memory is refused before it allocates: its particle count, times a
// per-particle footprint, against the memory the machine has available (or Run:memory_limit).

#include <cstddef>

namespace shockbench::verification {

inline constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;

// Bytes a particle costs a run of this dimension, fields and neighbour lists together: an upper
// estimate, since the check only has to refuse what cannot fit.
double bytes_per_particle(int dim);

// MemAvailable of /proc/meminfo, else the physical memory; 0 when neither can be read.
double available_memory_bytes();

// Throws ParameterError naming the particle count, the memory they need and the memory allowed
// when particles * bytes_per_particle(dim) exceeds limit_bytes (> 0), or when the count is not
// finite.
void check_memory(double particles, int dim, double limit_bytes);

}  // namespace shockbench::verification
