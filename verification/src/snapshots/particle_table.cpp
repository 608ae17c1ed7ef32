#include <cmath>
#include <string>

#include <shockbench/verification/config/number_text.hpp>
#include <shockbench/verification/config/parameter_set.hpp>
#include <shockbench/verification/snapshots/particle_table.hpp>

namespace shockbench::verification {
namespace {

[[noreturn]] void fail(const ParticleTable& t, const std::string& what) {
  throw ParameterError(t.file.string() + ": " + what);
}

// Every value finite, and positive where `positive`; the message names the field and particle.
void check_values(const ParticleTable& t, const std::vector<double>& values, const char* field,
                  bool positive) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i]))
      fail(t, std::string(field) + " of particle " + std::to_string(i) + " is "
                  + short_text(values[i]) + ", not a finite number");
    if (positive && !(values[i] > 0))
      fail(t, std::string(field) + " of particle " + std::to_string(i) + " is "
                  + short_text(values[i]) + ", not > 0");
  }
}

void check_vectors(const ParticleTable& t, const std::vector<std::array<double, 3>>& values,
                   const char* field) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(values[i][k]))
        fail(t, std::string(field) + " of particle " + std::to_string(i) + " is "
                    + short_text(values[i][k]) + ", not a finite number");
    }
  }
}

}  // namespace

void complete_fields(ParticleTable& t, double gamma, double eta) {
  const std::size_t n = t.size();
  if (n == 0) fail(t, "holds no gas particles");
  if (eta > 0) {
    t.eta = eta;
    t.eta_source = "Snapshot:eta";
  }
  if (t.v.size() != n) fail(t, "has no velocities");
  if (t.m.size() != n) fail(t, "has no masses (column or dataset m)");
  check_vectors(t, t.x, "the position");
  check_vectors(t, t.v, "the velocity");
  check_values(t, t.m, "the mass", true);
  const double d = t.dim;
  if (t.rho.size() != n) {
    if (t.h.size() != n || !t.eta)
      fail(t,
           "has no density, and no smoothing length with eta to derive it from "
           "(--set Snapshot:eta=ETA gives h = ETA (m/rho)^(1/d))");
    check_values(t, t.h, "the smoothing length", true);
    t.rho.resize(n);
    for (std::size_t i = 0; i < n; ++i) t.rho[i] = t.m[i] * std::pow(*t.eta / t.h[i], d);
    t.notes.push_back("density derived from the smoothing length: rho = m (" + short_text(*t.eta)
                      + " / h)^" + short_text(d) + " (" + t.eta_source + ")");
  }
  check_values(t, t.rho, "the density", true);
  if (t.h.size() != n) {
    if (!t.eta)
      fail(t,
           "has no smoothing length, and no eta to derive it from "
           "(--set Snapshot:eta=ETA gives h = ETA (m/rho)^(1/d))");
    t.h.resize(n);
    for (std::size_t i = 0; i < n; ++i) t.h[i] = *t.eta * std::pow(t.m[i] / t.rho[i], 1.0 / d);
    t.notes.push_back("smoothing length derived: h = " + short_text(*t.eta) + " (m/rho)^(1/"
                      + short_text(d) + ")");
  }
  check_values(t, t.h, "the smoothing length", true);
  const bool has_p = t.p.size() == n, has_u = t.u.size() == n;
  if (!has_p && !has_u) fail(t, "has neither pressure nor internal energy");
  if (has_u) check_values(t, t.u, "the internal energy", false);
  if (has_p) check_values(t, t.p, "the pressure", false);
  if (!has_p) {
    t.p.resize(n);
    for (std::size_t i = 0; i < n; ++i) t.p[i] = (gamma - 1.0) * t.rho[i] * t.u[i];
    t.notes.push_back("pressure derived: p = (gamma - 1) rho u with gamma = " + short_text(gamma));
  }
  if (!has_u) {
    t.u.resize(n);
    for (std::size_t i = 0; i < n; ++i) t.u[i] = t.p[i] / ((gamma - 1.0) * t.rho[i]);
    t.notes.push_back("internal energy derived: u = p / ((gamma - 1) rho) with gamma = "
                      + short_text(gamma));
  }
  if (t.h_scale != 1.0) {
    for (double& h : t.h) h *= t.h_scale;
  }
}

template <int Dim>
solver::ParticleSet<Dim> to_particle_set(const ParticleTable& t) {
  solver::ParticleSet<Dim> ps;
  const std::size_t n = t.size();
  ps.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < Dim; ++k) {
      ps.x[i][k] = t.x[i][k];
      ps.v[i][k] = t.v[i][k];
    }
    ps.m[i] = t.m[i];
    ps.rho[i] = t.rho[i];
    ps.p[i] = t.p[i];
    ps.u[i] = t.u[i];
    ps.h[i] = t.h[i];
    ps.id[i] = std::int64_t(i);
  }
  return ps;
}

template solver::ParticleSet<1> to_particle_set<1>(const ParticleTable&);
template solver::ParticleSet<2> to_particle_set<2>(const ParticleTable&);
template solver::ParticleSet<3> to_particle_set<3>(const ParticleTable&);

}  // namespace shockbench::verification
