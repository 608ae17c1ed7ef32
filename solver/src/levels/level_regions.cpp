#include <algorithm>
#include <stdexcept>
#include <string>

#include <shockbench/solver/levels/level_regions.hpp>

namespace shockbench::solver {

template <int Dim>
void LevelRegions<Dim>::validate(int max_level) const {
  const auto check_level = [&](int level, const std::string& what) {
    if (level < 0 || level > max_level) {
      throw std::invalid_argument(what + ".level must be in [0, " + std::to_string(max_level)
                                  + "] (got " + std::to_string(level) + ")");
    }
  };
  for (std::size_t r = 0; r < boxes.size(); ++r) {
    const std::string what = "level region " + std::to_string(r);
    check_level(boxes[r].level, what);
    for (int a = 0; a < Dim; ++a) {
      if (!(boxes[r].hi[a] > boxes[r].lo[a])) {
        throw std::invalid_argument(what + ": hi must exceed lo on axis " + std::to_string(a));
      }
    }
  }
  if (Dim != 2 && !polygons.empty()) {
    throw std::invalid_argument("level polygons are 2D only (got " + std::to_string(Dim) + "D)");
  }
  for (std::size_t r = 0; r < polygons.size(); ++r) {
    const std::string what = "level polygon " + std::to_string(r);
    check_level(polygons[r].level, what);
    if (polygons[r].vertices.size() < 3) {
      throw std::invalid_argument(what + " must have >= 3 vertices (got "
                                  + std::to_string(polygons[r].vertices.size()) + ")");
    }
  }
}

bool inside_polygon(const std::vector<Vec<2>>& v, const Vec<2>& x) {
  bool inside = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    // Edge (v[j], v[i]) crosses the horizontal ray from x to +infinity.
    if ((v[i][1] > x[1]) != (v[j][1] > x[1])) {
      const double t = (x[1] - v[i][1]) / (v[j][1] - v[i][1]);
      if (x[0] < v[i][0] + t * (v[j][0] - v[i][0])) inside = !inside;
    }
  }
  return inside;
}

template <int Dim>
int level_at(const LevelRegions<Dim>& regions, const Vec<Dim>& x) {
  int level = 0;
  for (const auto& box : regions.boxes) {
    if (box.level <= level) continue;
    if ((x.array() >= box.lo.array()).all() && (x.array() < box.hi.array()).all()) {
      level = box.level;
    }
  }
  if constexpr (Dim == 2) {
    for (const auto& polygon : regions.polygons) {
      if (polygon.level > level && inside_polygon(polygon.vertices, x)) level = polygon.level;
    }
  }
  return level;
}

template <int Dim>
void apply_level_regions(LevelGrid<Dim>& grid, const LevelRegions<Dim>& regions,
                         const LevelHierarchy& levels) {
  levels.validate();
  regions.validate(levels.max_level);
  for (std::size_t c = 0; c < grid.size(); ++c) {
    const int k = level_at(regions, grid.centre(c));
    grid.level[c] = static_cast<std::uint8_t>(std::max<int>(grid.level[c], k));
  }
}

#define SHOCKBENCH_INSTANTIATE(D)                                             \
  template struct LevelRegions<D>;                                            \
  template int level_at<D>(const LevelRegions<D>&, const Vec<D>&);            \
  template void apply_level_regions<D>(LevelGrid<D>&, const LevelRegions<D>&, \
                                       const LevelHierarchy&);
SHOCKBENCH_INSTANTIATE(1)
SHOCKBENCH_INSTANTIATE(2)
SHOCKBENCH_INSTANTIATE(3)
#undef SHOCKBENCH_INSTANTIATE

}  // namespace shockbench::solver
