#pragma once
// Cell-linked list: the production neighbour search of the solver.
//
// Neighbour rule (the same as brute_force_neighbours, the test oracle): pair (i, j), j != i, is
// listed when
//     |x_i - x_j| < support * (1 + skin) * max(h_i, h_j)
// (gather or scatter: within the support of either particle), with the minimum-image separation
// in the box's periodic directions. With skin = 0 the lists are exact: the same sets as the
// oracle, decided with the oracle's double-precision arithmetic.
//
// Algorithm. The grid is built over the box in periodic directions and over the particles'
// bounding box in open directions (ghosts beyond a wall are fine). The cell size is at least the
// typical interaction radius; for a spread of h the stencil reaches ceil(r_max / cell) cells and
// a pair of cells is skipped when their closest points are farther apart than the larger
// interaction radius of the two cells. Particles are binned with a stable counting sort; their
// positions relative to their cell's corner are copied, in cell order, into contiguous float
// arrays (small numbers, so float keeps ~1e-7 of the cell size). For each home cell the
// particles of its neighbouring cells, shifted into the home cell's frame (which is where
// periodic images are handled, once per cell), are gathered into one buffer, dropping those out
// of reach of the whole home cell; each home particle is then scanned against that buffer, 16 (or
// 8) candidates per instruction. Candidates within a tiny round-off band of the threshold are
// re-decided in double precision with the oracle's formula, so the float filter neither loses nor
// adds a pair.
//
// Typical use, once per step:
//     if (cells.needs_rebuild(particles)) {
//       cells.build(particles, box);
//       cells.sort_by_cell(particles);  // optional, for locality; keeps the lists valid
//       cells.neighbours(list);         // reuse `list` (and `cells`): no allocation
//     }
// The lists describe the particles as they were at the last build.
//
// Verlet skin. With skin s > 0 the lists hold every pair within (1 + s) times the interaction
// radius at the last build. With d_i = x_i - x0_i the displacement since the build (minimum
// image) and c ANY common vector, they still contain every true neighbour (radius
// support*max(h_i, h_j), current positions and h) as long as
//     2 * max_i |d_i - c|  <=  min_i support * ((1 + s) * h0_i - h_i)        (*)
// where x0, h0 are the positions and smoothing lengths at the last build. Proof: for a true
// neighbour pair with h_i >= h_j,
//     |x0_i - x0_j| <= |x_i - x_j| + |d_i - c| + |d_j - c| < support h_i + support((1+s) h0_i -
//     h_i)
//                   = (1+s) support h0_i <= (1+s) support max(h0_i, h0_j).
// Only relative motion uses up the skin. drift() takes c = the midrange of the displacements
// (per component), so a stream that carries the whole set along (the wind tunnel's inflow at
// u = 3, the stagnant gas behind its bow shock at u ~ 0) uses half the skin it would with c = 0:
// the lists last about twice as many steps. For unchanged h and c = 0, (*) reads "no particle has
// moved more than half the skin distance s * support * h0_min". needs_rebuild() returns true
// exactly when (*) fails (with a relative safety margin of 1e-12), or when the number of
// particles changed.
//
// Determinism: the grid, the binning and the order of the neighbours within each row depend only
// on the particles and the box, never on the number of OpenMP threads (restarts are bit for bit).
// The order within a row is the cell-stencil order, not increasing j.
//
// Lengths are in the particles' units; support and skin are dimensionless.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <shockbench/solver/core/box.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/neighbours/neighbour_list.hpp>
#include <shockbench/solver/parallel/communicator.hpp>

namespace shockbench::solver {

namespace detail {
class RowWriter;
}

template <int Dim>
class CellList {
 public:
  // support: the kernel support in units of h (2 for the cubic spline), > 0.
  // skin: the relative Verlet skin s >= 0 (lists reach (1 + s) times the interaction radius);
  //   0 gives exact lists.
  explicit CellList(double support, double skin = 0.0);

