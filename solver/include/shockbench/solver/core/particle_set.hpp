#pragma once
// Structure-of-arrays storage of an SPH particle set in Dim = 1, 2, 3 dimensions.
//
// Rule: every per-particle quantity that survives from one step to the next lives here (not in an
// integrator or a loop driver), so that sorting by cell, removing outflow particles, appending
// inflow particles and the wholesale remap of regularization are one `permute`/`resize` each and
// can never leave a scratch array out of step.

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <tuple>
#include <type_traits>
#include <vector>

#include <shockbench/solver/core/vector.hpp>

namespace shockbench::solver {

template <int Dim>
struct ParticleSet {
  static_assert(Dim >= 1 && Dim <= 3);
  using Vector = Vec<Dim>;
  static constexpr int dim = Dim;

  // Kinematics.
  std::vector<Vector> x;  // position
  std::vector<Vector> v;  // velocity
  std::vector<Vector> a;  // acceleration dv/dt at the last force evaluation

  // Thermodynamics (per unit mass where it says so).
  std::vector<double> m;      // mass
  std::vector<double> rho;    // summation density
  std::vector<double> u;      // specific internal energy
  std::vector<double> dudt;   // du/dt at the last force evaluation
  std::vector<double> p;      // pressure (equation of state)
  std::vector<double> cs;     // sound speed
  std::vector<double> h;      // smoothing length
  std::vector<double> omega;  // grad-h term Omega (Springel & Hernquist 2002 eq. 8); 1 for fixed h

  // Dissipation switches and the velocity-field derivatives they read.
  std::vector<double> alpha;      // artificial viscosity parameter of this particle
  std::vector<double> dalpha_dt;  // rate of alpha (Morris-Monaghan) at the last evaluation
  std::vector<double> div_v;      // SPH estimate of div v
  std::vector<double> curl_v;     // |curl v| (0 in 1D)
  std::vector<double> ddiv_v_dt;  // d(div v)/dt (Cullen-Dehnen 2010 eq. 9 estimate)

  // Identity and refinement.
  std::vector<std::int64_t> id;     // unique, stable across sorting; negative for ghosts
  std::vector<std::uint8_t> level;  // smoothing-length level k of Regularized SPH (0 = coarsest)

  std::size_t size() const { return x.size(); }
  bool empty() const { return x.empty(); }

  // Pointers to every per-particle array, the one list that every whole-set operation reads.
  static constexpr auto fields() {
    return std::make_tuple(
        &ParticleSet::x, &ParticleSet::v, &ParticleSet::a, &ParticleSet::m, &ParticleSet::rho,
        &ParticleSet::u, &ParticleSet::dudt, &ParticleSet::p, &ParticleSet::cs, &ParticleSet::h,
        &ParticleSet::omega, &ParticleSet::alpha, &ParticleSet::dalpha_dt, &ParticleSet::div_v,
        &ParticleSet::curl_v, &ParticleSet::ddiv_v_dt, &ParticleSet::id, &ParticleSet::level);
  }

  // Applies f to every per-particle array.
  template <typename F>
  void for_each_field(F&& f) {
    std::apply([&](auto... member) { (f(this->*member), ...); }, fields());
  }
  template <typename F>
  void for_each_field(F&& f) const {
    std::apply([&](auto... member) { (f(this->*member), ...); }, fields());
  }

  // New particles are zero in every field (vectors too: Eigen's default constructor leaves
  // them uninitialised), with Omega = 1.
  void resize(std::size_t n) {
    const std::size_t old = size();
    for_each_field([n](auto& field) {
      using T = typename std::remove_reference_t<decltype(field)>::value_type;
      if constexpr (std::is_same_v<T, Vector>) {
        field.resize(n, Vector::Zero());
      } else {
        field.resize(n, T{});
      }
    });
    for (std::size_t i = old; i < n; ++i) omega[i] = 1.0;
  }
  void reserve(std::size_t n) {
    for_each_field([n](auto& field) { field.reserve(n); });
  }

  // Reorders every field so that new index i holds old particle order[i]. `order` must name
  // indices below size(); particles it does not name are dropped (outflow, remap).
  void permute(std::span<const std::size_t> order) {
    for_each_field([&](auto& field) {
      std::remove_reference_t<decltype(field)> out(order.size());
      for (std::size_t i = 0; i < order.size(); ++i) out[i] = field[order[i]];
      field.swap(out);
    });
  }

  // Keeps the particles i < keep.size() with keep[i] != 0, in order, and drops the others and
  // every particle after keep.size(). A kept particle only ever moves down, so this works in
  // place and never reallocates (outflow removal, the departed layer's pruning).
  void keep_where(std::span<const std::uint8_t> keep) {
    std::size_t kept = 0;
    for (const std::uint8_t k : keep) kept += k != 0 ? 1 : 0;
    if (kept < keep.size()) {
      for_each_field([&](auto& field) {
        std::size_t w = 0;
        for (std::size_t i = 0; i < keep.size(); ++i) {
          if (keep[i] != 0) field[w++] = field[i];
        }
      });
    }
    resize(kept);
  }

  // Appends a copy of particle i of `other`, every field.
  void push_back_from(const ParticleSet& other, std::size_t i) {
    std::apply([&](auto... member) { ((this->*member).push_back((other.*member)[i]), ...); },
               fields());
  }

  // Throws std::logic_error if the arrays differ in length (a bug, never bad input).
  void check_consistent() const {
    const std::size_t n = size();
    for_each_field([n](const auto& field) {
      if (field.size() != n) throw std::logic_error("ParticleSet: field arrays differ in length");
    });
  }
};

}  // namespace shockbench::solver
