#pragma once
// What happens to a real particle that leaves the box during a step: wrapped back in through a
// periodic face, or reflected specularly at a wall. With mirror ghosts the viscosity should stop
// particles before a wall; reflection is the safety net, and its count is a diagnostic (a run
// that needs it often has too large a time step or too weak a viscosity).

#include <cstddef>

#include <shockbench/solver/boundaries/box_faces.hpp>
#include <shockbench/solver/core/box.hpp>
#include <shockbench/solver/core/particle_set.hpp>

namespace shockbench::solver {

// Maps positions of the real particles [0, n_real) into [lo, hi) along the periodic axes of
// `box` (Box::wrap). Returns how many particles moved.
template <int Dim>
std::size_t wrap_periodic(ParticleSet<Dim>& particles, std::size_t n_real, const Box<Dim>& box);

// For each real particle beyond a wall face: position mirrored back inside (x -> 2 face - x) and
// the velocity component normal to that face reversed. Returns the number of reflections (a
// particle beyond two walls counts twice). Throws std::runtime_error naming the particle if it is
// still outside after one reflection (it moved more than a box length in one step).
template <int Dim>
std::size_t reflect_at_walls(ParticleSet<Dim>& particles, std::size_t n_real,
                             const BoxFaces<Dim>& spec);

}  // namespace shockbench::solver
