#include <stdexcept>
#include <string>

#include <shockbench/verification/config/case_regularization.hpp>

namespace shockbench::verification {
namespace {

namespace sv = shockbench::solver;
const std::string kReg = "Regularization";

}  // namespace

template <int Dim>
std::optional<sv::RegularizationPlan<Dim>> read_regularization(ParameterSet& p,
                                                               sv::KernelType kernel, double eta,
                                                               double resolution) {
  // Only read when present, so that runs without the section keep their resolved configuration.
  if (!p.has(kReg, "enabled") || !p.flag(kReg, "enabled")) {
    for (const auto& key : p.keys(kReg)) p.allow(kReg, key);
    return std::nullopt;
  }
  sv::RegularizationPlan<Dim> plan;
  plan.trigger.interval = int(p.integer(kReg, "interval", Range::closed(0, 1000000), 5));
  plan.trigger.max_displacement = p.number(kReg, "max_displacement", Range::non_negative(), 0.0);
  plan.trigger.max_unity_error = p.number(kReg, "max_unity_error", Range::non_negative(), 0.0);
  plan.transfer.kernel = kernel;
  plan.transfer.transfer =
      sv::parse_transfer_kind(p.choice(kReg, "transfer", {"scatter", "gather"}, "scatter"));
  plan.transfer.smoothing = sv::parse_transfer_smoothing(p.choice(
      kReg, "transfer_kernel", {"particle", "mean_h", "kernel_average", "m4prime"}, "particle"));
  plan.transfer.gather_correction = sv::parse_gather_correction(
      p.choice(kReg, "gather_correction", {"none", "shepard", "linear"}, "linear"));
  plan.transfer.alpha_rule =
      p.choice(kReg, "alpha_rule", {"interpolate", "reset"}, "interpolate") == "reset"
          ? sv::AlphaRule::reset
          : sv::AlphaRule::interpolate;
  plan.levels.max_level =
      int(p.integer(kReg, "levels", Range::closed(0, sv::max_supported_level), 0));
  plan.levels.eta = eta;
  plan.levels.h0 = eta * p.number(kReg, "coarse_spacing", Range::positive(), 1.0) / resolution;

  const auto flat = p.numbers(kReg, "regions", Range{}, std::vector<double>{});
  const std::size_t stride = 1 + 2 * Dim;
  if (flat.size() % stride != 0) {
    throw ParameterError(p.source_of(kReg, "regions") + ": Regularization:regions must hold "
                         + std::to_string(stride) + " numbers per box (level, lo, hi)");
  }
  for (std::size_t b = 0; b < flat.size(); b += stride) {
    sv::LevelRegion<Dim> region;
    region.level = int(flat[b]);
    for (int a = 0; a < Dim; ++a) {
      region.lo[a] = flat[b + 1 + a];
      region.hi[a] = flat[b + 1 + Dim + a];
    }
    plan.regions.boxes.push_back(region);
  }

  plan.refine = p.flag(kReg, "refine", false);
  if (!plan.refine) {
    // A variant's refinement settings stay allowed when a case or --set turns refinement off.
    for (const char* key : {"refine_field", "r_up", "r_down", "buffer"}) p.allow(kReg, key);
  } else {
    const std::string field =
        p.choice(kReg, "refine_field", {"density", "pressure", "both"}, "both");
    plan.refine_on_both = field == "both";
    if (!plan.refine_on_both) plan.criterion.field = sv::parse_refinement_field(field);
    plan.criterion.r_up = p.number(kReg, "r_up", Range::non_negative(), 0.1);
    plan.criterion.r_down = p.number(kReg, "r_down", Range::non_negative(), 0.02);
    plan.criterion.buffer = p.number(kReg, "buffer", Range::above(0.0), 2.0);
  }
  plan.start =
      sv::parse_start_rule(p.choice(kReg, "start", {"none", "transfer", "nearest"}, "nearest"));
  try {
    plan.validate();
  } catch (const std::invalid_argument& e) {
    throw ParameterError(std::string("Regularization: ") + e.what());
  }
  return plan;
}

template std::optional<sv::RegularizationPlan<1>> read_regularization<1>(ParameterSet&,
                                                                         sv::KernelType, double,
                                                                         double);
template std::optional<sv::RegularizationPlan<2>> read_regularization<2>(ParameterSet&,
                                                                         sv::KernelType, double,
                                                                         double);
template std::optional<sv::RegularizationPlan<3>> read_regularization<3>(ParameterSet&,
                                                                         sv::KernelType, double,
                                                                         double);

}  // namespace shockbench::verification
