#include <cmath>

#include <shockbench/solver/regularization/level_nodes.hpp>

namespace shockbench::solver {

template <int Dim>
LevelNodes<Dim> make_level_nodes(const LevelGrid<Dim>& grid,
                                 const BodyPredicate<Dim>& inside_body) {
  LevelNodes<Dim> nodes;
  std::size_t expected = 0;
  for (const std::uint8_t k : grid.level) expected += std::size_t{1} << (k * Dim);
  nodes.x.reserve(expected);
  nodes.level.reserve(expected);
  nodes.volume.reserve(expected);

  const double coarse_volume = grid.cell_volume();
  for (std::size_t c = 0; c < grid.size(); ++c) {
    const int k = grid.level[c];
    const std::size_t per_axis = std::size_t{1} << k;
    const std::size_t count = std::size_t{1} << (k * Dim);
    const Vec<Dim> sub = grid.cell_size / static_cast<double>(per_axis);
    const auto cell = grid.coords(c);
    const double volume = std::ldexp(coarse_volume, -k * Dim);
    for (std::size_t s = 0; s < count; ++s) {
      std::size_t rest = s;
      Vec<Dim> x;
      for (int a = 0; a < Dim; ++a) {
        const std::size_t i = cell[a] * per_axis + rest % per_axis;
        rest /= per_axis;
        // Centre of fine row i of this level: computed from the global row index so that the
        // lattice of a level is the same set of points whichever cell it is generated in.
        x[a] = grid.lo[a] + (static_cast<double>(i) + 0.5) * sub[a];
      }
      if (inside_body && inside_body(x)) continue;
      nodes.x.push_back(x);
      nodes.level.push_back(static_cast<std::uint8_t>(k));
      nodes.volume.push_back(volume);
    }
  }
  return nodes;
}

template LevelNodes<1> make_level_nodes<1>(const LevelGrid<1>&, const BodyPredicate<1>&);
template LevelNodes<2> make_level_nodes<2>(const LevelGrid<2>&, const BodyPredicate<2>&);
template LevelNodes<3> make_level_nodes<3>(const LevelGrid<3>&, const BodyPredicate<3>&);

}  // namespace shockbench::solver
