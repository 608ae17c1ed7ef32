// Cell list: grid, binning (counting sort), sorting and the rebuild criterion. The neighbour loop
// is in cell_list_neighbours.cpp.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include <shockbench/solver/neighbours/cell_list.hpp>

namespace shockbench::solver {
namespace {

// Cells are at least (1 + margin) times the radius they are built for, and the stencil reaches
// (1 + margin) times the largest radius, so that the round-off of binning (a particle within an
// ulp of a cell face may land in the next cell) can never hide a pair.
constexpr double kGridMargin = 1e-9;
// Cell-pair pruning compares bounds with this relative slack, for the same reason.
constexpr double kPruneSlack = 1e-6;
// Padding past the last particle of the cell-ordered arrays: the scan loads eight at a time.
constexpr std::size_t kPad = 16;
// Chunk of the deterministic sum of h (fixed, so the sum does not depend on the thread count).
constexpr std::size_t kSumChunk = 8192;

const char* axis_name(int k) {
  return k == 0 ? "x" : (k == 1 ? "y" : "z");
}

std::string number(double v) {
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}

}  // namespace

template <int Dim>
CellList<Dim>::CellList(double support, double skin) : support_(support), skin_(skin) {
  if (!(support > 0.0) || !std::isfinite(support)) {
    throw std::invalid_argument("CellList: support must be finite and > 0 (in units of h), got "
                                + number(support));
  }
  if (!(skin >= 0.0) || !std::isfinite(skin)) {
    throw std::invalid_argument("CellList: skin must be finite and >= 0, got " + number(skin));
  }
}

template <int Dim>
std::array<int, Dim> CellList<Dim>::cell_coords(const Vec<Dim>& x) const {
  const Vec<Dim> w = box_.wrap(x);
  std::array<int, Dim> c{};
  for (int k = 0; k < Dim; ++k) {
    const double t = (w[k] - origin_[k]) / cell_size_[k];
    c[k] = t < 1.0 ? 0 : (t >= double(cells_[k] - 1) ? cells_[k] - 1 : static_cast<int>(t));
  }
  return c;
}

template <int Dim>
std::uint32_t CellList<Dim>::cell_index(const Vec<Dim>& x) const {
  const std::array<int, Dim> c = cell_coords(x);
  std::uint32_t index = 0;
  for (int k = Dim - 1; k >= 0; --k) {
    index = index * static_cast<std::uint32_t>(cells_[k]) + static_cast<std::uint32_t>(c[k]);
  }
  return index;
}

template <int Dim>
void CellList<Dim>::make_grid(const std::array<double, Dim>& bmin,
                              const std::array<double, Dim>& bmax, double r_typical) {
  std::array<double, Dim> extent{};
  const double target = r_typical * (1.0 + kGridMargin);
  for (int k = 0; k < Dim; ++k) {
    extent[k] = box_.periodic[k] ? box_.hi[k] - box_.lo[k] : bmax[k] - bmin[k];
    origin_[k] = box_.periodic[k] ? box_.lo[k] : bmin[k];
    const double n = std::floor(extent[k] / target);
    cells_[k] = n < 1.0 ? 1 : (n > 1e9 ? 1000000000 : static_cast<int>(n));
  }
  // At most ~2 cells per particle: a few outliers in an open direction must not make a huge grid.
  const double cap = std::max(2.0 * double(n_), 64.0);
  auto count = [&] {
    double c = 1.0;
    for (int k = 0; k < Dim; ++k) c *= cells_[k];
    return c;
  };
  while (count() > cap) {
    int widest = 0;
    for (int k = 1; k < Dim; ++k) {
      if (cells_[k] > cells_[widest]) widest = k;
    }
    cells_[widest] = std::max(1, cells_[widest] / 2);
  }
  cell_count_ = static_cast<std::size_t>(count());
  aliasing_ = false;
  for (int k = 0; k < Dim; ++k) {
    cell_size_[k] =
        box_.periodic[k] ? extent[k] / cells_[k] : std::max(extent[k] / cells_[k], target);
    const int reach = static_cast<int>(std::ceil(r_max_ * (1.0 + kGridMargin) / cell_size_[k]));
    reach_[k] = box_.periodic[k] ? std::max(reach, 1) : std::min(std::max(reach, 1), cells_[k] - 1);
    if (box_.periodic[k] && cells_[k] < 2 * reach_[k] + 1) aliasing_ = true;
  }
  // Float round-off bound on a squared distance and on its threshold. In direction k every float
  // of the neighbour loop (the stored positions relative to their cell, the cell offsets, the
  // positions moved into the home cell's frame, the separation d_k) is at most
  // M_k = (reach + 2) cells in magnitude. Six roundings (two stored positions, one offset, one
  // move, the separation, and the home particle's) give |error of d_k| <= 6 eps M_k, eps = 2^-24.
  // A float decision can only differ from the exact one when |d| < 2 r_max, where
  // |error of d^2| <= 2 (2 r_max) sum_k 6 eps M_k + 4 Dim eps r_max^2 (squares and sum); the
  // float threshold is off by at most eps r_max^2. The band is twice the total.
  const double eps = std::ldexp(1.0, -24);
  double sum_m = 0.0;
  for (int k = 0; k < Dim; ++k) sum_m += (reach_[k] + 2) * cell_size_[k];
  band_ = static_cast<float>(
      2.0 * (24.0 * eps * r_max_ * sum_m + (4.0 * Dim + 1.0) * eps * r_max_ * r_max_));
}

template <int Dim>
void CellList<Dim>::make_stencil() {
  stencil_.clear();
  std::array<int, Dim> delta{};
  for (int k = 0; k < Dim; ++k) delta[k] = -reach_[k];
  const double r2 = r_max_ * r_max_;
  while (true) {
    double dmin2 = 0.0;
    for (int k = 0; k < Dim; ++k) {
      const double gap = std::max(std::abs(delta[k]) - 1, 0) * cell_size_[k];
      dmin2 += gap * gap;
    }
    if (dmin2 * (1.0 - kPruneSlack) < r2) stencil_.push_back({delta, dmin2});
    int k = 0;  // odometer, x fastest: the stencil visits cells in memory order
    while (k < Dim && delta[k] == reach_[k]) {
      delta[k] = -reach_[k];
      ++k;
    }
    if (k == Dim) break;
    ++delta[k];
  }
}

template <int Dim>
void CellList<Dim>::build(const ParticleSet<Dim>& particles, const Box<Dim>& box) {
  check_input(particles, box);
  box_ = box;
  n_ = 0;  // until the build succeeds: a rejected build leaves empty lists
  summarise_chunks(particles);
  const Extent extent = combine_chunks(particles.size());
  size_grid(extent, particles.size());
  scatter_by_cell(count_cells(particles));
  copy_rows(particles);
}

template <int Dim>
void CellList<Dim>::check_input(const ParticleSet<Dim>& particles, const Box<Dim>& box) const {
  const std::size_t n = particles.size();
  if (particles.h.size() != n) {
    throw std::invalid_argument("CellList::build: particles.h must have one entry per particle");
  }
  if (n >= std::numeric_limits<std::uint32_t>::max() - 64) {
    throw std::invalid_argument("CellList::build: at most 2^32 - 65 particles, got "
                                + std::to_string(n));
  }
  for (int k = 0; k < Dim; ++k) {
    if (box.periodic[k] && !(box.hi[k] - box.lo[k] > 0.0 && std::isfinite(box.hi[k] - box.lo[k]))) {
      throw std::invalid_argument(std::string("CellList::build: periodic direction ") + axis_name(k)
                                  + " needs hi > lo, got length " + number(box.hi[k] - box.lo[k]));
    }
  }
}

// Bounding box, largest h, validity, sums of h and h^Dim: per fixed chunk of particles, then
// combined in chunk order (combine_chunks), so that the sums do not depend on the number of
// threads.
template <int Dim>
void CellList<Dim>::summarise_chunks(const ParticleSet<Dim>& particles) {
  const std::size_t n = particles.size();
  const auto& x = particles.x;
  const auto& h = particles.h;
  const std::size_t chunks = (n + kSumChunk - 1) / kSumChunk;
  partial_h_.resize(kChunkStride * chunks);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t c = 0; c < static_cast<std::ptrdiff_t>(chunks); ++c) {
    double* out = partial_h_.data() + kChunkStride * std::size_t(c);
    std::array<double, Dim> lo_c, hi_c;
    lo_c.fill(std::numeric_limits<double>::infinity());
    hi_c.fill(-std::numeric_limits<double>::infinity());
    double hmax_c = 0.0, sum = 0.0, sum_d = 0.0;
    bool bad_c = false;
    const std::size_t end = std::min(n, (std::size_t(c) + 1) * kSumChunk);
    for (std::size_t i = std::size_t(c) * kSumChunk; i < end; ++i) {
      for (int k = 0; k < Dim; ++k) {
        lo_c[k] = std::min(lo_c[k], x[i][k]);
        hi_c[k] = std::max(hi_c[k], x[i][k]);
        bad_c = bad_c || !std::isfinite(x[i][k]);
      }
      hmax_c = std::max(hmax_c, h[i]);
      bad_c = bad_c || !(h[i] > 0.0) || !std::isfinite(h[i]);
      sum += h[i];
      sum_d += Dim == 1 ? h[i] : (Dim == 2 ? h[i] * h[i] : h[i] * h[i] * h[i]);
    }
    for (int k = 0; k < Dim; ++k) {
      out[k] = lo_c[k];
      out[Dim + k] = hi_c[k];
    }
    out[2 * Dim] = hmax_c;
    out[2 * Dim + 1] = bad_c ? 1.0 : 0.0;
    out[2 * Dim + 2] = sum;
    out[2 * Dim + 3] = sum_d;
  }
}

