#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <shockbench/solver/boundaries/inflow.hpp>
#include <shockbench/solver/core/parameter_check.hpp>

namespace shockbench::solver {
namespace {

template <int Dim>
void validate(const InflowSpec<Dim>& s) {
  const auto& g = s.lattice;
  require_parameter(s.axis >= 0 && s.axis < Dim, "InflowSpec.axis", "0 .. Dim - 1", s.axis);
  require_parameter(s.side == 0 || s.side == 1, "InflowSpec.side", "0 (lower) or 1 (upper)",
                    s.side);
  for (int k = 0; k < Dim; ++k) {
    require_parameter(g.rows[k] >= 1 && g.row_spacing[k] > 0.0 && std::isfinite(g.row_spacing[k]),
                      "InflowSpec.lattice.row_spacing[" + std::to_string(k) + "]",
                      "finite and > 0 with rows >= 1 (a geometry from make_lattice)",
                      g.row_spacing[k]);
  }
  require_parameter(g.cell_volume > 0.0 && std::isfinite(g.cell_volume),
                    "InflowSpec.lattice.cell_volume", "finite and > 0", g.cell_volume);
  const InflowState& q = s.state;
  require_parameter(q.rho > 0.0 && std::isfinite(q.rho), "InflowState.rho", "finite and > 0",
                    q.rho);
  require_parameter(q.u >= 0.0 && std::isfinite(q.u), "InflowState.u", "finite and >= 0", q.u);
  require_parameter(q.p >= 0.0 && std::isfinite(q.p), "InflowState.p", "finite and >= 0", q.p);
  require_parameter(q.cs >= 0.0 && std::isfinite(q.cs), "InflowState.cs", "finite and >= 0", q.cs);
  require_parameter(q.speed > q.cs && std::isfinite(q.speed), "InflowState.speed",
                    "finite and > cs (supersonic inflow)", q.speed);
  require_parameter(q.alpha >= 0.0 && std::isfinite(q.alpha), "InflowState.alpha",
                    "finite and >= 0", q.alpha);
  require_parameter(s.eta > 0.0 && std::isfinite(s.eta), "InflowSpec.eta", "finite and > 0", s.eta);
  require_parameter(s.kernel_support > 0.0 && std::isfinite(s.kernel_support),
                    "InflowSpec.kernel_support", "finite and > 0", s.kernel_support);
  const double h = s.eta * g.mean_spacing();
  require_parameter(s.depth >= s.kernel_support * h * (1.0 - 1e-12) && std::isfinite(s.depth),
                    "InflowSpec.depth",
                    ">= kernel_support * h = " + std::to_string(s.kernel_support * h), s.depth);
  require_parameter(s.first_id >= 0, "InflowSpec.first_id", ">= 0", double(s.first_id));
  require_parameter(s.rows_joined >= 0, "InflowSpec.rows_joined", ">= 0", double(s.rows_joined));
  require_parameter(s.rows_made >= 0, "InflowSpec.rows_made", ">= 0", double(s.rows_made));
  require_parameter(std::isfinite(s.start_time), "InflowSpec.start_time", "finite", s.start_time);
}

}  // namespace

template <int Dim>
InflowBuffer<Dim>::InflowBuffer(const InflowSpec<Dim>& spec) : spec_(spec) {
  validate(spec_);
  const auto& g = spec_.lattice;
  const int axis = spec_.axis;
  face_ = spec_.side == 0 ? g.lo[axis] : g.hi[axis];
  sign_ = spec_.side == 0 ? 1.0 : -1.0;
  d_ = g.row_spacing[axis];
  h_ = spec_.eta * g.mean_spacing();
  mass_ = spec_.state.rho * g.cell_volume;
  time_ = spec_.start_time;
  first_row_ = spec_.rows_joined;
  end_row_ = first_row_;

  // Transverse grid points, in lattice order (lowest axis fastest), split by the parity of the
  // row's own grid index that keeps them (a parity lattice keeps half or fewer in each row).
  std::size_t points = 1;
  for (int k = 0; k < Dim; ++k) {
    if (k != axis) points *= g.rows[k];
  }
  for (std::size_t n = 0; n < points; ++n) {
    std::size_t rest = n;
    std::array<std::size_t, Dim> index{};
    Vec<Dim> x = Vec<Dim>::Zero();
    for (int k = 0; k < Dim; ++k) {
      if (k == axis) continue;
      index[k] = rest % g.rows[k];
      rest /= g.rows[k];
      x[k] = g.lo[k] + (static_cast<double>(index[k]) + 0.5) * g.row_spacing[k];
    }
    for (std::size_t parity = 0; parity < 2; ++parity) {
      index[axis] = parity;
      if (keeps_grid_point<Dim>(g.type, index)) transverse_[parity].push_back(x);
    }
  }
  if (spec_.rows_made > 0) {
    end_row_ = std::max(first_row_, spec_.rows_made);
  } else {
    extend_rows();
  }
}

template <int Dim>
double InflowBuffer<Dim>::offset_of(std::int64_t row) const {
  return spec_.state.speed * time() - (static_cast<double>(row) + 0.5) * d_;
}

template <int Dim>
double InflowBuffer<Dim>::position_of(std::int64_t row) const {
  return face_ + sign_ * offset_of(row);
}

// Parity of the grid index along the axis of a row (which transverse points a parity lattice
// keeps there): lower face, index -1 - row; upper face, rows + row.
template <int Dim>
int InflowBuffer<Dim>::parity_of(std::int64_t row) const {
  const std::int64_t index =
      spec_.side == 0 ? -1 - row : static_cast<std::int64_t>(spec_.lattice.rows[spec_.axis]) + row;
  return static_cast<int>(((index % 2) + 2) % 2);
}

template <int Dim>
std::size_t InflowBuffer<Dim>::particles_in_row(std::int64_t row) const {
  return transverse_[parity_of(row)].size();
}

template <int Dim>
std::int64_t InflowBuffer<Dim>::particles_before(std::int64_t row) const {
  const auto pair = static_cast<std::int64_t>(transverse_[0].size() + transverse_[1].size());
  const auto first = static_cast<std::int64_t>(particles_in_row(0));
  return (row / 2) * pair + (row % 2 != 0 ? first : 0);
}

template <int Dim>
std::int64_t InflowBuffer<Dim>::next_id() const {
  return spec_.first_id + particles_before(first_row_);
}

template <int Dim>
bool InflowBuffer<Dim>::row_ready() const {
  return !(sign_ * (position_of(first_row_) - face_) < 0.0);
}

template <int Dim>
std::size_t InflowBuffer<Dim>::size() const {
  return static_cast<std::size_t>(particles_before(end_row_) - particles_before(first_row_));
}

template <int Dim>
void InflowBuffer<Dim>::advance(double dt) {
  require_parameter(dt >= 0.0 && std::isfinite(dt), "inflow time step dt", "finite and >= 0", dt);
  // Neumaier's compensated sum: compensation_ holds the low-order part the additions lost.
  const double sum = time_ + dt;
  compensation_ += std::abs(time_) >= dt ? (time_ - sum) + dt : (dt - sum) + time_;
  time_ = sum;
}

template <int Dim>
void InflowBuffer<Dim>::set_time(double t) {
  require_parameter(std::isfinite(t), "inflow time", "finite", t);
  time_ = t;
  compensation_ = 0.0;
}

template <int Dim>
void InflowBuffer<Dim>::extend_rows() {
  // Every row whose cell [delta - d/2, delta + d/2] reaches into the slab [0, depth).
  if (end_row_ < first_row_) end_row_ = first_row_;
  while (-offset_of(end_row_) - 0.5 * d_ < spec_.depth) ++end_row_;
}

template <int Dim>
void InflowBuffer<Dim>::write_row(ParticleSet<Dim>& p, std::size_t at, std::int64_t row) const {
  const auto& points = transverse_[parity_of(row)];
  const int axis = spec_.axis;
  const InflowState& q = spec_.state;
  const double x_axis = position_of(row);
  Vec<Dim> v = Vec<Dim>::Zero();
  v[axis] = sign_ * q.speed;
  std::int64_t id = spec_.first_id + particles_before(row);
  for (std::size_t j = 0; j < points.size(); ++j, ++at, ++id) {
    p.x[at] = points[j];
    p.x[at][axis] = x_axis;
    p.v[at] = v;
    p.a[at] = Vec<Dim>::Zero();
    p.m[at] = mass_;
    p.rho[at] = q.rho;
    p.u[at] = q.u;
    p.dudt[at] = 0.0;
    p.p[at] = q.p;
    p.cs[at] = q.cs;
    p.h[at] = h_;
    p.omega[at] = 1.0;
    p.alpha[at] = q.alpha;
    p.dalpha_dt[at] = 0.0;
    p.div_v[at] = 0.0;
    p.curl_v[at] = 0.0;
    p.ddiv_v_dt[at] = 0.0;
    p.id[at] = id;
    p.level[at] = spec_.level;
  }
}

template <int Dim>
BoundaryFlux<Dim> InflowBuffer<Dim>::refill(ParticleSet<Dim>& particles, std::size_t n_real) {
  if (n_real > particles.size()) {
    throw std::invalid_argument("inflow refill: n_real exceeds the particle count");
  }
  particles.resize(n_real);
  BoundaryFlux<Dim> joined;
  // Rows that reached the face become fluid, in row order. The test reads the position as
  // written (not a recomputation, which the compiler may contract differently), so a particle
  // is fluid exactly when its stored x >= x_in (lower face).
  for (;;) {
    const std::size_t at = particles.size();
    particles.resize(at + particles_in_row(first_row_));
    write_row(particles, at, first_row_);
    if (sign_ * (particles.x[at][spec_.axis] - face_) < 0.0) {
      particles.resize(at);
      break;
    }
    for (std::size_t i = at; i < particles.size(); ++i) {
      joined.add(particles.m[i], particles.v[i], particles.u[i]);
    }
    ++first_row_;
  }
  extend_rows();
  return joined;
}

template <int Dim>
void InflowBuffer<Dim>::append(ParticleSet<Dim>& particles) {
  offset_ = particles.size();
  particles.resize(offset_ + size());
  update(particles);
}

template <int Dim>
void InflowBuffer<Dim>::update(ParticleSet<Dim>& particles) const {
  if (particles.size() < offset_ + size()) {
    throw std::logic_error("inflow update: the buffer block is no longer in the particle set");
  }
  std::size_t at = offset_;
  for (std::int64_t row = first_row_; row < end_row_; ++row) {
    write_row(particles, at, row);
    at += particles_in_row(row);
  }
}

template <int Dim>
BoundaryFlux<Dim> InflowBuffer<Dim>::advance(ParticleSet<Dim>& particles, std::size_t n_real,
                                             double dt) {
  advance(dt);
  const BoundaryFlux<Dim> joined = refill(particles, n_real);
  append(particles);
  return joined;
}

template class InflowBuffer<1>;
template class InflowBuffer<2>;
template class InflowBuffer<3>;

}  // namespace shockbench::solver
