#include <cmath>
#include <stdexcept>
#include <string>

#include "core/enum_names.hpp"
#include "regularization/transfer.hpp"

#include <shockbench/solver/core/parameter_check.hpp>
#include <shockbench/solver/regularization/regularize.hpp>

namespace shockbench::solver {

namespace {
constexpr EnumNames<TransferKind, 2> transfer_names{{
    {TransferKind::scatter, "scatter"},
    {TransferKind::gather, "gather"},
}};
constexpr EnumNames<GatherCorrection, 3> correction_names{{
    {GatherCorrection::none, "none"},
    {GatherCorrection::shepard, "shepard"},
    {GatherCorrection::linear, "linear"},
}};
constexpr EnumNames<TransferSmoothing, 4> transfer_smoothing_names{{
    {TransferSmoothing::particle, "particle"},
    {TransferSmoothing::mean_h, "mean_h"},
    {TransferSmoothing::kernel_average, "kernel_average"},
    {TransferSmoothing::m4prime, "m4prime"},
}};
}  // namespace

TransferKind parse_transfer_kind(std::string_view name) {
  return parse_enum("transfer", name, transfer_names);
}

GatherCorrection parse_gather_correction(std::string_view name) {
  return parse_enum("gather correction", name, correction_names);
}

TransferSmoothing parse_transfer_smoothing(std::string_view name) {
  return parse_enum("transfer smoothing", name, transfer_smoothing_names);
}

std::string_view to_string(TransferSmoothing smoothing) {
  return enum_name(smoothing, transfer_smoothing_names);
}

std::string_view to_string(TransferKind kind) {
  return enum_name(kind, transfer_names);
}

std::string_view to_string(GatherCorrection correction) {
  return enum_name(correction, correction_names);
}

void RegularizationOptions::validate() const {
  require_parameter(alpha_reset >= 0.0 && std::isfinite(alpha_reset),
                    "RegularizationOptions.alpha_reset", "finite and >= 0", alpha_reset);
  if (smoothing == TransferSmoothing::m4prime && transfer != TransferKind::scatter) {
    throw std::invalid_argument(
        "RegularizationOptions.smoothing = m4prime needs transfer = scatter (allowed with "
        "gather: particle, mean_h, kernel_average)");
  }
}

namespace {

template <int Dim>
void validate_inputs(const ParticleSet<Dim>& old, std::size_t n_real, const LevelNodes<Dim>& nodes,
                     const LevelHierarchy& levels, bool need_density, std::int64_t first_id) {
  old.check_consistent();
  if (n_real > old.size()) {
    throw std::invalid_argument("regularize: n_real (" + std::to_string(n_real)
                                + ") exceeds the particle count (" + std::to_string(old.size())
                                + ")");
  }
  if (nodes.size() == 0 || nodes.level.size() != nodes.size()
      || nodes.volume.size() != nodes.size()) {
    throw std::invalid_argument(
        "regularize: nodes must be non-empty, with a level and a volume "
        "each");
  }
  require_parameter(first_id >= 0, "regularize.first_id", ">= 0", static_cast<double>(first_id));
  for (std::size_t j = 0; j < n_real; ++j) {
    const bool ok = old.m[j] > 0.0 && old.h[j] > 0.0 && std::isfinite(old.m[j])
                    && std::isfinite(old.h[j]) && (!need_density || old.rho[j] > 0.0);
    if (!ok) {
      throw std::invalid_argument("regularize: old particle " + std::to_string(j) + " (id "
                                  + std::to_string(old.id[j]) + ") needs m > 0, h > 0"
                                  + (need_density ? " and rho > 0" : ""));
    }
  }
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    if (nodes.level[k] > levels.max_level || !(nodes.volume[k] > 0.0)) {
      throw std::invalid_argument("regularize: node " + std::to_string(k)
                                  + " needs level <= max_level and volume > 0");
    }
  }
}

}  // namespace

