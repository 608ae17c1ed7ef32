#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <shockbench/solver/core/parameter_check.hpp>
#include <shockbench/solver/levels/levels.hpp>

namespace shockbench::solver {

void LevelHierarchy::validate() const {
  require_parameter(h0 > 0.0 && std::isfinite(h0), "LevelHierarchy.h0", "finite and > 0", h0);
  require_parameter(eta > 0.0 && std::isfinite(eta), "LevelHierarchy.eta", "finite and > 0", eta);
  require_parameter(max_level >= 0 && max_level <= max_supported_level, "LevelHierarchy.max_level",
                    "in [0, 10]", max_level);
}

double LevelHierarchy::h(int k) const {
  return std::ldexp(h0, -k);
}
double LevelHierarchy::spacing(int k) const {
  return h(k) / eta;
}

template <int Dim>
std::size_t LevelGrid<Dim>::index(const Coords& c) const {
  std::size_t i = 0;
  for (int a = Dim - 1; a >= 0; --a) i = i * cells[a] + c[a];
  return i;
}

template <int Dim>
typename LevelGrid<Dim>::Coords LevelGrid<Dim>::coords(std::size_t index) const {
  Coords c{};
  for (int a = 0; a < Dim; ++a) {
    c[a] = index % cells[a];
    index /= cells[a];
  }
  return c;
}

template <int Dim>
Vec<Dim> LevelGrid<Dim>::centre(std::size_t index) const {
  const Coords c = coords(index);
  Vec<Dim> x;
  for (int a = 0; a < Dim; ++a) x[a] = lo[a] + (static_cast<double>(c[a]) + 0.5) * cell_size[a];
  return x;
}

template <int Dim>
std::optional<std::size_t> LevelGrid<Dim>::cell_of(const Vec<Dim>& x) const {
  Coords c{};
  for (int a = 0; a < Dim; ++a) {
    const double s = std::floor((x[a] - lo[a]) / cell_size[a]);
    if (!(s >= 0.0) || s >= static_cast<double>(cells[a])) return std::nullopt;
    c[a] = static_cast<std::size_t>(s);
  }
  return index(c);
}

template <int Dim>
int LevelGrid<Dim>::max_level() const {
  return level.empty() ? 0 : *std::max_element(level.begin(), level.end());
}

template <int Dim>
LevelGrid<Dim> make_level_grid(const Box<Dim>& box, const LevelHierarchy& levels) {
  levels.validate();
  LevelGrid<Dim> g;
  g.lo = box.lo;
  g.hi = box.hi;
  g.periodic = box.periodic;
  const double d0 = levels.spacing(0);
  std::size_t n = 1;
  for (int a = 0; a < Dim; ++a) {
    const double length = box.hi[a] - box.lo[a];
    if (!(length > 0.0) || !std::isfinite(length)) {
      throw std::invalid_argument("level grid: box hi must exceed lo on axis " + std::to_string(a));
    }
    g.cells[a] = std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(length / d0)));
    g.cell_size[a] = length / static_cast<double>(g.cells[a]);
    n *= g.cells[a];
  }
  g.level.assign(n, 0);
  return g;
}

#define SHOCKBENCH_INSTANTIATE(D) \
  template struct LevelGrid<D>;   \
  template LevelGrid<D> make_level_grid<D>(const Box<D>&, const LevelHierarchy&);
SHOCKBENCH_INSTANTIATE(1)
SHOCKBENCH_INSTANTIATE(2)
SHOCKBENCH_INSTANTIATE(3)
#undef SHOCKBENCH_INSTANTIATE

}  // namespace shockbench::solver
