// Reads the snapshot write_sod_snapshot made and compares it with the exact solution sampled
// afresh at the particles read back: check_sod_snapshot FILE (exit 1 on any mismatch).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "sod.hpp"

#include <shockbench/solver/io/snapshot.hpp>

namespace {

int failures = 0;

void expect(bool ok, const std::string& what) {
  if (!ok) {
    std::fprintf(stderr, "FAIL: %s\n", what.c_str());
    ++failures;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: check_sod_snapshot FILE\n");
    return 2;
  }
  try {
    const auto snapshot = shockbench::solver::read_snapshot<1>(argv[1]);
    const auto& particles = snapshot.particles;
    const auto exact = example::sod();
    expect(particles.size() == example::kParticles,
           "particle count " + std::to_string(particles.size()));
    expect(snapshot.metadata.time == example::kTime,
           "time " + std::to_string(snapshot.metadata.time));

    // Density, velocity and energy are the exact values to the bit (stored as binary64);
    // pressure went through the equation of state, hence a rounding's tolerance.
    double worst_p = 0.0;
    std::size_t plateau = 0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
      const double x = particles.x[i][0];
      const auto s = exact.state(x, example::kTime);
      const std::string at = " at x = " + std::to_string(x);
      expect(particles.rho[i] == s.rho, "rho" + at);
      expect(particles.v[i][0] == s.u, "u" + at);
      expect(particles.u[i] == s.e, "e" + at);
      worst_p = std::max(worst_p, std::abs(particles.p[i] - s.p) / s.p);
      // Between the contact (u* t = 0.1855) and the shock (1.75216 t = 0.3504): Toro's
      // Table 4.3 rho*_R = 0.26557, to half a unit in the last printed digit.
      if (x > 0.19 && x < 0.345) {
        ++plateau;
        expect(std::abs(particles.rho[i] - 0.26557) <= 5e-6, "rho*_R plateau" + at);
      }
    }
    expect(worst_p <= 1e-14, "pressure relative error " + std::to_string(worst_p));
    expect(plateau > 50, "particles on the rho*_R plateau: " + std::to_string(plateau));
    std::printf(
        "%zu particles at t = %g: rho, u, e exact to the bit, p to %.1e, %zu on the "
        "rho*_R = 0.26557 plateau; %d failures\n",
        particles.size(), snapshot.metadata.time, worst_p, plateau, failures);
    return failures == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "check_sod_snapshot: %s\n", e.what());
    return 1;
  }
}
