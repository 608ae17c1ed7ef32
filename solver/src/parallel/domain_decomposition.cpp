#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include <shockbench/solver/parallel/domain_decomposition.hpp>

namespace shockbench::solver {
namespace {

// Bits of the Morton key per axis: 63, 31 or 21, the key's top bits in every dimension.
template <int Dim>
constexpr int bits_per_axis() {
  return Dim == 1 ? 63 : (Dim == 2 ? 31 : 21);
}
// The histogram the cuts come from: 2^12 bins of the key's top bits (balance to 1/4096 of the
// key range, with one small reduction).
constexpr int histogram_bits = 12;
constexpr std::uint64_t key_end = std::uint64_t(1) << 63;

// The Morton interleaving of per-axis coordinates of `bits` bits each, axis 0 first at every
// level: the key's layout, and that of the histogram's cells.
template <int Dim, typename Coordinates>
std::uint64_t interleave(const Coordinates& c, int bits) {
  std::uint64_t key = 0;
  for (int b = bits - 1; b >= 0; --b)
    for (int k = 0; k < Dim; ++k) key = (key << 1) | ((std::uint64_t(c[k]) >> b) & 1u);
  return key;
}

// Distance along one axis from x to [lo, hi], over the periodic images of x when periodic.
double axis_distance(double x, double lo, double hi, bool periodic, double length) {
  auto plain = [&](double y) { return std::max({lo - y, 0.0, y - hi}); };
  double d = plain(x);
  if (periodic) d = std::min({d, plain(x - length), plain(x + length)});
  return d;
}

// Values per particle on the wire for each field set.
template <int Dim>
std::size_t halo_width(HaloFields f) {
  switch (f) {
    case HaloFields::all:
      return packed_width<Dim>();
    case HaloFields::moved:
      return 2 * Dim + 4;
    case HaloFields::evaluated:
      return 8;
  }
  return 0;
}

// Every value a field set puts on the wire, in its order: one list serves packing and
// unpacking, so the two cannot drift apart. Set is a ParticleSet, const when packing.
template <typename Set, typename Visit>
void wire_fields(Set& p, std::size_t i, HaloFields f, Visit&& visit) {
  constexpr int Dim = std::remove_const_t<Set>::dim;
  switch (f) {
    case HaloFields::all:
      for (int k = 0; k < Dim; ++k) visit(p.x[i][k]);
      for (int k = 0; k < Dim; ++k) visit(p.v[i][k]);
      for (int k = 0; k < Dim; ++k) visit(p.a[i][k]);
      for (auto* s :
           {&p.m[i], &p.rho[i], &p.u[i], &p.dudt[i], &p.p[i], &p.cs[i], &p.h[i], &p.omega[i],
            &p.alpha[i], &p.dalpha_dt[i], &p.div_v[i], &p.curl_v[i], &p.ddiv_v_dt[i]})
        visit(*s);
      visit(p.id[i]);  // ids are below 2^53: exact as doubles
      visit(p.level[i]);
      return;
    case HaloFields::moved:
      for (int k = 0; k < Dim; ++k) visit(p.x[i][k]);
      for (int k = 0; k < Dim; ++k) visit(p.v[i][k]);
      visit(p.u[i]);
      visit(p.h[i]);
      visit(p.alpha[i]);
      visit(p.level[i]);
      return;
    case HaloFields::evaluated:
      for (auto* s : {&p.rho[i], &p.p[i], &p.cs[i], &p.h[i], &p.omega[i], &p.alpha[i], &p.div_v[i],
                      &p.curl_v[i]})
        visit(*s);
      return;
  }
}

template <int Dim>
void pack_fields(const ParticleSet<Dim>& p, std::size_t i, HaloFields f, double* out) {
  wire_fields(p, i, f, [&](const auto& value) { *out++ = static_cast<double>(value); });
}

template <int Dim>
void unpack_fields(const double* in, HaloFields f, ParticleSet<Dim>& p, std::size_t i) {
  wire_fields(p, i, f, [&](auto& value) {
    value = static_cast<std::remove_reference_t<decltype(value)>>(*in++);
  });
}

}  // namespace

template <int Dim>
void pack_particle(const ParticleSet<Dim>& p, std::size_t i, std::vector<double>& out) {
  const std::size_t at = out.size();
  out.resize(at + packed_width<Dim>());
  pack_fields(p, i, HaloFields::all, out.data() + at);
}

template <int Dim>
void unpack_particle(std::span<const double> in, ParticleSet<Dim>& p, std::size_t i) {
  unpack_fields(in.data(), HaloFields::all, p, i);
}

template <int Dim>
DomainDecomposition<Dim>::DomainDecomposition(const Communicator& comm, const Box<Dim>& box,
                                              double threshold)
    : comm_(comm), box_(box), threshold_(threshold) {
  if (!(threshold >= 0)) throw std::invalid_argument("decomposition: threshold must be >= 0");
  cuts_.assign(comm_.size() + 1, key_end);
  cuts_[0] = 0;
}

template <int Dim>
std::uint64_t DomainDecomposition<Dim>::key(const Vec<Dim>& x) const {
  constexpr int bits = bits_per_axis<Dim>();
  const double cells = std::ldexp(1.0, bits);
  std::array<std::uint64_t, Dim> c{};
  for (int k = 0; k < Dim; ++k) {
    double f = (x[k] - box_.lo[k]) / (box_.hi[k] - box_.lo[k]);
    if (box_.periodic[k]) f -= std::floor(f);
    f = std::clamp(f, 0.0, std::nextafter(1.0, 0.0));
    c[k] = static_cast<std::uint64_t>(f * cells);
  }
  // In 2D the bits fill 62 of the 63: the shift keeps the histogram's bins square cells.
  return interleave<Dim>(c, bits) << (63 - bits * Dim);
}

template <int Dim>
int DomainDecomposition<Dim>::owner(const Vec<Dim>& x) const {
  const std::uint64_t k = key(x);
  const auto it = std::upper_bound(cuts_.begin(), cuts_.end(), k);
  return std::clamp(static_cast<int>(it - cuts_.begin()) - 1, 0, comm_.size() - 1);
}

template <int Dim>
void DomainDecomposition<Dim>::cut(const ParticleSet<Dim>& p, std::size_t n,
                                   bool local_counts_only) {
  constexpr int shift = 63 - histogram_bits;
  std::vector<std::int64_t> counts(std::size_t(1) << histogram_bits, 0);
  for (std::size_t i = 0; i < n; ++i) ++counts[key(p.x[i]) >> shift];
  if (!local_counts_only) comm_.sum(std::span<std::int64_t>(counts));
  const std::int64_t total = std::accumulate(counts.begin(), counts.end(), std::int64_t(0));
  const int ranks = comm_.size();
  cuts_.assign(ranks + 1, key_end);
  cuts_[0] = 0;
  std::int64_t before = 0;
  int r = 1;
  for (std::size_t b = 0; b < counts.size() && r < ranks; ++b) {
    // Rank r starts at the first bin whose start has at least r / ranks of the particles before.
    while (r < ranks && before * ranks >= total * r) cuts_[r++] = std::uint64_t(b) << shift;
    before += counts[b];
  }
  ++stats_.rebalances;
}

template <int Dim>
void DomainDecomposition<Dim>::keep_own_share(ParticleSet<Dim>& p) {
  cut(p, p.size(), true);
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (owner(p.x[i]) == comm_.rank()) mine.push_back(i);
  p.permute(mine);
  stats_.owned = p.size();
  send_.clear();
  send_particles_.assign(comm_.size(), 0);
  halo_ = 0;
}

template <int Dim>
void DomainDecomposition<Dim>::migrate(ParticleSet<Dim>& p, std::size_t& n_owned,
                                       CarriedColumns<Dim> carried) {
  const int ranks = comm_.size();
  const int me = comm_.rank();
  // The counts each rank would own under the current cuts decide whether to cut again; the
  // destinations stand unless the cuts move.
  std::vector<int> destination(n_owned);
  std::vector<std::int64_t> destined(ranks, 0);
  for (std::size_t i = 0; i < n_owned; ++i) ++destined[destination[i] = owner(p.x[i])];
  comm_.sum(std::span<std::int64_t>(destined));
  const double total = double(std::accumulate(destined.begin(), destined.end(), std::int64_t(0)));
  const double mean = total / ranks;
  const double worst = double(*std::max_element(destined.begin(), destined.end()));
  if (mean > 0 && worst / mean - 1.0 > threshold_) {
    cut(p, n_owned, false);
    for (std::size_t i = 0; i < n_owned; ++i) destination[i] = owner(p.x[i]);
  }

  // A column travels when it is live (one value per owned particle) on every rank, so that all
  // ranks agree on the width of a particle on the wire.
  const std::size_t fields = packed_width<Dim>();
  std::size_t width = fields;
  std::vector<bool> vector_live, scalar_live;
  for (auto* column : carried.vectors) {
    vector_live.push_back(comm_.all(column->size() == n_owned));
    if (vector_live.back()) width += Dim;
  }
  for (auto* column : carried.scalars) {
    scalar_live.push_back(comm_.all(column->size() == n_owned));
    if (scalar_live.back()) width += 1;
  }
  // Only the leavers are packed: a particle that stays keeps its place, and the places the
  // leavers held are closed up after the exchange.
  send_counts_.assign(ranks, 0);
  std::vector<std::size_t> kept;
  kept.reserve(n_owned);
  for (std::size_t i = 0; i < n_owned; ++i) {
    if (destination[i] == me) {
      kept.push_back(i);
    } else {
      send_counts_[destination[i]] += static_cast<int>(width);
    }
  }
  std::vector<std::size_t> at(ranks, 0);
  for (int r = 1; r < ranks; ++r) at[r] = at[r - 1] + std::size_t(send_counts_[r - 1]);
  send_buffer_.resize(at[ranks - 1] + std::size_t(send_counts_[ranks - 1]));
  for (std::size_t i = 0; i < n_owned; ++i) {
    const int r = destination[i];
    if (r == me) continue;
    double* out = send_buffer_.data() + at[r];
    pack_fields(p, i, HaloFields::all, out);
    std::size_t col = fields;
    for (std::size_t c = 0; c < carried.vectors.size(); ++c)
      if (vector_live[c])
        for (int k = 0; k < Dim; ++k) out[col++] = (*carried.vectors[c])[i][k];
    for (std::size_t c = 0; c < carried.scalars.size(); ++c)
      if (scalar_live[c]) out[col++] = (*carried.scalars[c])[i];
    at[r] += width;
    ++stats_.migrations;
  }
  comm_.all_to_all(send_buffer_, send_counts_, recv_buffer_, recv_counts_);

  if (kept.size() != n_owned) {
    // kept is increasing, so moving each kept particle down in order overwrites only leavers.
    auto close_up = [&](auto& column) {
      for (std::size_t k = 0; k < kept.size(); ++k) column[k] = column[kept[k]];
    };
    p.for_each_field(close_up);
    for (std::size_t c = 0; c < carried.vectors.size(); ++c)
      if (vector_live[c]) close_up(*carried.vectors[c]);
    for (std::size_t c = 0; c < carried.scalars.size(); ++c)
      if (scalar_live[c]) close_up(*carried.scalars[c]);
  }
  const std::size_t n = kept.size() + recv_buffer_.size() / width;
  p.resize(n);
  for (std::size_t c = 0; c < carried.vectors.size(); ++c)
    if (vector_live[c]) carried.vectors[c]->resize(n);
  for (std::size_t c = 0; c < carried.scalars.size(); ++c)
    if (scalar_live[c]) carried.scalars[c]->resize(n);
  std::size_t i = kept.size();
  for (std::size_t from = 0; from + width <= recv_buffer_.size(); from += width, ++i) {
    const double* row = recv_buffer_.data() + from;
    unpack_fields(row, HaloFields::all, p, i);
    std::size_t col = fields;
    for (std::size_t c = 0; c < carried.vectors.size(); ++c) {
      if (!vector_live[c]) continue;
      for (int k = 0; k < Dim; ++k) (*carried.vectors[c])[i][k] = row[col++];
    }
    for (std::size_t c = 0; c < carried.scalars.size(); ++c)
      if (scalar_live[c]) (*carried.scalars[c])[i] = row[col++];
  }
  n_owned = n;
  send_.clear();
  send_particles_.assign(ranks, 0);
  halo_ = 0;
  // Migration keeps the total, so the mean is the one above.
  const double largest = comm_.max(static_cast<double>(n));
  stats_.owned = n;
  stats_.imbalance = mean > 0 ? largest / mean - 1.0 : 0.0;
}

template <int Dim>
void DomainDecomposition<Dim>::make_halo(ParticleSet<Dim>& p, std::size_t n_owned,
                                         double reach_factor) {
  const int ranks = comm_.size();
  const int me = comm_.rank();
  constexpr int axis_bits = histogram_bits / Dim;
  constexpr int per_axis = 1 << axis_bits;
  constexpr std::size_t cells = std::size_t(1) << histogram_bits;
  constexpr int shift = 63 - histogram_bits;

  // This rank's particles by cell, and each cell's largest h here. A particle need not be in a
  // cell of its owner's key range: between rebuilds (a density retry) it may have moved on.
  std::vector<double> local_h(cells, 0.0);
  std::vector<std::size_t> first(cells + 1, 0), by_cell(n_owned);
  std::vector<std::uint32_t> cell_of(n_owned);
  for (std::size_t i = 0; i < n_owned; ++i) {
    cell_of[i] = static_cast<std::uint32_t>(key(p.x[i]) >> shift);
    local_h[cell_of[i]] = std::max(local_h[cell_of[i]], p.h[i]);
    ++first[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) first[c + 1] += first[c];
  {
    std::vector<std::size_t> fill(first.begin(), first.end() - 1);
    for (std::size_t i = 0; i < n_owned; ++i) by_cell[fill[cell_of[i]]++] = i;
  }
  // Every rank's occupied cells with their largest h: the other ranks' ones by cell.
  std::vector<double> occupied;
  for (std::size_t c = 0; c < cells; ++c)
    if (first[c + 1] > first[c]) occupied.insert(occupied.end(), {double(c), local_h[c]});
  const auto everyone = comm_.all_gather(occupied);
  struct Remote {
    int rank;
    double h;
  };
  std::vector<std::size_t> remote_first(cells + 1, 0);
  double h_top = 0.0;
  for (int r = 0; r < ranks; ++r)
    for (std::size_t e = 0; e + 1 < everyone[r].size(); e += 2) {
      h_top = std::max(h_top, everyone[r][e + 1]);
      if (r != me) ++remote_first[std::size_t(everyone[r][e]) + 1];
    }
  for (std::size_t c = 0; c < cells; ++c) remote_first[c + 1] += remote_first[c];
  std::vector<Remote> remote(remote_first[cells]);
  {
    std::vector<std::size_t> fill(remote_first.begin(), remote_first.end() - 1);
    for (int r = 0; r < ranks; ++r) {
      if (r == me) continue;
      for (std::size_t e = 0; e + 1 < everyone[r].size(); e += 2)
        remote[fill[std::size_t(everyone[r][e])]++] = {r, everyone[r][e + 1]};
    }
  }
  Vec<Dim> width;
  for (int k = 0; k < Dim; ++k) width[k] = (box_.hi[k] - box_.lo[k]) / per_axis;
  // Cell bounds are widened by a hair, so that a particle the key's rounding put in the next
  // cell is still inside its cell's box for the distance test.
  const double hair = 1e-9;

  struct Candidate {
    int rank;
    double h;
    Vec<Dim> lo, hi;
  };
  std::vector<Candidate> candidates;
  std::array<std::vector<std::pair<int, double>>, 3> along;  // per axis: cell index, gap
  std::vector<std::vector<std::size_t>> lists(ranks);
  std::vector<std::size_t> marked(ranks, std::numeric_limits<std::size_t>::max());

  // How many cells away a box can be within reach_factor * (the largest h anywhere).
  std::array<int, 3> reach_cells{0, 0, 0};
  for (int k = 0; k < Dim; ++k)
    reach_cells[k] = static_cast<int>(std::ceil(reach_factor * h_top / width[k]));

  for (std::size_t c = 0; c < cells; ++c) {
    if (first[c + 1] == first[c]) continue;
    std::array<int, 3> cc{0, 0, 0};
    for (int l = 0; l < axis_bits; ++l)
      for (int k = 0; k < Dim; ++k) cc[k] |= int((c >> (l * Dim + Dim - 1 - k)) & 1u) << l;
    // The cells whose boxes are within reach of this one, per axis.
    for (int k = 0; k < 3; ++k) {
      along[k].clear();
      if (k >= Dim) {
        along[k].push_back({0, 0.0});
        continue;
      }
      if (box_.periodic[k] && 2 * reach_cells[k] + 1 >= per_axis) {
        for (int j = 0; j < per_axis; ++j) {
          const int d = std::min(std::abs(j - cc[k]), per_axis - std::abs(j - cc[k]));
          along[k].push_back({j, std::max(0, d - 1) * width[k]});
        }
        continue;
      }
      for (int off = -reach_cells[k]; off <= reach_cells[k]; ++off) {
        int j = cc[k] + off;
        if (box_.periodic[k]) {
          j = (j % per_axis + per_axis) % per_axis;
        } else if (j < 0 || j >= per_axis) {
          continue;
        }
        along[k].push_back({j, std::max(0, std::abs(off) - 1) * width[k]});
      }
    }
    candidates.clear();
    for (const auto& [j0, g0] : along[0])
      for (const auto& [j1, g1] : along[1])
        for (const auto& [j2, g2] : along[2]) {
          const std::array<int, 3> other{j0, j1, j2};
          const std::size_t b = interleave<Dim>(other, axis_bits);
          for (std::size_t e = remote_first[b]; e < remote_first[b + 1]; ++e) {
            const double reach = reach_factor * std::max(local_h[c], remote[e].h) * (1.0 + hair);
            if (g0 * g0 + g1 * g1 + g2 * g2 >= reach * reach) continue;
            Candidate cand{remote[e].rank, remote[e].h, {}, {}};
            for (int k = 0; k < Dim; ++k) {
              cand.lo[k] = box_.lo[k] + other[k] * width[k] - hair * width[k];
              cand.hi[k] = box_.lo[k] + (other[k] + 1) * width[k] + hair * width[k];
            }
            candidates.push_back(cand);
          }
        }
    if (candidates.empty()) continue;
    for (std::size_t at = first[c]; at < first[c + 1]; ++at) {
      const std::size_t i = by_cell[at];
      for (const Candidate& cand : candidates) {
        if (marked[cand.rank] == i) continue;
        double d2 = 0.0;
        for (int k = 0; k < Dim; ++k) {
          const double d = axis_distance(p.x[i][k], cand.lo[k], cand.hi[k], box_.periodic[k],
                                         box_.hi[k] - box_.lo[k]);
          d2 += d * d;
        }
        const double reach = reach_factor * std::max(p.h[i], cand.h);
        if (d2 < reach * reach) {
          lists[cand.rank].push_back(i);
          marked[cand.rank] = i;
        }
      }
    }
  }
  send_.clear();
  send_particles_.assign(ranks, 0);
  for (int r = 0; r < ranks; ++r) {
    // In index order, as the owner holds them (the cell walk above visits them by cell).
    std::sort(lists[r].begin(), lists[r].end());
    send_particles_[r] = static_cast<int>(lists[r].size());
    send_.insert(send_.end(), lists[r].begin(), lists[r].end());
  }
  p.resize(n_owned);
  halo_ = 0;
  refresh_halo(p, n_owned, HaloFields::all);
  stats_.halo = halo_;
}

template <int Dim>
void DomainDecomposition<Dim>::refresh_halo(ParticleSet<Dim>& p, std::size_t n_owned,
                                            HaloFields fields) {
  const int ranks = comm_.size();
  const std::size_t width = halo_width<Dim>(fields);
  send_counts_.assign(ranks, 0);
  if (!send_particles_.empty())
    for (int r = 0; r < ranks; ++r) send_counts_[r] = send_particles_[r] * static_cast<int>(width);
  send_buffer_.resize(send_.size() * width);
  for (std::size_t s = 0; s < send_.size(); ++s)
    pack_fields(p, send_[s], fields, send_buffer_.data() + s * width);
  comm_.all_to_all(send_buffer_, send_counts_, recv_buffer_, recv_counts_);
  const std::size_t n = recv_buffer_.size() / width;
  if (fields != HaloFields::all && n != halo_)
    throw std::logic_error("refresh_halo: the halo changed size between rebuilds");
  halo_ = n;
  if (p.size() < n_owned + n) p.resize(n_owned + n);
  for (std::size_t s = 0; s < n; ++s)
    unpack_fields(recv_buffer_.data() + s * width, fields, p, n_owned + s);
}

template <int Dim>
ParticleSet<Dim> DomainDecomposition<Dim>::gather(const ParticleSet<Dim>& p,
                                                  std::size_t n_owned) const {
  std::vector<double> mine;
  mine.reserve(n_owned * packed_width<Dim>());
  for (std::size_t i = 0; i < n_owned; ++i) pack_particle(p, i, mine);
  const auto parts = comm_.gather(mine, 0);
  ParticleSet<Dim> all;
  if (!comm_.root()) return all;
  std::size_t n = 0;
  for (const auto& part : parts) n += part.size() / packed_width<Dim>();
  all.resize(n);
  std::size_t i = 0;
  for (const auto& part : parts)
    for (std::size_t at = 0; at < part.size(); at += packed_width<Dim>(), ++i)
      unpack_particle(std::span<const double>(part.data() + at, packed_width<Dim>()), all, i);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return all.id[a] < all.id[b]; });
  all.permute(order);
  return all;
}

