#include <functional>
#include <span>
#include <stdexcept>
#include <string>

#include <shockbench/solver/boundaries/boundary_crossings.hpp>
#include <shockbench/solver/stepping/boundary_blocks.hpp>

namespace shockbench::solver {

template <int Dim>
void BoundaryBlocks<Dim>::open(BoundarySpec<Dim> spec, double time, std::int64_t rows_joined,
                               std::int64_t rows_made, std::size_t n_real) {
  spec_ = std::move(spec);
  box_offset_ = n_real;
  if (spec_.inflow) {
    InflowSpec<Dim> in = *spec_.inflow;
    in.start_time = time;
    in.rows_joined = rows_joined;
    in.rows_made = rows_made;
    buffer_.emplace(in);
  }
  for (const auto& o : spec_.outflows) outflows_.emplace_back(o);
  for (const auto& body : spec_.bodies) outlines_.emplace_back(body);
}

template <int Dim>
std::size_t BoundaryBlocks<Dim>::make(ParticleSet<Dim>& particles, std::size_t n_real, double time,
                                      double reach) {
  std::size_t images = 0;
  if (spec_.extended()) {
    if (buffer_) {
      buffer_->set_time(time);
      buffer_->append(particles);
    }
    if constexpr (Dim == 2) {
      if (!spec_.bodies.empty()) {
        images += polygon_ghosts_.make(particles, particles.size(), spec_.bodies, reach);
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
      o.set_time(time);
      images += o.make_ghosts(particles, n_real, reach, in_the_fluid);
    }
  }
  box_offset_ = particles.size();
  if (spec_.box_faces.has_walls()) {
    images += ghosts_.make(particles, box_offset_, spec_.box_faces, reach);
  }
  return images;
}

template <int Dim>
void BoundaryBlocks<Dim>::update(ParticleSet<Dim>& particles, double time) {
  if (spec_.extended()) {
    if (buffer_) {
      buffer_->set_time(time);
      buffer_->update(particles);
    }
    if constexpr (Dim == 2) {
      if (!spec_.bodies.empty()) polygon_ghosts_.update(particles);
    }
    for (auto& o : outflows_) {
      o.set_time(time);
      o.update(particles);
    }
  }
  if (ghosts_.size() > 0) ghosts_.update(particles, box_offset_);
}

template <int Dim>
OpenExchange<Dim> BoundaryBlocks<Dim>::exchange(ParticleSet<Dim>& particles, std::size_t& n_real,
                                                double time, bool rebuild_expected,
                                                double support) {
  OpenExchange<Dim> result;
  // Only when something crosses: removing or joining erases the boundary blocks.
  bool due = false;
  if (buffer_) {
    buffer_->set_time(time);
    due = buffer_->row_ready();
  }
  for (const auto& o : outflows_) {
    for (std::size_t i = 0; i < n_real && !due; ++i) {
      const double e = o.beyond_by(particles.x[i]);
      due = e > 0.0 && (rebuild_expected || e > support * particles.h[i]);
    }
  }
  if (!due) return result;
  BoundaryFlux<Dim>& in = result.joined;
  BoundaryFlux<Dim>& out = result.removed;
  for (auto& o : outflows_) {
    o.set_time(time);
    const BoundaryFlux<Dim> f = o.remove(particles, n_real);
    n_real -= f.particles;
    out.particles += f.particles;
    out.totals.mass += f.totals.mass;
    out.totals.momentum += f.totals.momentum;
    out.totals.kinetic += f.totals.kinetic;
    out.totals.thermal += f.totals.thermal;
  }
  particles.resize(n_real);
  if (buffer_) {
    buffer_->set_time(time);
    in = buffer_->refill(particles, n_real);
    n_real += in.particles;
    result.inflow_rows_joined = buffer_->rows_joined();
    result.inflow_rows_made = buffer_->rows_made();
  }
  if (n_real == 0) throw std::runtime_error("simulation: every particle left the domain");
  joined_ += in.particles;
  removed_ += out.particles;
  box_offset_ = n_real;
  result.happened = true;
  return result;
}

template <int Dim>
std::size_t BoundaryBlocks<Dim>::reflect(ParticleSet<Dim>& particles, std::size_t n_real) const {
  std::size_t count = reflect_at_walls(particles, n_real, spec_.box_faces);
  if constexpr (Dim == 2) {
    if (!outlines_.empty()) {
      count += reflect_out_of_bodies(particles, n_real, std::span<const BodyOutline>(outlines_));
    }
  }
  return count;
}

template <int Dim>
std::vector<ParticleSet<Dim>> BoundaryBlocks<Dim>::departed() const {
  std::vector<ParticleSet<Dim>> out;
  for (const auto& o : outflows_) out.push_back(o.departed_state());
  return out;
}

template <int Dim>
void BoundaryBlocks<Dim>::restore_departed(std::vector<ParticleSet<Dim>> departed) {
  if (departed.size() != outflows_.size()) {
    throw std::invalid_argument("restore_departed: " + std::to_string(departed.size())
                                + " sets for " + std::to_string(outflows_.size()) + " outflows");
  }
  for (std::size_t k = 0; k < departed.size(); ++k) {
    outflows_[k].restore_departed(std::move(departed[k]));
  }
}

template class BoundaryBlocks<1>;
template class BoundaryBlocks<2>;
template class BoundaryBlocks<3>;

}  // namespace shockbench::solver
