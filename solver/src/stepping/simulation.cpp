#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <shockbench/solver/boundaries/boundary_crossings.hpp>
#include <shockbench/solver/boundaries/corner_fix.hpp>
#include <shockbench/solver/core/equation_of_state.hpp>
#include <shockbench/solver/hydro/switches.hpp>
#include <shockbench/solver/stepping/simulation.hpp>

namespace shockbench::solver {
namespace {

constexpr int kMaxDensityRetries = 8;

template <typename T>
void permute_like(std::vector<T>& values, std::span<const std::size_t> order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = values[order[k]];
  values.swap(out);
}

template <int Dim>
double largest_h(const ParticleSet<Dim>& p, std::size_t n) {
  double h = 0.0;
  for (std::size_t i = 0; i < n; ++i) h = std::max(h, p.h[i]);
  return h;
}

}  // namespace

template <int Dim>
Simulation<Dim>::Simulation(ParticleSet<Dim> particles, BoundarySpec<Dim> boundary, Scheme scheme,
                            SimulationOptions options)
    : particles_(std::move(particles)),
      n_real_(particles_.size()),
      spec_(std::move(boundary)),
      scheme_(std::move(scheme)),
      options_(options),
      support_(support_of(scheme_.kernel)),
      cells_(support_of(scheme_.kernel), options.skin) {
  scheme_.validate();
  spec_.validate();
  particles_.check_consistent();
  if (n_real_ == 0) throw std::invalid_argument("simulation: no particles");
  if (!(options_.skin >= 0)) throw std::invalid_argument("simulation: skin must be >= 0");
  open_blocks(0.0, 0);
  initialise_switches(particles_, n_real_, scheme_);
  // A bad value must be reported with its particle, not as a failure of the neighbour search.
  // Within a run, step() checks at its end everything the next drift and evaluation read.
  check_finite_and_positive(particles_, n_real_, state_.step, state_.time);
  StepReport report;
  evaluate(0.0, report);
  initial_ = totals();
}

template <int Dim>
Simulation<Dim>::Simulation(ParticleSet<Dim> particles, BoundarySpec<Dim> boundary, Scheme scheme,
                            SimulationOptions options, RunState state,
                            ConservedTotals<Dim> initial_totals)
    : particles_(std::move(particles)),
      n_real_(particles_.size()),
      spec_(std::move(boundary)),
      scheme_(std::move(scheme)),
      options_(options),
      state_(state),
      support_(support_of(scheme_.kernel)),
      cells_(support_of(scheme_.kernel), options.skin),
      initial_(initial_totals) {
  scheme_.validate();
  spec_.validate();
  particles_.check_consistent();
  if (n_real_ == 0) throw std::invalid_argument("simulation: no particles");
  if (!(state_.dt_next > 0)) throw std::invalid_argument("restart: dt_next must be > 0");
  open_blocks(state_.time, state_.inflow_rows_joined);
  eval_time_ = state_.time;
  for (int k = 0; k < Dim; ++k) impulse_[k] = state_.boundary_impulse[k];
  force_rebuild_ = true;
  check_finite_and_positive(particles_, n_real_, state_.step, state_.time);
}

template <int Dim>
void Simulation<Dim>::open_blocks(double time, std::int64_t rows_joined) {
  box_offset_ = n_real_;
  if (spec_.inflow) {
    InflowSpec<Dim> in = *spec_.inflow;
    in.start_time = time;
    in.rows_joined = rows_joined;
    buffer_.emplace(in);
  }
  for (const auto& o : spec_.outflows) outflows_.emplace_back(o);
  for (const auto& body : spec_.bodies) outlines_.emplace_back(body);
}

template <int Dim>
std::vector<ParticleSet<Dim>> Simulation<Dim>::departed() const {
  std::vector<ParticleSet<Dim>> out;
  for (const auto& o : outflows_) out.push_back(o.departed_state());
  return out;
}

template <int Dim>
void Simulation<Dim>::restore_departed(std::vector<ParticleSet<Dim>> departed) {
  if (departed.size() != outflows_.size()) {
    throw std::invalid_argument("restore_departed: " + std::to_string(departed.size())
                                + " sets for " + std::to_string(outflows_.size()) + " outflows");
  }
  for (std::size_t k = 0; k < departed.size(); ++k) {
    outflows_[k].restore_departed(std::move(departed[k]));
  }
  force_rebuild_ = true;
  sort_due_ = true;
}

template <int Dim>
bool Simulation<Dim>::blocks_in_place() const {
  return box_offset_ >= n_real_ && particles_.size() == box_offset_ + ghosts_.size();
}

template <int Dim>
void Simulation<Dim>::make_boundary_blocks(StepReport& report) {
  // Images of every parent within the lists' reach of a boundary: none is missing until a parent
  // has moved by the slack (the rebuild rule in evaluate()).
  const double reach = support_ * (1.0 + options_.skin) * largest_h(particles_, n_real_);
  report.ghosts = 0;
  if (spec_.extended()) {
    if (buffer_) {
      buffer_->set_time(eval_time_);
      buffer_->append(particles_);
    }
    if constexpr (Dim == 2) {
      if (!spec_.bodies.empty()) {
        report.ghosts += polygon_ghosts_.make(particles_, particles_.size(), spec_.bodies, reach);
      }
    }
    // A wall crossing the exit at an angle (the wedge's ramp) would get shifted copies inside
    // its body, and a departed particle moving on at its velocity can drift into a body or
    // through a box wall: those are dropped.
    std::function<bool(const Vec<Dim>&)> in_the_fluid = [this](const Vec<Dim>& x) {
      if (spec_.box_faces.beyond_a_wall(x)) return false;
      if constexpr (Dim == 2) {
        if (inside_any(std::span<const BodyOutline>(outlines_), x)) return false;
      }
      return true;
    };
    for (auto& o : outflows_) {
      o.set_time(eval_time_);
      report.ghosts += o.make_ghosts(particles_, n_real_, reach, in_the_fluid);
    }
  }
  box_offset_ = particles_.size();
  if (spec_.box_faces.has_walls()) {
    report.ghosts += ghosts_.make(particles_, box_offset_, spec_.box_faces, reach);
  }
}

template <int Dim>
void Simulation<Dim>::update_boundary_blocks() {
  if (spec_.extended()) {
    if (buffer_) {
      buffer_->set_time(eval_time_);
      buffer_->update(particles_);
    }
    if constexpr (Dim == 2) {
      if (!spec_.bodies.empty()) polygon_ghosts_.update(particles_);
    }
    for (auto& o : outflows_) {
      o.set_time(eval_time_);
      o.update(particles_);
    }
  }
  if (ghosts_.size() > 0) ghosts_.update(particles_, box_offset_);
}

template <int Dim>
void Simulation<Dim>::rebuild(StepReport& report) {
  const Box<Dim>& box = spec_.box_faces.box;
  particles_.resize(n_real_);  // drop the ghosts; they are made anew below
  wrap_periodic(particles_, n_real_, box);
  if (sort_due_ || state_.step - last_sort_step_ >= kSortInterval) {
    // Sort the real particles by cell (locality), so that ghosts, made in parent order, follow.
    cells_.build(particles_, box);
    // The integrator's scratch (values of this step, per particle) must follow the sort.
    const auto order = cells_.sort_order();
    for (auto* scratch : {&x0_, &v0_}) {
      if (scratch->size() == n_real_) permute_like(*scratch, order);
    }
    if (u0_.size() == n_real_) permute_like(u0_, order);
    cells_.sort_by_cell(particles_);
    sort_due_ = false;
    last_sort_step_ = state_.step;
  }
  make_boundary_blocks(report);
  cells_.build(particles_, box);
  cells_.neighbours(list_);
  h_at_build_.assign(particles_.h.begin(), particles_.h.end());
  force_rebuild_ = false;
  report.rebuilt = true;
  ++rebuilds_;
}

template <int Dim>
void Simulation<Dim>::exchange_open_boundaries(StepReport& report) {
  // Only when something crosses: removing or joining erases the boundary blocks.
  bool due = false;
  if (buffer_) {
    buffer_->set_time(state_.time);
    due = buffer_->row_ready();
  }
  // Removals wait for a rebuild the lists need anyway. Each one erases the boundary blocks and
  // so costs a rebuild, and the flow through the wind tunnel's exit crosses the deletion plane on
  // nearly every step (at 1/60, t = 1: 0.86 removals per step, against 0.43 rebuilds the skin
  // asks for). A real particle waiting beyond the plane moves on as it would as a departed ghost,
  // inside the layer: the wait ends once it is a kernel radius beyond. The prediction reads only
  // what the evaluations since the last rebuild measured, so a restart repeats it.
  const bool rebuild_expected = !options_.defer_removals || force_rebuild_
                                || 2.0 * (drift_spread_ + drift_growth_) > drift_slack_
                                || drift_anchored_ + drift_anchored_growth_ > drift_slack_;
  for (const auto& o : outflows_) {
    for (std::size_t i = 0; i < n_real_ && !due; ++i) {
      const double e = o.beyond_by(particles_.x[i]);
      due = e > 0.0 && (rebuild_expected || e > support_ * particles_.h[i]);
    }
  }
  if (!due) return;
  BoundaryFlux<Dim> in, out;
  for (auto& o : outflows_) {
    o.set_time(state_.time);
    const BoundaryFlux<Dim> f = o.remove(particles_, n_real_);
    n_real_ -= f.particles;
    out.particles += f.particles;
    out.totals.mass += f.totals.mass;
    out.totals.momentum += f.totals.momentum;
    out.totals.kinetic += f.totals.kinetic;
    out.totals.thermal += f.totals.thermal;
  }
  particles_.resize(n_real_);
  if (buffer_) {
    buffer_->set_time(state_.time);
    in = buffer_->refill(particles_, n_real_);
    n_real_ += in.particles;
    state_.inflow_rows_joined = buffer_->rows_joined();
  }
  if (n_real_ == 0) throw std::runtime_error("simulation: every particle left the domain");
  state_.net_mass += in.totals.mass - out.totals.mass;
  state_.net_kinetic += in.totals.kinetic - out.totals.kinetic;
  state_.net_thermal += in.totals.thermal - out.totals.thermal;
  for (int k = 0; k < Dim; ++k) {
    state_.net_momentum[k] += in.totals.momentum[k] - out.totals.momentum[k];
  }
  joined_ += in.particles;
  removed_ += out.particles;
  report.joined = in.particles;
  report.removed = out.particles;
  box_offset_ = n_real_;
  force_rebuild_ = true;
}

template <int Dim>
void Simulation<Dim>::corner_fix(StepReport& report) {
  const CornerSwitch<Dim>& c = spec_.corner_fix;
  if (!c.options.enabled) return;
  const ConservedTotals<Dim> before = totals();
  for (const auto& corner : c.corners) {
    report.corner_resets +=
        apply_corner_fix(particles_, n_real_, corner, c.reference_entropy, scheme_.gamma, c.options)
            .reset;
  }
  const ConservedTotals<Dim> after = totals();
  const double change = after.total() - before.total();
  corner_energy_ += change;
  state_.boundary_work += change;
  impulse_ += after.momentum - before.momentum;  // the fix rescales speeds: a boundary source
}

template <int Dim>
double Simulation<Dim>::boundary_power(const std::vector<Vec<Dim>>* velocities) const {
  double power = 0.0;
  const auto& p = particles_;
  for (std::size_t i = 0; i < n_real_; ++i) {
    const Vec<Dim>& v = velocities ? (*velocities)[i] : p.v[i];
    power += p.m[i] * (v.dot(p.a[i]) + p.dudt[i]);
  }
  return power;
}

template <int Dim>
void Simulation<Dim>::evaluate(double dt_since_previous, StepReport& report) {
  const Box<Dim>& box = spec_.box_faces.box;
  if (!force_rebuild_ && blocks_in_place()) {
    update_boundary_blocks();  // ghosts follow their parents' drift, the buffer its clock
  }
  // The lists hold while criterion (*) of cell_list.hpp does: relative motion within the skin.
  // The boundary images are another matter: a wall ghost, an outflow copy exists only for a
  // parent that was within `reach` of its boundary at the build (make_boundary_blocks), and the
  // image a parent would have now is not in the set to be measured. Such a missing image is at
  // least the parent's distance from the boundary away from any fluid particle, and that
  // distance fell by at most |d| since the build: the images are complete while every parent
  // moved by no more than the slack itself (Drift::anchored; the parents are everything before
  // the box-wall ghosts).
  const bool images = box_offset_ < particles_.size() || spec_.extended();
  typename CellList<Dim>::Drift drift;
  if (!force_rebuild_ && blocks_in_place()) drift = cells_.drift(particles_, box_offset_);
  if (force_rebuild_ || !blocks_in_place() || !drift.lists_hold()
      || (images && !(drift.anchored <= drift.slack))) {
    rebuild(report);
    drift.spread = 0.0;
    drift_spread_ = drift_growth_ = drift_anchored_ = drift_anchored_growth_ = 0.0;
    drift_slack_ = std::numeric_limits<double>::infinity();
  } else {
    drift_growth_ = drift.spread - drift_spread_;
    drift_spread_ = drift.spread;
    drift_anchored_growth_ = images ? drift.anchored - drift_anchored_ : 0.0;
    drift_anchored_ = images ? drift.anchored : 0.0;
    drift_slack_ = drift.slack;
  }

  // The lists are complete within support (1 + skin) h0_i - 2 max|d - c| of particle i (the
  // proof of (*), with c the midrange of the displacements).
  auto fill_reach = [&] {
    reach_.resize(n_real_);
    for (std::size_t i = 0; i < n_real_; ++i) {
      reach_[i] = support_ * (1.0 + options_.skin) * h_at_build_[i] - 2.0 * drift.spread;
    }
  };
  fill_reach();
  DensityOptions density_options;
  density_options.dt_since_previous = dt_since_previous;
  DensityReport density = compute_density(particles_, n_real_, list_, reach_, box, scheme_,
                                          density_work_, density_options);
  for (int retry = 0; !density.complete(); ++retry) {
    if (retry == kMaxDensityRetries) {
      throw std::runtime_error(
          "density: smoothing lengths of " + std::to_string(density.out_of_reach.size())
          + " particles keep outgrowing the neighbour lists at step " + std::to_string(state_.step)
          + ", time " + std::to_string(state_.time));
    }
    // Rebuild without sorting (the indices to redo must stay valid), with the enlarged h.
    const std::vector<std::uint32_t> redo = density.out_of_reach;
    particles_.resize(n_real_);
    make_boundary_blocks(report);
    cells_.build(particles_, box);
    cells_.neighbours(list_);
    h_at_build_.assign(particles_.h.begin(), particles_.h.end());
    ++rebuilds_;
    ++report.density_retries;
    drift.spread = 0.0;
    fill_reach();
    density_options.only = redo;
    density = compute_density(particles_, n_real_, list_, reach_, box, scheme_, density_work_,
                              density_options);
  }

  apply_equation_of_state(particles_, IdealGas{scheme_.gamma}, 0, n_real_);
  update_switches(particles_, n_real_, dt_since_previous, scheme_);
  if (spec_.extended() || ghosts_.size() > 0) update_boundary_blocks();
  compute_forces(particles_, n_real_, list_, box, scheme_, force_work_);
  const TimeStep ts = time_step(particles_, n_real_, force_work_.v_sig, scheme_);
  if (!(ts.dt > 0) || !std::isfinite(ts.dt)) {
    throw std::runtime_error("time step " + std::to_string(ts.dt) + " is not positive and finite ("
                             + std::string(to_string(ts.limiter)) + " criterion, particle id "
                             + std::to_string(particles_.id[ts.particle]) + ") at step "
                             + std::to_string(state_.step) + ", time "
                             + std::to_string(state_.time));
  }
  state_.dt_next = std::min(ts.dt, options_.dt_max);
  report.limiter = ts.limiter;
}

template <int Dim>
std::size_t Simulation<Dim>::reflect_all(StepReport* report) {
  std::size_t count = reflect_at_walls(particles_, n_real_, spec_.box_faces);
  if constexpr (Dim == 2) {
    if (!outlines_.empty()) {
      count += reflect_out_of_bodies(particles_, n_real_, std::span<const BodyOutline>(outlines_));
    }
  }
  if (report) report->reflections = count;
  return count;
}

template <int Dim>
void Simulation<Dim>::kick_drift_kick(double dt, StepReport& report) {
  const std::size_t n = n_real_;
  auto& p = particles_;
  v0_.resize(n);
  u0_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.v[i] += 0.5 * dt * p.a[i];  // opening half-kick
    u0_[i] = p.u[i] + 0.5 * dt * p.dudt[i];
    p.x[i] += dt * p.v[i];  // drift
  }
  const Vec<Dim> before = total_momentum();
  if (reflect_all(&report) > 0) impulse_ += total_momentum() - before;  // may reverse v
  const Vec<Dim> force_old = total_force();
  const bool open = spec_.open();
  const double power_old = open ? boundary_power(nullptr) : 0.0;  // at the half-step v
  for (std::size_t i = 0; i < n; ++i) {
    v0_[i] = p.v[i];
    p.v[i] += 0.5 * dt * p.a[i];  // predicted, for the viscosity and div v of the evaluation
    p.u[i] = u0_[i] + 0.5 * dt * p.dudt[i];
  }
  advance_alpha(p, n, dt, scheme_);
  eval_time_ = state_.time + dt;
  evaluate(dt, report);
  if (open) state_.boundary_work += 0.5 * dt * (power_old + boundary_power(&v0_));
  for (std::size_t i = 0; i < n; ++i) {
    p.v[i] = v0_[i] + 0.5 * dt * p.a[i];  // closing half-kick with the new rates
    p.u[i] = u0_[i] + 0.5 * dt * p.dudt[i];
  }
  impulse_ += 0.5 * dt * (force_old + total_force());
}