  // Bins the particles (x, h) into cells. Throws std::invalid_argument when a periodic direction
  // is not longer than twice the interaction radius support * (1 + skin) * max h, when a position
  // or h is not finite or h <= 0, or when there are 2^32 - 64 particles or more. Reuses all
  // buffers: no allocation after the first build of the same size.
  void build(const ParticleSet<Dim>& particles, const Box<Dim>& box);

  // order[k] is the particle that comes k-th in cell order: particles.permute(sort_order())
  // sorts the particles by cell (stable: increasing index within a cell).
  std::span<const std::size_t> sort_order() const { return order_; }

  // Sorts the particles by cell (permute(sort_order())) and relabels this list to match, so that
  // neighbours() needs no rebuild. `particles` must be the set of the last build.
  void sort_by_cell(ParticleSet<Dim>& particles);

  // The neighbour lists of the last build, one row for every particle (j != i). `out`'s storage
  // is reused; pass the same object at every rebuild to avoid allocation. OpenMP-parallel.
  void neighbours(NeighbourList& out);
  NeighbourList neighbours() {
    NeighbourList out;
    neighbours(out);
    return out;
  }

  // How the particles moved since the last build: the two sides of criterion (*), and the
  // largest plain displacement |d_i| of the first `n_anchored` particles (for a caller whose
  // boundary images were made from those particles' positions at the build: see simulation.cpp).
  struct Drift {
    double spread = 0.0;    // max_i |d_i - c|, c the midrange of the d_i
    double anchored = 0.0;  // max_{i < n_anchored} |d_i|
    double slack = 0.0;     // min_i support ((1 + s) h0_i - h_i)
    bool valid = false;     // the set of the last build, every d_i and slack finite
    // (*) holds, with a relative safety margin of 1e-12 against round-off.
    bool lists_hold() const { return valid && 2.0 * spread <= slack - 1e-12 * std::abs(slack); }
  };
  // With `comm` (a decomposed run: each rank's set of owned, halo and image particles), the
  // extremes are taken over every rank's set, whose union is the serial run's: every rank gets
  // the drift the serial run measures.
  Drift drift(const ParticleSet<Dim>& particles, std::size_t n_anchored = 0,
              const Communicator* comm = nullptr) const;

  // True when the lists of the last build may miss a true neighbour of the current particles:
  // criterion (*) above fails, or the number of particles changed.
  bool needs_rebuild(const ParticleSet<Dim>& particles) const {
    return !drift(particles).lists_hold();
  }

  double support() const { return support_; }
  double skin() const { return skin_; }
  std::size_t size() const { return n_; }
  // Largest support * (1 + skin) * h of the last build.
  double interaction_radius() const { return r_max_; }
  // Cells per direction and the cell edge lengths of the last build.
  const std::array<int, Dim>& cells() const { return cells_; }
  const std::array<double, Dim>& cell_size() const { return cell_size_; }
  // Linear index (x fastest) of the cell that holds position x in the last build's grid.
  std::uint32_t cell_index(const Vec<Dim>& x) const;

 private:
  struct Candidate {                // a neighbouring cell, seen in one periodic image
    std::uint32_t begin, end;       // its particles in cell order
    std::array<float, Dim> offset;  // subtracted to move it into the home cell's frame
    std::array<int, Dim> image;     // periodic image: the cell is seen shifted by image * L
  };
  struct Block {  // the scratch and output of one thread in neighbours()
    std::vector<std::uint32_t> buffer;
    std::vector<std::uint32_t> stage;  // staging of the rows on their way into the output
    std::vector<Candidate> candidates;
    std::vector<std::uint32_t> cell_start;  // where each candidate cell begins in the gather
    std::array<std::vector<float>, Dim> x;  // gathered candidates, in the home cell's frame
    std::vector<float> r2;
    std::vector<std::uint32_t> id;
    std::vector<std::uint32_t> scratch;  // the second row of a pair scan
    std::size_t used = 0;
  };
  struct Offset {  // one entry of the cell stencil
    std::array<int, Dim> delta;
    double dmin2;  // squared distance between the closest points of the two cells
  };

