#pragma once
// Static, user-prescribed refinement regions (docs/method.md sec. 2 item 2: "allow static,
// user-prescribed regions"), given as data from a case file.
//
// The level of a point is the highest level of the regions that contain it, 0 where none does.
// A level-grid cell takes the level of its centre, so regions whose faces lie on coarse cell
// faces are reproduced exactly; any other region is rounded to whole coarse cells.

#include <vector>

#include <shockbench/solver/core/vector.hpp>
#include <shockbench/solver/levels/levels.hpp>

namespace shockbench::solver {

// The half-open box [lo, hi) at one level.
template <int Dim>
struct LevelRegion {
  int level = 0;
  Vec<Dim> lo = Vec<Dim>::Zero();
  Vec<Dim> hi = Vec<Dim>::Zero();
};

// A simple polygon (2D only), vertices in order (either orientation), at one level. A point is
// inside by the even-odd (crossing-number) rule.
struct LevelPolygon {
  int level = 0;
  std::vector<Vec<2>> vertices;
};

template <int Dim>
struct LevelRegions {
  std::vector<LevelRegion<Dim>> boxes;
  std::vector<LevelPolygon> polygons;  // must be empty unless Dim == 2

  // Throws std::invalid_argument (naming the region) if a level is outside [0, max_level], a box
  // has hi <= lo on an axis, a polygon has fewer than 3 vertices, or polygons are given for
  // Dim != 2.
  void validate(int max_level) const;
};

// Even-odd point-in-polygon test (a point on an edge may fall either way).
bool inside_polygon(const std::vector<Vec<2>>& vertices, const Vec<2>& x);

// Highest level of the regions containing x; 0 if none.
template <int Dim>
int level_at(const LevelRegions<Dim>& regions, const Vec<Dim>& x);

// Raises every cell of the grid to at least the level of its centre (never lowers one).
// Throws std::invalid_argument if the regions are invalid for levels.max_level.
template <int Dim>
void apply_level_regions(LevelGrid<Dim>& grid, const LevelRegions<Dim>& regions,
                         const LevelHierarchy& levels);

}  // namespace shockbench::solver