template <int Dim>
void Simulation<Dim>::predictor_corrector(double dt, StepReport& report) {
  const std::size_t n = n_real_;
  auto& p = particles_;
  x0_.assign(p.x.begin(), p.x.begin() + static_cast<std::ptrdiff_t>(n));
  v0_.assign(p.v.begin(), p.v.begin() + static_cast<std::ptrdiff_t>(n));
  u0_.assign(p.u.begin(), p.u.begin() + static_cast<std::ptrdiff_t>(n));
  for (std::size_t i = 0; i < n; ++i) {  // predictor to the half step with the last rates
    p.x[i] += 0.5 * dt * p.v[i];
    p.v[i] += 0.5 * dt * p.a[i];
    p.u[i] += 0.5 * dt * p.dudt[i];
  }
  // Reflections at the half step only keep the evaluation inside the walls; the corrector
  // below starts again from x0, v0, and the final reflections are the ones that count.
  reflect_all(nullptr);
  advance_alpha(p, n, dt, scheme_);
  eval_time_ = state_.time + 0.5 * dt;
  evaluate(0.5 * (state_.dt_last + dt), report);
  impulse_ += dt * total_force();
  if (spec_.open()) state_.boundary_work += dt * boundary_power(nullptr);
  for (std::size_t i = 0; i < n; ++i) {  // corrector with the half-step rates
    const Vec<Dim> v_new = v0_[i] + dt * p.a[i];
    p.x[i] = x0_[i] + 0.5 * dt * (v0_[i] + v_new);
    p.v[i] = v_new;
    p.u[i] = u0_[i] + dt * p.dudt[i];
  }
  const Vec<Dim> before = total_momentum();
  if (reflect_all(&report) > 0) impulse_ += total_momentum() - before;
}

