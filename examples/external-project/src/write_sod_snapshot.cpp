// Writes the exact Sod solution at t = 0.2 as a 1D particle snapshot: write_sod_snapshot FILE.

#include <cstdint>
#include <cstdio>
#include <exception>

#include "sod.hpp"

#include <shockbench/solver/core/equation_of_state.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/io/snapshot.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: write_sod_snapshot FILE\n");
    return 2;
  }
  try {
    namespace solver = shockbench::solver;
    const auto exact = example::sod();
    const double dx = (example::kHi - example::kLo) / example::kParticles;
    solver::ParticleSet<1> particles;
    particles.resize(example::kParticles);
    for (std::size_t i = 0; i < particles.size(); ++i) {
      const double x = example::kLo + (static_cast<double>(i) + 0.5) * dx;
      const auto s = exact.state(x, example::kTime);
      particles.x[i][0] = x;
      particles.v[i][0] = s.u;
      particles.rho[i] = s.rho;
      particles.u[i] = s.e;
      particles.m[i] = s.rho * dx;
      particles.h[i] = 1.2 * dx;
      particles.id[i] = static_cast<std::int64_t>(i);
    }
    // Pressure and sound speed from the solver's equation of state, as a run would have them.
    solver::apply_equation_of_state(particles, solver::IdealGas{example::kGamma}, 0,
                                    particles.size());

    solver::SnapshotMetadata<1> metadata;
    metadata.time = example::kTime;
    metadata.box.lo[0] = example::kLo;
    metadata.box.hi[0] = example::kHi;
    metadata.scheme_name = "exact Sod solution";
    metadata.parameters = {{"gamma", example::kGamma}};
    solver::write_snapshot(argv[1], particles, particles.size(), metadata);
    std::printf("wrote %zu particles at t = %g to %s\n", particles.size(), example::kTime, argv[1]);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "write_sod_snapshot: %s\n", e.what());
    return 1;
  }
}
