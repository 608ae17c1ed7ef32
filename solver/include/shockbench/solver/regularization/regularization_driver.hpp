#pragma once
// The regularization driver of Regularized SPH (docs/method.md sec. 3): decides after each step
// whether to regularize (RegularizationTrigger: every N_reg steps, lattice displacement,
// partition-of-unity error), makes the level field (static regions, optional dynamic refinement,
// grading), the level lattices, transfers the particles (regularize.hpp) and hands the new set to
// Simulation::remap(). It lives beside the Simulation, not inside it: a run loop calls
//
//   Simulation sim(...);  Regularizer reg(plan, sim.box_faces());
//   reg.start(sim);                        (plan.start: the initial state onto the lattice)
//   loop: sim.step(t);  reg.after_step(sim);
//
// State kept here, not in RunState (RegularizerState): the level grid, steps since the last
// regularization, the lattice positions (displacement trigger) and the next free particle id. A
// restart that passes state() of the interrupted run back to restore() repeats the uninterrupted
// run bit for bit (regularization_run_test); one that does not restarts the trigger count and the
// lattice record.
//
// Measures: the displacement trigger reads only the particle positions; the unity-error trigger
// and dynamic refinement need neighbour lists, built here over the simulation's particles
// (real and wall ghosts) with a cell list of the scheme's kernel support.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include <shockbench/solver/core/diagnostics.hpp>
#include <shockbench/solver/levels/level_regions.hpp>
#include <shockbench/solver/levels/levels.hpp>
#include <shockbench/solver/levels/refinement.hpp>
#include <shockbench/solver/regularization/level_nodes.hpp>
#include <shockbench/solver/regularization/regularization_trigger.hpp>
#include <shockbench/solver/regularization/regularize.hpp>
#include <shockbench/solver/stepping/simulation.hpp>

namespace shockbench::solver {

// How start() puts the initial state onto the lattice: not at all, by the plan's transfer, or by
// nearest-particle sampling (lattice_sampling.hpp: keeps initial discontinuities sharp).
enum class StartRule { none, transfer, nearest };
StartRule parse_start_rule(std::string_view name);  // "none", "transfer", "nearest"
std::string_view to_string(StartRule rule);

template <int Dim>
struct RegularizationPlan {
  LevelHierarchy levels;           // h_0 (length), eta = h / Delta, K
  RegularizationTrigger trigger;   // when
  RegularizationOptions transfer;  // how (scatter or gather, kernel, ...)
  LevelRegions<Dim> regions;       // static refinement regions
  bool refine = false;             // dynamic refinement by the indicator (refinement.hpp)
  RefinementCriterion criterion;   // used when refine
  bool refine_on_both = false;     // indicator max(r_density, r_pressure) (criterion.field unused)
  StartRule start = StartRule::transfer;

  // Throws std::invalid_argument naming the bad part (levels, trigger, transfer, regions,
  // criterion).
  void validate() const;
};

// What the regularizations of a run did (all counts since construction).
template <int Dim>
struct RegularizationSummary {
  std::size_t count = 0;  // regularizations done (start included)
  std::size_t by_interval = 0, by_displacement = 0, by_unity_error = 0;
  ConservationErrors<Dim> worst_drift;  // largest |relative change| of one regularization
  std::size_t last_particles = 0;       // particles after the last one
  std::size_t nearest_node_fallbacks = 0, empty_nodes = 0, positive_kernel_fallbacks = 0;
  double last_displacement = 0.0;  // the measure at the last check (0 if not measured)
  double last_unity_error = 0.0;
};

// Everything a Regularizer's decisions and transfers depend on (the summary is bookkeeping).
template <int Dim>
struct RegularizerState {
  LevelGrid<Dim> grid;
  LatticeRecord<Dim> record;
  bool have_record = false;
  long steps_since = 0;
  std::int64_t next_id = 0;
};

template <int Dim>
class Regularizer {
 public:
  // domain: the simulation's box and faces (the lattice fills domain.box). inside_body: no node
  // is made where it is true (empty: no body). Throws std::invalid_argument for a bad plan.
  Regularizer(RegularizationPlan<Dim> plan, const BoxFaces<Dim>& domain,
              BodyPredicate<Dim> inside_body = {});

  // Puts the current state onto the lattice by plan.start (with the level field refined from it
  // when plan.refine). Call once, before the first step. Returns the signed relative change of
  // the totals (zero for StartRule::none).
  ConservationErrors<Dim> start(Simulation<Dim>& sim);
  // After a step: the trigger decides; returns the reason it fired (none: nothing done).
  TriggerReason after_step(Simulation<Dim>& sim);
  // Regularizes unconditionally (the level field is refined first when plan.refine).
  RegularizationReport<Dim> regularize_now(Simulation<Dim>& sim);

  const LevelGrid<Dim>& grid() const { return grid_; }
  const RegularizationPlan<Dim>& plan() const { return plan_; }
  const RegularizationSummary<Dim>& summary() const { return summary_; }
  const RegularizationReport<Dim>& last_report() const { return last_; }

  // For restarts (header comment). restore() throws std::invalid_argument if the state's level
  // grid does not have the plan's shape (another box or hierarchy) or its record is inconsistent.
  RegularizerState<Dim> state() const;
  void restore(RegularizerState<Dim> state);
  // A restart's bookkeeping (what the run reports); decisions do not read it.
  void restore_summary(const RegularizationSummary<Dim>& summary) { summary_ = summary; }

 private:
  void note(const RegularizationReport<Dim>& report);
  void refine(const Simulation<Dim>& sim);
  void remember_lattice(const ParticleSet<Dim>& particles);

  RegularizationPlan<Dim> plan_;
  BoxFaces<Dim> domain_;
  BodyPredicate<Dim> inside_body_;
  LevelGrid<Dim> grid_;
  LatticeRecord<Dim> record_;
  long steps_since_ = 0;
  std::int64_t next_id_ = 0;
  bool have_record_ = false;
  RegularizationSummary<Dim> summary_;
  RegularizationReport<Dim> last_;
};

}  // namespace shockbench::solver