template <int Dim>
StepReport Simulation<Dim>::step(double t_stop) {
  StepReport report;
  const double remaining = t_stop - state_.time;
  if (!(remaining > 0)) {
    throw std::invalid_argument("step: t_stop " + std::to_string(t_stop)
                                + " is not after the current time " + std::to_string(state_.time));
  }
  if (spec_.open()) exchange_open_boundaries(report);
  // Between steps, on the state the integrator carries (v, u at the full step), so the reset
  // persists; the evaluation of this step then takes p from the new u.
  corner_fix(report);
  double dt = std::min(state_.dt_next, options_.dt_max);
  const bool last = dt >= remaining;
  if (last) dt = remaining;
  if (options_.integrator == Integrator::leapfrog_kdk) {
    kick_drift_kick(dt, report);
  } else {
    predictor_corrector(dt, report);
  }
  state_.time = last ? t_stop : state_.time + dt;
  state_.dt_last = dt;
  ++state_.step;
  check_finite_and_positive(particles_, n_real_, state_.step, state_.time);
  track_conservation();
  report.step = state_.step;
  report.time = state_.time;
  report.dt = dt;
  return report;
}

template <int Dim>
void Simulation<Dim>::run_until(double t_end,
                                const std::function<void(const StepReport&)>& observer) {
  while (state_.time < t_end) {
    const StepReport report = step(t_end);
    if (observer) observer(report);
  }
}

