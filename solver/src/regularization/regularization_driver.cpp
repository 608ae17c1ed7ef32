#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/enum_names.hpp"

#include <shockbench/solver/levels/level_grading.hpp>
#include <shockbench/solver/neighbours/cell_list.hpp>
#include <shockbench/solver/regularization/lattice_sampling.hpp>
#include <shockbench/solver/regularization/regularization_driver.hpp>

namespace shockbench::solver {
namespace {

template <int Dim>
NeighbourList lists_of(const ParticleSet<Dim>& p, const Box<Dim>& box, KernelType kernel) {
  CellList<Dim> cells(support_of(kernel), 0.0);
  cells.build(p, box);
  return cells.neighbours();
}

template <int Dim>
std::int64_t next_free_id(const ParticleSet<Dim>& p, std::size_t n) {
  std::int64_t next = 0;
  for (std::size_t i = 0; i < n; ++i) next = std::max(next, p.id[i] + 1);
  return next;
}

template <int Dim>
void keep_worst(ConservationErrors<Dim>& worst, const ConservationErrors<Dim>& e) {
  worst.mass = std::max(worst.mass, std::abs(e.mass));
  worst.energy = std::max(worst.energy, std::abs(e.energy));
  for (int k = 0; k < Dim; ++k) {
    worst.momentum[k] = std::max(worst.momentum[k], std::abs(e.momentum[k]));
  }
}

}  // namespace

namespace {
constexpr EnumNames<StartRule, 3> start_rule_names{{
    {StartRule::none, "none"},
    {StartRule::transfer, "transfer"},
    {StartRule::nearest, "nearest"},
}};
}  // namespace

StartRule parse_start_rule(std::string_view name) {
  return parse_enum("start rule", name, start_rule_names);
}

std::string_view to_string(StartRule rule) {
  return enum_name(rule, start_rule_names);
}

template <int Dim>
void RegularizationPlan<Dim>::validate() const {
  levels.validate();
  trigger.validate();
  transfer.validate();
  regions.validate(levels.max_level);
  if (refine) criterion.validate();
}

template <int Dim>
Regularizer<Dim>::Regularizer(RegularizationPlan<Dim> plan, const BoxFaces<Dim>& domain,
                              BodyPredicate<Dim> inside_body)
    : plan_(std::move(plan)), domain_(domain), inside_body_(std::move(inside_body)) {
  plan_.validate();
  domain_.validate();
  grid_ = make_level_grid(domain_.box, plan_.levels);
  apply_level_regions(grid_, plan_.regions, plan_.levels);
  grade_levels(grid_, plan_.levels, support_of(plan_.transfer.kernel));
}

template <int Dim>
void Regularizer<Dim>::refine(const Simulation<Dim>& sim) {
  if (!plan_.refine) return;
  // The indicator of the current state (ghosts complete the sums at walls).
  const ParticleSet<Dim>& p = sim.particles();
  const std::size_t n = sim.n_real();
  const KernelType kernel = sim.scheme().kernel;
  const NeighbourList list = lists_of(p, domain_.box, kernel);
  std::vector<double> r;
  if (plan_.refine_on_both) {
    r = refinement_indicator(p, n, list, domain_.box, kernel, RefinementField::density);
    const auto r_p =
        refinement_indicator(p, n, list, domain_.box, kernel, RefinementField::pressure);
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = std::max(r[i], r_p[i]);
  } else {
    r = refinement_indicator(p, n, list, domain_.box, kernel, plan_.criterion.field);
  }
  // A level jump has gradients of its own: the sums and the transfer across it are off by a few
  // per cent (level_jump_test), 0.057 of the indicator at a static jump in a uniform state
  // (0.002 elsewhere). Counted, they can flag the cells at the jump, the buffer moves the jump
  // out, and the new jump is flagged in turn (regularization_run_test, r_up = 0.04). Particles
  // whose kernel reaches another level are therefore left out; a feature that matters is flagged
  // before it reaches a jump, since the buffer keeps every jump at least buffer * h_0 from the
  // flagged cells.
  for (std::size_t i = 0; i < n; ++i) {
    for (const std::uint32_t j : list.of(i)) {
      if (p.level[j] != p.level[i]) {
        r[i] = 0.0;
        break;
      }
    }
  }
  grid_ = refine_levels(grid_, p, r, plan_.criterion, plan_.levels, plan_.regions,
                        support_of(plan_.transfer.kernel));
}

template <int Dim>
void Regularizer<Dim>::remember_lattice(const ParticleSet<Dim>& particles) {
  if (plan_.trigger.uses_displacement()) {
    record_ = record_lattice(particles, particles.size(), plan_.levels.eta);
    have_record_ = true;
  }
}

template <int Dim>
ConservationErrors<Dim> Regularizer<Dim>::start(Simulation<Dim>& sim) {
  if (plan_.start == StartRule::none) return {};
  if (plan_.start == StartRule::transfer) return regularize_now(sim).drift;
  refine(sim);
  const LevelNodes<Dim> nodes = make_level_nodes(grid_, inside_body_);
  next_id_ = std::max(next_id_, next_free_id(sim.particles(), sim.n_real()));
  ParticleSet<Dim> sampled = sample_nearest(sim.particles(), sim.n_real(), nodes, plan_.levels,
                                            domain_.box, sim.scheme().eta, next_id_);
  next_id_ += static_cast<std::int64_t>(sampled.size());
  remember_lattice(sampled);
  const ConservationErrors<Dim> change = sim.remap(std::move(sampled));
  steps_since_ = 0;
  ++summary_.count;
  summary_.last_particles = sim.n_real();
  return change;
}

template <int Dim>
RegularizationReport<Dim> Regularizer<Dim>::regularize_now(Simulation<Dim>& sim) {
  refine(sim);
  const ParticleSet<Dim>& p = sim.particles();
  const std::size_t n = sim.n_real();
  const LevelNodes<Dim> nodes = make_level_nodes(grid_, inside_body_);
  next_id_ = std::max(next_id_, next_free_id(p, n));
  Regularized<Dim> out = regularize(p, n, nodes, plan_.levels, domain_, plan_.transfer, next_id_);
  next_id_ = out.report.next_id;
  remember_lattice(out.particles);
  sim.remap(std::move(out.particles));
  steps_since_ = 0;
  note(out.report);
  return out.report;
}

template <int Dim>
TriggerReason Regularizer<Dim>::after_step(Simulation<Dim>& sim) {
  ++steps_since_;
  double displacement = 0.0, unity = 0.0;
  if (plan_.trigger.uses_displacement() && have_record_) {
    displacement = lattice_displacement(sim.particles(), sim.n_real(), record_, domain_.box).value;
  }
  if (plan_.trigger.uses_unity_error()) {
    const ParticleSet<Dim>& p = sim.particles();
    const NeighbourList list = lists_of(p, domain_.box, sim.scheme().kernel);
    unity = partition_of_unity_error(p, sim.n_real(), list, domain_.box, sim.scheme().kernel).value;
  }
  summary_.last_displacement = displacement;
  summary_.last_unity_error = unity;
  const TriggerReason reason = plan_.trigger.decide(steps_since_, displacement, unity);
  if (reason == TriggerReason::none) return reason;
  regularize_now(sim);
  if (reason == TriggerReason::interval) ++summary_.by_interval;
  if (reason == TriggerReason::displacement) ++summary_.by_displacement;
  if (reason == TriggerReason::unity_error) ++summary_.by_unity_error;
  return reason;
}

template <int Dim>
void Regularizer<Dim>::note(const RegularizationReport<Dim>& report) {
  last_ = report;
  ++summary_.count;
  keep_worst(summary_.worst_drift, report.drift);
  summary_.last_particles = report.new_particles;
  summary_.nearest_node_fallbacks += report.nearest_node_fallbacks;
  summary_.empty_nodes += report.empty_nodes;
  summary_.positive_kernel_fallbacks += report.positive_kernel_fallbacks;
}

template struct RegularizationPlan<1>;
template struct RegularizationPlan<2>;
template struct RegularizationPlan<3>;
template <int Dim>
RegularizerState<Dim> Regularizer<Dim>::state() const {
  return RegularizerState<Dim>{grid_, record_, have_record_, steps_since_, next_id_};
}

template <int Dim>
void Regularizer<Dim>::restore(RegularizerState<Dim> state) {
  if (state.grid.cells != grid_.cells || state.grid.lo != grid_.lo || state.grid.hi != grid_.hi
      || state.grid.level.size() != grid_.level.size()) {
    throw std::invalid_argument(
        "regularizer restore: the level grid does not match this plan's box and hierarchy");
  }
  if (state.record.x.size() != state.record.spacing.size() || state.steps_since < 0
      || state.next_id < 0) {
    throw std::invalid_argument("regularizer restore: inconsistent lattice record or counters");
  }
  grid_ = std::move(state.grid);
  record_ = std::move(state.record);
  have_record_ = state.have_record;
  steps_since_ = state.steps_since;
  next_id_ = state.next_id;
}

template class Regularizer<1>;
template class Regularizer<2>;
template class Regularizer<3>;

}  // namespace shockbench::solver
