#include <cmath>
#include <sstream>
#include <utility>

#include <shockbench/solver/core/diagnostics.hpp>

namespace shockbench::solver {
namespace {

// Neumaier's variant of Kahan summation: exact-ish sums regardless of term order and sizes.
struct CompensatedSum {
  double sum = 0.0;
  double carry = 0.0;
  void add(double x) {
    const double t = sum + x;
    carry += std::abs(sum) >= std::abs(x) ? (sum - t) + x : (x - t) + sum;
    sum = t;
  }
  double value() const { return sum + carry; }
};

enum class Rule { finite, positive, non_negative };

}  // namespace

template <int Dim>
ConservedTotals<Dim> conserved_totals(const ParticleSet<Dim>& p, std::size_t n_real) {
  CompensatedSum mass, kinetic, thermal;
  std::array<CompensatedSum, Dim> momentum{};
  for (std::size_t i = 0; i < n_real; ++i) {
    const double m = p.m[i];
    mass.add(m);
    for (int k = 0; k < Dim; ++k) momentum[k].add(m * p.v[i][k]);
    kinetic.add(0.5 * m * p.v[i].squaredNorm());
    thermal.add(m * p.u[i]);
  }
  ConservedTotals<Dim> t;
  t.mass = mass.value();
  for (int k = 0; k < Dim; ++k) t.momentum[k] = momentum[k].value();
  t.kinetic = kinetic.value();
  t.thermal = thermal.value();
  return t;
}

template <int Dim>
ConservationErrors<Dim> conservation_errors(const ConservedTotals<Dim>& initial,
                                            const ConservedTotals<Dim>& now) {
  ConservationErrors<Dim> e;
  e.mass = (now.mass - initial.mass) / initial.mass;
  const double scale_sq = 2.0 * initial.mass * initial.total();
  const double momentum_scale = scale_sq > 0.0 ? std::sqrt(scale_sq) : 1.0;
  e.momentum = (now.momentum - initial.momentum) / momentum_scale;
  const double energy_scale = initial.total() != 0.0 ? std::abs(initial.total()) : 1.0;
  e.energy = (now.total() - initial.total()) / energy_scale;
  return e;
}

std::string InvalidParticle::message() const {
  std::ostringstream s;
  s.precision(17);
  s << "particle id " << id << " (index " << index << "): " << field << " = " << value << ' '
    << problem << " at step " << step << ", time " << time;
  return s.str();
}

InvalidParticleError::InvalidParticleError(InvalidParticle detail)
    : std::runtime_error(detail.message()), detail_(std::move(detail)) {}

template <int Dim>
std::optional<InvalidParticle> find_invalid_particle(const ParticleSet<Dim>& p, std::size_t n_real,
                                                     std::int64_t step, double time) {
  // Returns the problem with a value under a rule, or nullptr if it passes.
  const auto violation = [](double value, Rule rule) -> const char* {
    if (!std::isfinite(value)) return "is not finite";
    if (rule == Rule::positive && !(value > 0.0)) return "is not positive";
    if (rule == Rule::non_negative && value < 0.0) return "is negative";
    return nullptr;
  };
  for (std::size_t i = 0; i < n_real; ++i) {
    std::optional<InvalidParticle> bad;
    const auto check = [&](const char* field, int component, double value, Rule rule) {
      if (bad) return;
      if (const char* problem = violation(value, rule)) {
        bad = InvalidParticle{
            .index = i,
            .id = p.id[i],
            .field = component < 0 ? std::string(field)
                                   : std::string(field) + "[" + std::to_string(component) + "]",
            .value = value,
            .problem = problem,
            .step = step,
            .time = time};
      }
    };
    for (int k = 0; k < Dim; ++k) check("x", k, p.x[i][k], Rule::finite);
    for (int k = 0; k < Dim; ++k) check("v", k, p.v[i][k], Rule::finite);
    for (int k = 0; k < Dim; ++k) check("a", k, p.a[i][k], Rule::finite);
    check("m", -1, p.m[i], Rule::positive);
    check("rho", -1, p.rho[i], Rule::positive);
    check("u", -1, p.u[i], Rule::non_negative);
    check("p", -1, p.p[i], Rule::non_negative);
    check("cs", -1, p.cs[i], Rule::non_negative);
    check("h", -1, p.h[i], Rule::positive);
    check("dudt", -1, p.dudt[i], Rule::finite);
    check("omega", -1, p.omega[i], Rule::finite);
    check("alpha", -1, p.alpha[i], Rule::finite);
    if (bad) return bad;
  }
  return std::nullopt;
}

// True if every field of every real particle passes its rule: one branch-free pass per field
// (the check runs once a step, so it must cost little next to the kernel sums); only a failure
// goes on to find_invalid_particle for the particle, field and value. NaN fails every
// comparison, so `v > 0` rejects it, and `v - v == 0` rejects NaN and infinities.
template <int Dim>
bool all_valid(const ParticleSet<Dim>& p, std::size_t n) {
  bool ok = true;
  const auto finite = [](double v) { return v - v == 0.0; };
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < Dim; ++k) {
      ok &= finite(p.x[i][k]) & finite(p.v[i][k]) & finite(p.a[i][k]);
    }
    ok &= (p.m[i] > 0.0) & (p.rho[i] > 0.0) & (p.h[i] > 0.0);
    ok &= (p.u[i] >= 0.0) & (p.p[i] >= 0.0) & (p.cs[i] >= 0.0);
    ok &= finite(p.u[i]) & finite(p.p[i]) & finite(p.cs[i]) & finite(p.m[i]) & finite(p.rho[i]);
    ok &= finite(p.h[i]) & finite(p.dudt[i]) & finite(p.omega[i]) & finite(p.alpha[i]);
  }
  return ok;
}

template <int Dim>
void check_finite_and_positive(const ParticleSet<Dim>& particles, std::size_t n_real,
                               std::int64_t step, double time) {
  if (all_valid(particles, n_real)) return;
  if (auto bad = find_invalid_particle(particles, n_real, step, time)) {
    throw InvalidParticleError(std::move(*bad));
  }
}

#define SHOCKBENCH_INSTANTIATE(D)                                                              \
  template ConservedTotals<D> conserved_totals<D>(const ParticleSet<D>&, std::size_t);         \
  template ConservationErrors<D> conservation_errors<D>(const ConservedTotals<D>&,             \
                                                        const ConservedTotals<D>&);            \
  template std::optional<InvalidParticle> find_invalid_particle<D>(                            \
      const ParticleSet<D>&, std::size_t, std::int64_t, double);                               \
  template void check_finite_and_positive<D>(const ParticleSet<D>&, std::size_t, std::int64_t, \
                                             double);
SHOCKBENCH_INSTANTIATE(1)
SHOCKBENCH_INSTANTIATE(2)
SHOCKBENCH_INSTANTIATE(3)
#undef SHOCKBENCH_INSTANTIATE

}  // namespace shockbench::solver