  // What the build measured over the particles (combine_chunks).
  struct Extent {
    std::array<double, Dim> lo{}, hi{};                // bounding box of the positions
    double h_max = 0.0, h_sum = 0.0, h_sum_dim = 0.0;  // largest h, sums of h and h^Dim
  };
  // Per chunk of kSumChunk particles: bmin[Dim], bmax[Dim], hmax, bad, sum h, sum h^Dim.
  static constexpr std::size_t kChunkStride = 2 * Dim + 4;

  // The steps of build(), in order.
  void check_input(const ParticleSet<Dim>& particles, const Box<Dim>& box) const;
  void summarise_chunks(const ParticleSet<Dim>& particles);
  Extent combine_chunks(std::size_t n) const;
  void size_grid(const Extent& extent, std::size_t n);
  std::size_t count_cells(const ParticleSet<Dim>& particles);
  void scatter_by_cell(std::size_t runs);
  void copy_rows(const ParticleSet<Dim>& particles);
  void copy_cells(const ParticleSet<Dim>& particles);

  std::array<int, Dim> cell_coords(const Vec<Dim>& x) const;
  void make_grid(const std::array<double, Dim>& bmin, const std::array<double, Dim>& bmax,
                 double r_typical);
  void make_stencil();
  std::uint32_t gather_home(Block& block, std::uint32_t cell) const;
  // Rows of the particles ka and kb (one row if kb == ka) of the gathered home cell.
  std::array<std::uint32_t, 2> scan_particles(Block& block, std::uint32_t gathered,
                                              std::uint32_t ka, std::uint32_t kb,
                                              detail::RowWriter& writer) const;
  std::size_t fill_block(Block& block, std::size_t first, std::size_t last,
                         std::vector<std::uint32_t>& dst);
  bool exact_pair(std::uint32_t i, std::uint32_t j, const Candidate& cell) const;

  double support_;
  double skin_;
  Box<Dim> box_{};
  std::size_t n_ = 0;
  double r_max_ = 0.0;
  bool sorted_ = true;       // order_ is the identity
  bool input_order_ = true;  // neighbours() visits particles in index order (see .cpp)

  // Grid.
  std::array<int, Dim> cells_{};
  std::array<double, Dim> cell_size_{};
  std::array<double, Dim> origin_{};
  std::array<int, Dim> reach_{};  // stencil half-width in cells
  std::size_t cell_count_ = 0;
  std::size_t pairs_estimate_ = 0;  // to size the output of the first neighbours() call
  float band_ = 0.0f;      // float round-off bound on squared distances (see cell_list.cpp)
  bool aliasing_ = false;  // a small periodic grid makes the stencil see a cell twice
  std::vector<Offset> stencil_;

  // Binning, in cell order k (padded for the 16-wide loads).
  std::vector<std::uint32_t> cell_start_;    // cell c holds k in [cell_start_[c], cell_start_[c+1])
  std::vector<std::uint32_t> cursor_;        // counting-sort scratch
  std::vector<float> cell_r2_;               // largest interaction radius^2 of each cell
  std::vector<std::uint32_t> cell_of_;       // cell of particle i (input order)
  std::vector<double> partial_h_;            // per-chunk statistics (thread-count independent)
  std::vector<std::size_t> order_;           // k -> particle
  std::vector<std::size_t> position_of_;     // particle -> k (used only when !sorted_)
  std::array<std::vector<float>, Dim> rel_;  // position relative to its cell's corner
  std::vector<float> r2_;                    // interaction radius^2
  std::vector<std::uint32_t> id_;            // particle index as stored in the lists

  // State at the last build (input order), for needs_rebuild and the exact re-decision.
  std::vector<Vec<Dim>> x0_;
  std::vector<double> h0_;

  // neighbours() scratch.
  std::vector<Block> blocks_;
  std::vector<std::uint32_t> row_count_;  // per particle of the traversal order
  std::vector<std::size_t> row_begin_;    // cell-order traversal: per k, in its block's buffer
  std::vector<std::size_t> block_first_;  // traversal range of each block
  std::vector<std::size_t> block_start_;  // first particle of each block, in traversal order
  std::vector<std::size_t> block_base_;   // first entry of each block in the output
};

}  // namespace shockbench::solver