template <int Dim>
typename CellList<Dim>::Extent CellList<Dim>::combine_chunks(std::size_t n) const {
  Extent e;
  e.lo.fill(std::numeric_limits<double>::infinity());
  e.hi.fill(-std::numeric_limits<double>::infinity());
  bool bad = false;
  const std::size_t chunks = (n + kSumChunk - 1) / kSumChunk;
  for (std::size_t c = 0; c < chunks; ++c) {
    const double* in = partial_h_.data() + kChunkStride * c;
    for (int k = 0; k < Dim; ++k) {
      e.lo[k] = std::min(e.lo[k], in[k]);
      e.hi[k] = std::max(e.hi[k], in[Dim + k]);
    }
    e.h_max = std::max(e.h_max, in[2 * Dim]);
    bad = bad || in[2 * Dim + 1] != 0.0;
    e.h_sum += in[2 * Dim + 2];
    e.h_sum_dim += in[2 * Dim + 3];
  }
  if (bad) {
    throw std::invalid_argument(
        "CellList::build: every position and smoothing length must be finite, with h > 0");
  }
  return e;
}

template <int Dim>
void CellList<Dim>::size_grid(const Extent& extent, std::size_t n) {
  const double reach_factor = support_ * (1.0 + skin_);
  r_max_ = reach_factor * extent.h_max;
  for (int k = 0; k < Dim; ++k) {
    const double length = box_.hi[k] - box_.lo[k];
    if (box_.periodic[k] && !(length > 2.0 * r_max_)) {
      throw std::invalid_argument(
          std::string("CellList::build: periodic direction ") + axis_name(k) + " has length "
          + number(length)
          + "; it must exceed twice the interaction radius support*(1+skin)*max h, "
          + "i.e. be longer than " + number(2.0 * r_max_));
    }
  }
  n_ = n;
  std::array<double, Dim> lo{}, hi{};
  for (int k = 0; k < Dim; ++k) {
    lo[k] = n > 0 ? extent.lo[k] : 0.0;
    hi[k] = n > 0 ? extent.hi[k] : 0.0;
  }
  // Cells of the largest radius for a narrow spread of h; otherwise of the mean radius (at least
  // half the largest, so the stencil stays within 5 cells a side) with cell-pair pruning.
  const double r_mean = n > 0 ? reach_factor * extent.h_sum / double(n) : 0.0;
  const double r_cell = r_mean >= 0.75 * r_max_ ? r_max_ : std::max(r_mean, 0.5 * r_max_);
  make_grid(lo, hi, n > 0 ? r_cell : 1.0);
  make_stencil();
  // Expected pairs (density times the mean support volume, plus 20 %), to size the first lists.
  double volume = 1.0;
  for (int k = 0; k < Dim; ++k) volume *= cells_[k] * cell_size_[k];
  const double ball = Dim == 1 ? 2.0 : (Dim == 2 ? std::numbers::pi : 4.0 / 3.0 * std::numbers::pi);
  const double expected =
      1.2 * double(n) / volume * ball * std::pow(reach_factor, Dim) * extent.h_sum_dim + double(n);
  pairs_estimate_ = static_cast<std::size_t>(std::min(expected, double(n) * double(n)));
}