template <int Dim>
Regularized<Dim> regularize(const ParticleSet<Dim>& old, std::size_t n_real,
                            const LevelNodes<Dim>& nodes, const LevelHierarchy& levels,
                            const BoxFaces<Dim>& domain, const RegularizationOptions& options,
                            std::int64_t first_id) {
  options.validate();
  levels.validate();
  domain.validate();
  const bool gather = options.transfer == TransferKind::gather;
  validate_inputs(old, n_real, nodes, levels, gather, first_id);

  const double support = support_of(options.kernel);
  // M4' reaches 2 Delta along each axis, sqrt(d) 2 Delta at the corners, on the coarser of the
  // pair's spacings (scatter_transfer.cpp): either side's reach can be the one that counts.
  const double m4_reach = 2.0 * std::sqrt(double(Dim)) / levels.eta;
  const double reach_factor =
      options.smoothing == TransferSmoothing::m4prime ? std::max(support, m4_reach) : support;
  std::vector<double> reach(n_real);
  for (std::size_t j = 0; j < n_real; ++j) reach[j] = reach_factor * old.h[j];
  // The symmetric kernels reach as far as the larger support of the pair.
  std::vector<double> node_reach;
  if (options.smoothing != TransferSmoothing::particle) {
    node_reach.resize(nodes.size());
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      node_reach[k] = reach_factor * levels.h(nodes.level[k]);
    }
  }
  const NodePairs pairs =
      find_node_pairs<Dim>(std::span(old.x.data(), n_real), reach, nodes.x, node_reach, domain,
                           options.mirror_walls, options.search);

  const detail::NodeFields<Dim> fields =
      gather ? detail::gather_transfer(
          old, nodes, levels, transpose_node_pairs(pairs, nodes.size()), domain.box, options)
             : detail::scatter_transfer(old, nodes, levels, pairs, domain.box, options);

  Regularized<Dim> result;
  RegularizationReport<Dim>& report = result.report;
  ParticleSet<Dim>& p = result.particles;
  std::size_t kept = 0;
  for (std::size_t k = 0; k < nodes.size(); ++k) kept += fields.m[k] > 0.0 ? 1 : 0;
  p.resize(kept);
  std::size_t i = 0;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    if (!(fields.m[k] > 0.0)) continue;
    p.x[i] = nodes.x[k];
    p.v[i] = fields.v[k];
    p.m[i] = fields.m[k];
    p.u[i] = fields.u[k];
    p.h[i] = levels.h(nodes.level[k]);
    p.level[i] = nodes.level[k];
    p.rho[i] =
        options.density == DensityRule::mass_over_volume ? fields.m[k] / nodes.volume[k] : 0.0;
    p.alpha[i] =
        options.alpha_rule == AlphaRule::interpolate ? fields.alpha[k] : options.alpha_reset;
    p.id[i] = first_id + static_cast<std::int64_t>(i);
    ++i;
  }

  report.before = conserved_totals(old, n_real);
  report.after = conserved_totals(p, p.size());
  report.drift = conservation_errors(report.before, report.after);
  report.old_particles = n_real;
  report.nodes = nodes.size();
  report.new_particles = kept;
  report.empty_nodes = nodes.size() - kept;
  report.pairs = pairs.pairs();
  report.nearest_node_fallbacks = fields.nearest_node_fallbacks;
  report.shepard_fallbacks = fields.shepard_fallbacks;
  report.positive_kernel_fallbacks = fields.positive_kernel_fallbacks;
  report.clamped_energies = fields.clamped_energies;
  report.first_id = first_id;
  report.next_id = first_id + static_cast<std::int64_t>(kept);
  return result;
}

#define SHOCKBENCH_INSTANTIATE(D)                                                                 \
  template Regularized<D> regularize<D>(const ParticleSet<D>&, std::size_t, const LevelNodes<D>&, \
                                        const LevelHierarchy&, const BoxFaces<D>&,                \
                                        const RegularizationOptions&, std::int64_t);
SHOCKBENCH_INSTANTIATE(1)
SHOCKBENCH_INSTANTIATE(2)
SHOCKBENCH_INSTANTIATE(3)
#undef SHOCKBENCH_INSTANTIATE

}  // namespace shockbench::solver