template <int Dim>
ConservationErrors<Dim> Simulation<Dim>::remap(ParticleSet<Dim> particles) {
  particles.check_consistent();
  if (particles.size() == 0) throw std::invalid_argument("remap: no particles");
  const ConservedTotals<Dim> before = totals();
  particles_ = std::move(particles);
  n_real_ = particles_.size();
  ghosts_ = WallGhosts<Dim>{};
  x0_.clear();
  v0_.clear();
  u0_.clear();
  force_rebuild_ = true;
  sort_due_ = true;
  const ConservedTotals<Dim> after = totals();
  const ConservationErrors<Dim> change = conservation_errors(before, after);
  // The integrator's reference moves by the remap's change, so that worst_ measures the
  // integrator alone (the remap's part is in remap_drift_).
  initial_.mass += after.mass - before.mass;
  initial_.momentum += after.momentum - before.momentum;
  initial_.kinetic += after.kinetic - before.kinetic;
  initial_.thermal += after.thermal - before.thermal;
  remap_drift_.mass += std::abs(change.mass);
  remap_drift_.energy += std::abs(change.energy);
  for (int k = 0; k < Dim; ++k) remap_drift_.momentum[k] += std::abs(change.momentum[k]);
  ++remaps_;
  check_finite_and_positive(particles_, n_real_, state_.step, state_.time);
  StepReport report;
  evaluate(0.0, report);
  return change;
}