// Counting sort by cell (serial, stable), first pass: the cell of each particle, the count of
// each cell turned into its start by a prefix sum, and the number of runs of consecutive
// particles in one cell (returned).
template <int Dim>
std::size_t CellList<Dim>::count_cells(const ParticleSet<Dim>& particles) {
  const auto& x = particles.x;
  const std::size_t n = particles.size();
  const std::ptrdiff_t sn = static_cast<std::ptrdiff_t>(n);
  cell_of_.resize(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < sn; ++i) cell_of_[std::size_t(i)] = cell_index(x[std::size_t(i)]);
  cell_start_.assign(cell_count_ + 1, 0);
  std::size_t runs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ++cell_start_[cell_of_[i] + 1];
    runs += (i == 0 || cell_of_[i] != cell_of_[i - 1]) ? 1 : 0;
  }
  for (std::size_t c = 0; c < cell_count_; ++c) cell_start_[c + 1] += cell_start_[c];
  return runs;
}

// Counting sort, second pass: each particle to its slot in cell order; also whether the input
// is already in cell order, and (from the runs) the order neighbours() visits the particles in.
template <int Dim>
void CellList<Dim>::scatter_by_cell(std::size_t runs) {
  const std::size_t n = n_;
  cursor_.assign(cell_start_.begin(), cell_start_.end() - 1);
  order_.resize(n);
  position_of_.resize(n);
  bool identity = true;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t k = cursor_[cell_of_[i]]++;
    order_[k] = i;
    // particle -> k, needed only for unsorted input: written here, in input order (a streaming
    // write; in the cell loop it would be scattered), from the first particle out of place.
    if (identity && k != i) {
      identity = false;
      for (std::size_t j = 0; j < i; ++j) position_of_[j] = j;
    }
    if (!identity) position_of_[i] = k;
  }
  sorted_ = identity;
  // Visit particles in index order when consecutive ones mostly share a cell (runs of four or
  // more on average, e.g. sorted by cell a while ago): a gather per run is then cheaper than
  // copying the rows into order; for shorter runs, as in a lattice's own order, it is not.
  input_order_ = sorted_ || 4 * runs <= n;
}

