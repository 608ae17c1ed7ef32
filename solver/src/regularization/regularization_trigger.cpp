#include <cmath>
#include <stdexcept>
#include <string>

#include "core/enum_names.hpp"

#include <shockbench/solver/core/parameter_check.hpp>
#include <shockbench/solver/regularization/regularization_trigger.hpp>

namespace shockbench::solver {

template <int Dim>
LatticeRecord<Dim> record_lattice(const ParticleSet<Dim>& particles, std::size_t n, double eta) {
  require_parameter(eta > 0.0 && std::isfinite(eta), "record_lattice.eta", "finite and > 0", eta);
  if (n > particles.size()) throw std::invalid_argument("record_lattice: n exceeds the set");
  LatticeRecord<Dim> record;
  record.first_id = n > 0 ? particles.id[0] : 0;
  record.x.assign(particles.x.begin(), particles.x.begin() + static_cast<std::ptrdiff_t>(n));
  record.spacing.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (particles.id[i] != record.first_id + static_cast<std::int64_t>(i)) {
      throw std::invalid_argument(
          "record_lattice: ids must be consecutive from the first "
          "(particle "
          + std::to_string(i) + " has id " + std::to_string(particles.id[i]) + ")");
    }
    record.spacing[i] = particles.h[i] / eta;
  }
  return record;
}

template <int Dim>
DisorderMeasure lattice_displacement(const ParticleSet<Dim>& particles, std::size_t n_real,
                                     const LatticeRecord<Dim>& record, const Box<Dim>& box) {
  DisorderMeasure result;
  const auto n_record = static_cast<std::int64_t>(record.x.size());
  for (std::size_t i = 0; i < std::min(n_real, particles.size()); ++i) {
    const std::int64_t slot = particles.id[i] - record.first_id;
    if (slot < 0 || slot >= n_record) continue;
    const auto s = static_cast<std::size_t>(slot);
    const double ratio = box.separation(particles.x[i], record.x[s]).norm() / record.spacing[s];
    if (result.measured == 0 || ratio > result.value) {
      result.value = ratio;
      result.index = i;
    }
    ++result.measured;
  }
  return result;
}

template <int Dim>
DisorderMeasure partition_of_unity_error(const ParticleSet<Dim>& p, std::size_t n_real,
                                         const NeighbourList& neighbours, const Box<Dim>& box,
                                         KernelType kernel) {
  if (neighbours.particles() < n_real || n_real > p.size()) {
    throw std::invalid_argument(
        "partition_of_unity_error: the neighbour list must have a row "
        "for each of the n_real particles");
  }
  DisorderMeasure result;
  with_kernel<Dim>(kernel, [&]<typename K>() {
    for (std::size_t i = 0; i < n_real; ++i) {
      const double h_inv = 1.0 / p.h[i];
      double sum = p.m[i] / p.rho[i] * K::W_and_dWdr(0.0, h_inv).w;
      for (const std::uint32_t j : neighbours.of(i)) {
        const double r = box.separation(p.x[i], p.x[j]).norm();
        sum += p.m[j] / p.rho[j] * K::W_and_dWdr(r, h_inv).w;
      }
      const double error = std::abs(sum - 1.0);
      if (result.measured == 0 || error > result.value) {
        result.value = error;
        result.index = i;
      }
      ++result.measured;
    }
  });
  return result;
}

namespace {
constexpr EnumNames<TriggerReason, 4> reason_names{{
    {TriggerReason::none, "none"},
    {TriggerReason::interval, "interval"},
    {TriggerReason::displacement, "displacement"},
    {TriggerReason::unity_error, "unity_error"},
}};
}  // namespace

std::string_view to_string(TriggerReason reason) {
  return enum_name(reason, reason_names);
}

void RegularizationTrigger::validate() const {
  require_parameter(interval >= 0, "RegularizationTrigger.interval", ">= 0 (0: off)", interval);
  require_parameter(max_displacement >= 0.0 && std::isfinite(max_displacement),
                    "RegularizationTrigger.max_displacement", "finite and >= 0 (0: off)",
                    max_displacement);
  require_parameter(max_unity_error >= 0.0 && std::isfinite(max_unity_error),
                    "RegularizationTrigger.max_unity_error", "finite and >= 0 (0: off)",
                    max_unity_error);
}

TriggerReason RegularizationTrigger::decide(long steps_since, double displacement,
                                            double unity_error) const {
  if (interval > 0 && steps_since >= interval) return TriggerReason::interval;
  if (uses_displacement() && displacement > max_displacement) return TriggerReason::displacement;
  if (uses_unity_error() && unity_error > max_unity_error) return TriggerReason::unity_error;
  return TriggerReason::none;
}

#define SHOCKBENCH_INSTANTIATE(D)                                                           \
  template LatticeRecord<D> record_lattice<D>(const ParticleSet<D>&, std::size_t, double);  \
  template DisorderMeasure lattice_displacement<D>(const ParticleSet<D>&, std::size_t,      \
                                                   const LatticeRecord<D>&, const Box<D>&); \
  template DisorderMeasure partition_of_unity_error<D>(                                     \
      const ParticleSet<D>&, std::size_t, const NeighbourList&, const Box<D>&, KernelType);
SHOCKBENCH_INSTANTIATE(1)
SHOCKBENCH_INSTANTIATE(2)
SHOCKBENCH_INSTANTIATE(3)
#undef SHOCKBENCH_INSTANTIATE

}  // namespace shockbench::solver