template <int Dim>
Vec<Dim> Simulation<Dim>::total_force() const {
  Vec<Dim> f = Vec<Dim>::Zero();
  for (std::size_t i = 0; i < n_real_; ++i) f += particles_.m[i] * particles_.a[i];
  return f;
}

template <int Dim>
Vec<Dim> Simulation<Dim>::total_momentum() const {
  Vec<Dim> q = Vec<Dim>::Zero();
  for (std::size_t i = 0; i < n_real_; ++i) q += particles_.m[i] * particles_.v[i];
  return q;
}

template <int Dim>
ConservedTotals<Dim> Simulation<Dim>::net_flux() const {
  ConservedTotals<Dim> f;
  f.mass = state_.net_mass;
  f.kinetic = state_.net_kinetic;
  f.thermal = state_.net_thermal;
  for (int k = 0; k < Dim; ++k) f.momentum[k] = state_.net_momentum[k];
  return f;
}

template <int Dim>
void Simulation<Dim>::track_conservation() {
  for (int k = 0; k < Dim; ++k) state_.boundary_impulse[k] = impulse_[k];
  ConservedTotals<Dim> now = totals();
  now.momentum -= impulse_;  // the balance P - P0 - I (see the header comment)
  if (spec_.open() || spec_.corner_fix.options.enabled) {
    const ConservedTotals<Dim> f = net_flux();
    now.mass -= f.mass;
    now.momentum -= f.momentum;
    now.kinetic -= f.kinetic + state_.boundary_work;
    now.thermal -= f.thermal;
  }
  const ConservationErrors<Dim> e = conservation_errors(initial_, now);
  worst_.mass = std::max(worst_.mass, std::abs(e.mass));
  worst_.energy = std::max(worst_.energy, std::abs(e.energy));
  for (int k = 0; k < Dim; ++k) {
    worst_.momentum[k] = std::max(worst_.momentum[k], std::abs(e.momentum[k]));
  }
}

template <int Dim>
double Simulation<Dim>::mean_neighbours() const {
  // Gather neighbours within the support of each real particle's own h (the skin excluded).
  std::size_t count = 0;
  for (std::size_t i = 0; i < n_real_; ++i) {
    const double r = support_ * particles_.h[i];
    for (std::uint32_t j : list_.of(i)) {
      if (spec_.box_faces.box.separation(particles_.x[i], particles_.x[j]).squaredNorm() < r * r) {
        ++count;
      }
    }
  }
  return static_cast<double>(count) / static_cast<double>(n_real_);
}

template class Simulation<1>;
template class Simulation<2>;
template class Simulation<3>;

}  // namespace shockbench::solver