// Per cell, in cell order: float copies (position relative to the cell corner, interaction
// radius^2, index) and the cell's largest radius^2; per particle: the state at this build.
template <int Dim>
void CellList<Dim>::copy_rows(const ParticleSet<Dim>& particles) {
  const std::size_t n = n_;
  for (int d = 0; d < Dim; ++d) rel_[d].resize(n + kPad);
  r2_.resize(n + kPad);
  id_.resize(n + kPad);
  cell_r2_.resize(cell_count_);
  x0_.resize(n);
  h0_.resize(n);
  if (!sorted_) {  // copied in input order (streaming); sorted input: in the cell loop
    const auto& x = particles.x;
    const auto& h = particles.h;
    const std::ptrdiff_t sn = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < sn; ++i) {
      x0_[std::size_t(i)] = x[std::size_t(i)];
      h0_[std::size_t(i)] = h[std::size_t(i)];
    }
  }
  copy_cells(particles);
  for (std::size_t k = n; k < n + kPad; ++k) {
    for (int d = 0; d < Dim; ++d) rel_[d][k] = 0.0f;
    r2_[k] = 0.0f;
    id_[k] = 0;
  }
}

template <int Dim>
void CellList<Dim>::copy_cells(const ParticleSet<Dim>& particles) {
  const auto& x = particles.x;
  const auto& h = particles.h;
  const std::size_t n = n_;
  const double reach_factor = support_ * (1.0 + skin_);
  // How far ahead the cell loop prefetches the particles it reads (scattered in memory unless
  // the input is sorted by cell).
  constexpr std::uint32_t kAhead = 16;
  const float up = static_cast<float>(1.0 + kPruneSlack);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t sc = 0; sc < static_cast<std::ptrdiff_t>(cell_count_); ++sc) {
    const std::size_t cell = std::size_t(sc);
    std::array<double, Dim> corner{};
    std::size_t rest = cell;
    for (int d = 0; d < Dim; ++d) {
      corner[d] = double(rest % std::size_t(cells_[d])) * cell_size_[d];
      rest /= std::size_t(cells_[d]);
    }
    float m = 0.0f;
    for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
      if (!sorted_ && k + kAhead < n) {
        __builtin_prefetch(&x[order_[k + kAhead]]);
        __builtin_prefetch(&h[order_[k + kAhead]]);
      }
      const std::size_t i = order_[k];
      const Vec<Dim> w = box_.wrap(x[i]);
      for (int d = 0; d < Dim; ++d)
        rel_[d][k] = static_cast<float>((w[d] - origin_[d]) - corner[d]);
      const double r = reach_factor * h[i];
      r2_[k] = static_cast<float>(r * r);
      m = std::max(m, r2_[k]);
      id_[k] = static_cast<std::uint32_t>(i);
      if (sorted_) {
        x0_[i] = x[i];
        h0_[i] = h[i];
      }
    }
    cell_r2_[cell] = m * up;
  }
}