template <int Dim>
IdBlock<Dim> DomainDecomposition<Dim>::id_block(const ParticleSet<Dim>& p,
                                                std::size_t n_owned) const {
  IdBlock<Dim> block;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < n_owned; ++i) {
    lo = std::min(lo, double(p.id[i]));  // ids are below 2^53: exact as doubles
    hi = std::max(hi, double(p.id[i]));
  }
  lo = comm_.min(lo);
  hi = comm_.max(hi);
  block.total = std::uint64_t(comm_.sum(std::int64_t(n_owned)));
  if (block.total == 0) return block;
  // Equal ranges of id values, so equal counts when the ids are 0..N-1; the rank of an id grows
  // with it, so the ranks' blocks follow each other in id order.
  const int ranks = comm_.size();
  const double width = (hi - lo + 1.0) / ranks;
  auto rank_of = [&](std::int64_t id) {
    return std::min(ranks - 1, static_cast<int>((double(id) - lo) / width));
  };
  std::vector<int> counts(ranks, 0);
  for (std::size_t i = 0; i < n_owned; ++i) ++counts[rank_of(p.id[i])];
  std::vector<std::size_t> order(n_owned), next(ranks, 0);
  for (int r = 1; r < ranks; ++r) next[r] = next[r - 1] + counts[r - 1];
  for (std::size_t i = 0; i < n_owned; ++i) order[next[rank_of(p.id[i])]++] = i;
  std::vector<double> send;
  send.reserve(n_owned * packed_width<Dim>());
  for (const std::size_t i : order) pack_particle(p, i, send);
  for (int& c : counts) c *= static_cast<int>(packed_width<Dim>());
  std::vector<double> recv;
  std::vector<int> recv_counts;
  comm_.all_to_all(send, counts, recv, recv_counts);
  const std::size_t n = recv.size() / packed_width<Dim>();
  block.particles.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    unpack_particle(
        std::span<const double>(recv.data() + k * packed_width<Dim>(), packed_width<Dim>()),
        block.particles, k);
  std::vector<std::size_t> by_id(n);
  std::iota(by_id.begin(), by_id.end(), 0);
  std::sort(by_id.begin(), by_id.end(), [&](std::size_t a, std::size_t b) {
    return block.particles.id[a] < block.particles.id[b];
  });
  block.particles.permute(by_id);
  const double mine = double(n);
  const auto sizes = comm_.all_gather(std::span<const double>(&mine, 1));
  for (int r = 0; r < comm_.rank(); ++r) block.first += std::uint64_t(sizes[r][0]);
  return block;
}

template class DomainDecomposition<1>;
template class DomainDecomposition<2>;
template class DomainDecomposition<3>;
template void pack_particle<1>(const ParticleSet<1>&, std::size_t, std::vector<double>&);
template void pack_particle<2>(const ParticleSet<2>&, std::size_t, std::vector<double>&);
template void pack_particle<3>(const ParticleSet<3>&, std::size_t, std::vector<double>&);
template void unpack_particle<1>(std::span<const double>, ParticleSet<1>&, std::size_t);
template void unpack_particle<2>(std::span<const double>, ParticleSet<2>&, std::size_t);
template void unpack_particle<3>(std::span<const double>, ParticleSet<3>&, std::size_t);

}  // namespace shockbench::solver
