#pragma once
// Particles whose error against a case's exact solution is known analytically: the exact state
// at each particle plus a constant offset delta * (1, 3, 2, 4) in density, velocity along the
// profile, pressure and internal energy, so every norm of every field (L1, L2, Linf, either
// weighting, binned or not) is that offset. Written in other codes' layouts by
// foreign_snapshots.hpp.

#include <cmath>
#include <vector>

#include "shockbench/testing/foreign_snapshots.hpp"

#include <shockbench/reference/riemann.hpp>
#include <shockbench/reference/sedov.hpp>

namespace shockbench::testing {

// The offsets of density, velocity, pressure and internal energy per unit delta.
struct Offsets {
  double rho = 1.0, v = 3.0, p = 2.0, u = 4.0;
};

// Sod's tube of verification/cases/sod.yaml in 1D at time t: a lattice of `per_unit` particles per
// unit length left of the diaphragm and per_unit / 8 right of it (equal masses), on [x0 - 0.5,
// x0 + 0.5] with the diaphragm at x0; SWIFT's smoothing lengths (h_SWIFT = 1.2348 dx).
inline ForeignParticles sod_particles(double t, double delta, int per_unit = 400, double x0 = 0.0) {
  reference::RiemannProblem problem;
  problem.gamma = 1.4;
  problem.left = {1.0, 0.0, 1.0};
  problem.right = {0.125, 0.0, 0.1};
  problem.x0 = x0;
  const reference::RiemannSolution exact(problem);
  ForeignParticles out;
  const Offsets d;
  auto add = [&](double x, double dx) {
    const auto s = exact.state(x, t);
    out.x.push_back({x, 0.0, 0.0});
    out.v.push_back({s.u + d.v * delta, 0.0, 0.0});
    out.m.push_back(1.0 / per_unit);
    out.rho.push_back(s.rho + d.rho * delta);
    out.p.push_back(s.p + d.p * delta);
    out.u.push_back(s.e + d.u * delta);
    out.h.push_back(1.2348 * dx);
  };
  const double left = 1.0 / per_unit, right = 8.0 / per_unit;
  for (int i = 0; i < per_unit / 2; ++i) add(x0 - 0.5 + (i + 0.5) * left, left);
  for (int i = 0; i < per_unit / 16; ++i) add(x0 + (i + 0.5) * right, right);
  return out;
}

// The blast of verification/cases/sedov.yaml (gamma 1.4, E = 1, rho0 = 1, p0 = 1e-5).
inline reference::SedovParameters sedov_case_parameters(reference::Geometry geometry) {
  reference::SedovParameters q;
  q.geometry = geometry;
  q.gamma = 1.4;
  q.energy = 1.0;
  q.rho0 = 1.0;
  q.p0 = 1e-5;
  return q;
}

// Sedov's blast of verification/cases/sedov.yaml in 2D at time t on an n^2 lattice of the unit
// square [0, 1)^2 with the blast at its centre, as SWIFT's examples place it.
inline ForeignParticles sedov_box_particles(double t, double delta, int n) {
  const reference::SedovSolution exact(sedov_case_parameters(reference::Geometry::cylindrical));
  ForeignParticles out;
  const Offsets d;
  const double dx = 1.0 / n;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
      const double r = std::hypot(x - 0.5, y - 0.5);
      const auto s = exact.state(r, t);
      const double vr = s.u + d.v * delta;
      out.x.push_back({x, y, 0.0});
      out.v.push_back({vr * (x - 0.5) / r, vr * (y - 0.5) / r, 0.0});
      out.m.push_back(dx * dx);
      out.rho.push_back(s.rho + d.rho * delta);
      out.p.push_back(s.p + d.p * delta);
      out.u.push_back(s.e + d.u * delta);
      out.h.push_back(1.2348 * dx);
    }
  }
  return out;
}

// Sedov's blast of verification/cases/sedov.yaml in 3D at time t on an n^3 lattice of
// [-0.5, 0.5]^3 (no particle at the origin), in Phantom's form: the density enters through
// h = hfact (m / rho)^(1/3), stored as a float, and the pressure through u, which is set from the
// density Phantom's reader recovers, rho = m (hfact / h)^3, so that p = (gamma - 1) rho u is the
// exact pressure plus 2 delta.
inline ForeignParticles sedov_phantom_particles(double t, double delta, int n, double hfact) {
  const reference::SedovParameters q = sedov_case_parameters(reference::Geometry::spherical);
  const reference::SedovSolution exact(q);
  ForeignParticles out;
  const Offsets d;
  const double dx = 1.0 / n, m = dx * dx * dx;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        const std::array<double, 3> x = {-0.5 + (i + 0.5) * dx, -0.5 + (j + 0.5) * dx,
                                         -0.5 + (k + 0.5) * dx};
        const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
        const auto s = exact.state(r, t);
        const double vr = s.u + d.v * delta;
        out.x.push_back(x);
        out.v.push_back({vr * x[0] / r, vr * x[1] / r, vr * x[2] / r});
        out.m.push_back(m);
        const float h = static_cast<float>(hfact * std::cbrt(m / (s.rho + d.rho * delta)));
        out.h.push_back(h);
        const double rho_read = m * std::pow(hfact / double(h), 3.0);
        out.rho.push_back(rho_read);
        out.p.push_back(s.p + d.p * delta);
        out.u.push_back((s.p + d.p * delta) / ((q.gamma - 1.0) * rho_read));
      }
    }
  }
  return out;
}

}  // namespace shockbench::testing