template <int Dim>
void CellList<Dim>::sort_by_cell(ParticleSet<Dim>& particles) {
  if (particles.size() != n_) {
    throw std::invalid_argument(
        "CellList::sort_by_cell: particles must be the set of the last "
        "build ("
        + std::to_string(n_) + " particles), got " + std::to_string(particles.size()));
  }
  if (sorted_) return;
  particles.permute(order_);
  std::vector<Vec<Dim>> x0(n_);
  std::vector<double> h0(n_);
  std::vector<std::uint32_t> cell_of(n_);
  for (std::size_t k = 0; k < n_; ++k) {
    x0[k] = x0_[order_[k]];
    h0[k] = h0_[order_[k]];
    cell_of[k] = cell_of_[order_[k]];
    order_[k] = k;
    id_[k] = static_cast<std::uint32_t>(k);
  }
  x0_.swap(x0);
  h0_.swap(h0);
  cell_of_.swap(cell_of);
  sorted_ = true;
  input_order_ = true;
}

template <int Dim>
typename CellList<Dim>::Drift CellList<Dim>::drift(const ParticleSet<Dim>& particles,
                                                   std::size_t n_anchored,
                                                   const Communicator* comm) const {
  Drift out;
  const std::size_t n = particles.size();
  const bool mismatch = n != n_ || particles.h.size() != n;
  if (comm != nullptr ? comm->any(mismatch) : mismatch) return out;
  const auto sn = static_cast<std::ptrdiff_t>(n);
  const auto sa = static_cast<std::ptrdiff_t>(std::min(n_anchored, n));
  const double inf = std::numeric_limits<double>::infinity();
  // Pass 1: the bounding box of the displacements, the anchored particles' largest one and the
  // slack. Min and max reductions are exact: the result does not depend on the thread count.
  double lo0 = inf, lo1 = inf, lo2 = inf, hi0 = -inf, hi1 = -inf, hi2 = -inf;
  double anchored = 0.0, slack = inf;
  bool bad = false;
#pragma omp parallel for schedule(static) reduction(min                     \
                                                    : lo0, lo1, lo2, slack) \
    reduction(max                                                           \
              : hi0, hi1, hi2, anchored) reduction(||                       \
                                                   : bad)
  for (std::ptrdiff_t si = 0; si < sn; ++si) {
    const std::size_t i = std::size_t(si);
    const Vec<Dim> d = box_.separation(particles.x[i], x0_[i]);
    const double b = support_ * ((1.0 + skin_) * h0_[i] - particles.h[i]);
    bad = bad || !std::isfinite(d.squaredNorm()) || !std::isfinite(b);
    lo0 = std::min(lo0, d[0]);
    hi0 = std::max(hi0, d[0]);
    if constexpr (Dim > 1) {
      lo1 = std::min(lo1, d[1]);
      hi1 = std::max(hi1, d[1]);
    }
    if constexpr (Dim > 2) {
      lo2 = std::min(lo2, d[2]);
      hi2 = std::max(hi2, d[2]);
    }
    if (si < sa) anchored = std::max(anchored, d.norm());
    slack = std::min(slack, b);
  }
  double lo[3] = {lo0, lo1, lo2}, hi[3] = {hi0, hi1, hi2};
  bool any_particle = n > 0;
  if (comm != nullptr) {
    for (int k = 0; k < Dim; ++k) {
      lo[k] = comm->min(lo[k]);
      hi[k] = comm->max(hi[k]);
    }
    anchored = comm->max(anchored);
    slack = comm->min(slack);
    bad = comm->any(bad);
    any_particle = comm->any(any_particle);
  }
  if (bad) return out;
  Vec<Dim> c;
  for (int k = 0; k < Dim; ++k) c[k] = any_particle ? 0.5 * (lo[k] + hi[k]) : 0.0;
  // Pass 2: the largest distance from the midrange.
  double spread = 0.0;
#pragma omp parallel for schedule(static) reduction(max : spread)
  for (std::ptrdiff_t si = 0; si < sn; ++si) {
    const std::size_t i = std::size_t(si);
    spread = std::max(spread, (box_.separation(particles.x[i], x0_[i]) - c).norm());
  }
  out.spread = comm != nullptr ? comm->max(spread) : spread;
  out.anchored = anchored;
  out.slack = slack;
  out.valid = true;
  return out;
}

template class CellList<1>;
template class CellList<2>;
template class CellList<3>;

}  // namespace shockbench::solver
