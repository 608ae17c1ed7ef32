// Cell list: the neighbour loop. For each home cell the candidates of its neighbouring cells are
// gathered once into a contiguous buffer; each of its particles is then scanned against it.
//
// Two traversals, chosen at build time:
//  - input order, when consecutive particles mostly share a cell (sorted by cell, or a lattice):
//    particles are visited in index order, gathering again only when the cell changes, so the
//    rows are produced in their final order;
//  - cell order otherwise (scattered memory order): rows are produced cell by cell, then copied
//    into particle order.
// Each thread takes a contiguous range (of particles or of cells) and writes its rows into its own
// buffer (thread 0 straight into the output when it can); the buffers are then concatenated. A
// row depends only on the particles, never on the partition, so the lists are the same for any
// number of threads.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "neighbours/cell_exact.hpp"
#include "neighbours/cell_scan.hpp"
#include "neighbours/row_writer.hpp"
#include <omp.h>

#include <shockbench/solver/neighbours/cell_list.hpp>

namespace shockbench::solver {
namespace {

// Below this many particles per thread the threads cost more than they save.
constexpr std::size_t kParticlesPerThread = 1024;
// Cell-pair pruning compares bounds with this relative slack (as in cell_list.cpp).
constexpr double kPruneSlack = 1e-6;
// The gather keeps candidates within (1 + slack) of the reach of the home cell, plus the band.
constexpr float kGatherSlack = 1e-5f;
// How many rows ahead the unsorted copy prefetches its source.
constexpr std::size_t kPrefetch = 8;

int floor_div(int a, int b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

}  // namespace

template <int Dim>
bool CellList<Dim>::exact_pair(std::uint32_t i, std::uint32_t j, const Candidate& cell) const {
  if (!detail::oracle_pair<Dim>(box_, x0_[i], x0_[j], h0_[i], h0_[j], support_ * (1.0 + skin_))) {
    return false;
  }
  if (!aliasing_) return true;
  // A small periodic grid shows a cell under two images; accept the pair only from the visit of
  // its minimum image (the other image is farther than L/2 > interaction radius away).
  const Vec<Dim> wi = box_.wrap(x0_[i]);
  const Vec<Dim> wj = box_.wrap(x0_[j]);
  for (int d = 0; d < Dim; ++d) {
    if (!box_.periodic[d]) continue;
    const double length = box_.hi[d] - box_.lo[d];
    if (!(std::abs(wi[d] - (wj[d] + cell.image[d] * length)) < 0.5 * length)) return false;
  }
  return true;
}

template <int Dim>
std::uint32_t CellList<Dim>::gather_home(Block& block, std::uint32_t cell) const {
  detail::Candidates<Dim> cells{};
  for (int d = 0; d < Dim; ++d) cells.x[d] = rel_[d].data();
  cells.r2 = r2_.data();
  cells.id = id_.data();
  std::array<float, Dim> cell_size{};
  for (int d = 0; d < Dim; ++d) cell_size[d] = static_cast<float>(cell_size_[d]);
  std::array<int, Dim> c{};
  std::uint32_t rest = cell;
  for (int d = 0; d < Dim; ++d) {
    c[d] = static_cast<int>(rest % static_cast<std::uint32_t>(cells_[d]));
    rest /= static_cast<std::uint32_t>(cells_[d]);
  }
  // The neighbouring cells of this home cell, with their periodic images. A cell at stencil
  // offset delta is moved into the home cell's frame (corner at the origin) by subtracting
  // -delta * cell; cells whose closest points are beyond the larger interaction radius of the
  // two cells are skipped.
  block.candidates.clear();
  std::size_t candidates = 0;
  const float home_r2 = cell_r2_[cell];
  for (const Offset& offset : stencil_) {
    Candidate cand{};
    std::uint32_t other = 0;
    bool inside = true;
    for (int d = Dim - 1; d >= 0; --d) {
      int u = c[d] + offset.delta[d];
      if (box_.periodic[d]) {
        cand.image[d] = floor_div(u, cells_[d]);
        u -= cand.image[d] * cells_[d];
      } else if (u < 0 || u >= cells_[d]) {
        inside = false;
        break;
      }
      other = other * static_cast<std::uint32_t>(cells_[d]) + static_cast<std::uint32_t>(u);
      cand.offset[d] = static_cast<float>(-offset.delta[d] * cell_size_[d]);
    }
    if (!inside) continue;
    cand.begin = cell_start_[other];
    cand.end = cell_start_[other + 1];
    if (cand.begin == cand.end) continue;
    if (!(offset.dmin2 * (1.0 - kPruneSlack) < std::max(home_r2, cell_r2_[other]))) continue;
    block.candidates.push_back(cand);
    candidates += cand.end - cand.begin;
  }
  // Gather them into one buffer in the home frame, without the candidates out of reach.
  const std::size_t room = candidates + 16;
  if (block.r2.size() < room) {
    for (int d = 0; d < Dim; ++d) block.x[d].resize(room + room / 2);
    block.r2.resize(room + room / 2);
    block.id.resize(room + room / 2);
    block.scratch.resize(room + room / 2);
  }
  detail::CandidateBuffer<Dim> buffer{};
  for (int d = 0; d < Dim; ++d) buffer.x[d] = block.x[d].data();
  buffer.r2 = block.r2.data();
  buffer.id = block.id.data();
  block.cell_start.resize(block.candidates.size() + 1);
  std::uint32_t gathered = 0;
  for (std::size_t r = 0; r < block.candidates.size(); ++r) {
    const Candidate& cand = block.candidates[r];
    block.cell_start[r] = gathered;
    gathered = detail::gather<Dim>(cells, cand.begin, cand.end, cand.offset, cell_size, home_r2,
                                   kGatherSlack, band_, buffer, gathered);
  }
  block.cell_start[block.candidates.size()] = gathered;
  return gathered;
}

template <int Dim>
std::array<std::uint32_t, 2> CellList<Dim>::scan_particles(Block& block, std::uint32_t gathered,
                                                           std::uint32_t ka, std::uint32_t kb,
                                                           detail::RowWriter& writer) const {
  detail::Candidates<Dim> local{{}, block.r2.data(), block.id.data()};
  for (int d = 0; d < Dim; ++d) local.x[d] = block.x[d].data();
  const bool two = kb != ka;
  std::uint32_t* const row = writer.reserve((two ? 2 : 1) * std::size_t(gathered));
  std::array<float, Dim> pa{}, pb{};
  for (int d = 0; d < Dim; ++d) {
    pa[d] = rel_[d][ka];
    pb[d] = rel_[d][kb];
  }
  const std::uint32_t ia = id_[ka], ib = id_[kb];
  const auto exact_for = [&](std::uint32_t i) {
    return [&block, this, i](std::uint32_t pos) {
      const auto it = std::upper_bound(block.cell_start.begin(), block.cell_start.end(), pos);
      return exact_pair(i, block.id[pos],
                        block.candidates[std::size_t(it - block.cell_start.begin()) - 1]);
    };
  };
  if (!two) {
    std::uint32_t* const end =
        detail::scan<Dim>(local, gathered, pa, r2_[ka], band_, ia, row, exact_for(ia));
    writer.commit(end);
    return {static_cast<std::uint32_t>(end - row), 0};
  }
  const auto ends =
      detail::scan_pair<Dim>(local, gathered, pa, r2_[ka], ia, exact_for(ia), pb, r2_[kb], ib,
                             exact_for(ib), band_, row, block.scratch.data());
  writer.commit(ends[1]);
  return {static_cast<std::uint32_t>(ends[0] - row), static_cast<std::uint32_t>(ends[1] - ends[0])};
}

template <int Dim>
std::size_t CellList<Dim>::fill_block(Block& block, std::size_t first, std::size_t last,
                                      std::vector<std::uint32_t>& dst) {
  detail::RowWriter writer(dst, block.stage);
  if (input_order_) {  // first, last: particles; pairs of consecutive particles in one cell
    std::uint32_t home = std::numeric_limits<std::uint32_t>::max();
    std::uint32_t gathered = 0;
    const auto k_of = [&](std::size_t i) {
      return static_cast<std::uint32_t>(sorted_ ? i : position_of_[i]);
    };
    for (std::size_t i = first; i < last;) {
      if (cell_of_[i] != home) {
        home = cell_of_[i];
        gathered = gather_home(block, home);
      }
      const bool two = i + 1 < last && cell_of_[i + 1] == home;
      const auto counts = scan_particles(block, gathered, k_of(i), k_of(two ? i + 1 : i), writer);
      row_count_[i] = counts[0];
      if (two) row_count_[i + 1] = counts[1];
      i += two ? 2 : 1;
    }
  } else {  // first, last: cells
    for (std::size_t cell = first; cell < last; ++cell) {
      if (cell_start_[cell] == cell_start_[cell + 1]) continue;
      const std::uint32_t gathered = gather_home(block, static_cast<std::uint32_t>(cell));
      for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1];) {
        const bool two = k + 1 < cell_start_[cell + 1];
        row_begin_[k] = writer.size();
        const auto counts = scan_particles(block, gathered, k, two ? k + 1 : k, writer);
        row_count_[k] = counts[0];
        if (two) {
          row_begin_[k + 1] = row_begin_[k] + counts[0];
          row_count_[k + 1] = counts[1];
        }
        k += two ? 2 : 1;
      }
    }
  }
  writer.finish();
  return writer.size();
}

template <int Dim>
void CellList<Dim>::neighbours(NeighbourList& out) {
  const std::size_t n = n_;
  out.offset.resize(n + 1);
  out.offset[0] = 0;
  if (n == 0) {
    out.index.clear();
    return;
  }
  const int blocks = static_cast<int>(std::clamp<std::size_t>(
      n / kParticlesPerThread, 1, static_cast<std::size_t>(omp_get_max_threads())));
  const std::size_t nb = std::size_t(blocks);
  if (blocks_.size() < nb) blocks_.resize(nb);
  row_count_.resize(n);
  row_begin_.resize(input_order_ ? 0 : n);
  // Block b's range: particles [first[b], first[b+1]) in input order; in cell order, the cells
  // from the one holding the (b n / blocks)-th particle of the cell order. start[b]: its first
  // particle (in the order of the traversal).
  std::vector<std::size_t>& first = block_first_;
  std::vector<std::size_t>& start = block_start_;
  first.resize(nb + 1);
  start.resize(nb + 1);
  for (std::size_t b = 0; b <= nb; ++b) {
    const std::size_t k = b * n / nb;
    if (input_order_) {
      first[b] = k;
    } else if (b == nb) {
      first[b] = cell_count_;
    } else {
      const auto it = std::upper_bound(cell_start_.begin(), cell_start_.end(), k);
      first[b] = std::max(b == 0 ? 0 : first[b - 1],
                          static_cast<std::size_t>(it - cell_start_.begin()) - 1);
    }
    start[b] = input_order_ ? first[b] : cell_start_[first[b]];
  }
  if (!input_order_) {
    first[0] = 0;
    start[0] = 0;
  }
#pragma omp parallel for schedule(static, 1) num_threads(blocks)
  for (int b = 0; b < blocks; ++b) {
    Block& block = blocks_[std::size_t(b)];
    std::vector<std::uint32_t>& dst = (input_order_ && b == 0) ? out.index : block.buffer;
    const double share = double(start[std::size_t(b) + 1] - start[std::size_t(b)]) / double(n);
    const auto expected = static_cast<std::size_t>(share * double(pairs_estimate_)) + 64;
    if (dst.capacity() < expected) dst.reserve(expected);
    block.used = fill_block(block, first[std::size_t(b)], first[std::size_t(b) + 1], dst);
  }
  std::vector<std::size_t>& base = block_base_;
  base.resize(nb + 1);
  base[0] = 0;
  for (std::size_t b = 0; b < nb; ++b) base[b + 1] = base[b] + blocks_[b].used;
  const std::size_t total = base[nb];
  out.index.resize(total);

  if (input_order_) {
    // Rows are in particle order: offsets from the block bases, then concatenate.
#pragma omp parallel for schedule(static, 1) num_threads(blocks)
    for (int b = 0; b < blocks; ++b) {
      std::size_t offset = base[std::size_t(b)];
      for (std::size_t i = start[std::size_t(b)]; i < start[std::size_t(b) + 1]; ++i) {
        out.offset[i] = offset;
        offset += row_count_[i];
      }
      if (b > 0 && blocks_[std::size_t(b)].used > 0) {
        std::memcpy(out.index.data() + base[std::size_t(b)], blocks_[std::size_t(b)].buffer.data(),
                    blocks_[std::size_t(b)].used * sizeof(std::uint32_t));
      }
    }
    out.offset[n] = total;
    return;
  }
  // Rows are in cell order: lay them out in particle order, each thread streaming one contiguous
  // range of the output.
  for (std::size_t i = 0; i < n; ++i) {
    out.offset[i + 1] = out.offset[i] + row_count_[position_of_[i]];
  }
#pragma omp parallel for schedule(static, 1) num_threads(blocks)
  for (int t = 0; t < blocks; ++t) {
    const std::size_t i0 = n * std::size_t(t) / nb;
    const std::size_t i1 = n * std::size_t(t + 1) / nb;
    detail::RowWriter writer(out.index.data() + out.offset[i0], blocks_[std::size_t(t)].stage);
    const auto source = [&](std::size_t k) {
      std::size_t b = 0;
      while (b + 1 < nb && start[b + 1] <= k) ++b;
      return blocks_[b].buffer.data() + row_begin_[k];
    };
    for (std::size_t i = i0; i < i1; ++i) {
      // The rows are read in an order the hardware prefetcher cannot guess: ask ahead.
      if (i + kPrefetch < i1) {
        const std::size_t ahead = position_of_[i + kPrefetch];
        const char* line = reinterpret_cast<const char*>(source(ahead));
        for (std::uint32_t e = 0; e < row_count_[ahead]; e += 16) __builtin_prefetch(line + 4 * e);
      }
      const std::size_t k = position_of_[i];
      const std::uint32_t count = row_count_[k];
      const std::uint32_t* from = source(k);
      std::uint32_t* to = writer.reserve(count);
      // Whole 16-entry chunks: the source has 16 entries of padding, the stage 16 of overrun.
      for (std::uint32_t e = 0; e < count; e += 16) std::memcpy(to + e, from + e, 64);
      writer.commit(to + count);
    }
    writer.finish();
  }
}

template void CellList<1>::neighbours(NeighbourList&);
template void CellList<2>::neighbours(NeighbourList&);
template void CellList<3>::neighbours(NeighbourList&);

}  // namespace shockbench::solver
