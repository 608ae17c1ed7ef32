#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <shockbench/solver/parallel/domain_decomposition.hpp>

namespace shockbench::solver {
namespace {

// Bits of the Morton key per axis: the key fills 63 bits in every dimension.
template <int Dim>
constexpr int bits_per_axis() {
  return Dim == 1 ? 63 : (Dim == 2 ? 31 : 21);
}
// The histogram the cuts come from: 2^12 bins of the key's top bits (balance to 1/4096 of the
// key range, with a small all-gather).
constexpr int histogram_bits = 12;
constexpr std::uint64_t key_end = std::uint64_t(1) << 63;

// Distance along one axis from x to [lo, hi], over the periodic images of x when periodic.
double axis_distance(double x, double lo, double hi, bool periodic, double length) {
  auto plain = [&](double y) { return std::max({lo - y, 0.0, y - hi}); };
  double d = plain(x);
  if (periodic) d = std::min({d, plain(x - length), plain(x + length)});
  return d;
}

}  // namespace

template <int Dim>
void pack_particle(const ParticleSet<Dim>& p, std::size_t i, std::vector<double>& out) {
  for (int k = 0; k < Dim; ++k) out.push_back(p.x[i][k]);
  for (int k = 0; k < Dim; ++k) out.push_back(p.v[i][k]);
  for (int k = 0; k < Dim; ++k) out.push_back(p.a[i][k]);
  for (const double s : {p.m[i], p.rho[i], p.u[i], p.dudt[i], p.p[i], p.cs[i], p.h[i], p.omega[i],
                         p.alpha[i], p.dalpha_dt[i], p.div_v[i], p.curl_v[i], p.ddiv_v_dt[i]})
    out.push_back(s);
  out.push_back(static_cast<double>(p.id[i]));  // ids are below 2^53: exact
  out.push_back(static_cast<double>(p.level[i]));
}

template <int Dim>
void unpack_particle(std::span<const double> in, ParticleSet<Dim>& p, std::size_t i) {
  std::size_t c = 0;
  for (int k = 0; k < Dim; ++k) p.x[i][k] = in[c++];
  for (int k = 0; k < Dim; ++k) p.v[i][k] = in[c++];
  for (int k = 0; k < Dim; ++k) p.a[i][k] = in[c++];
  for (double* s :
       {&p.m[i], &p.rho[i], &p.u[i], &p.dudt[i], &p.p[i], &p.cs[i], &p.h[i], &p.omega[i],
        &p.alpha[i], &p.dalpha_dt[i], &p.div_v[i], &p.curl_v[i], &p.ddiv_v_dt[i]})
    *s = in[c++];
  p.id[i] = static_cast<std::int64_t>(in[c++]);
  p.level[i] = static_cast<std::uint8_t>(in[c++]);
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
  std::uint64_t key = 0;
  std::array<std::uint64_t, Dim> c{};
  for (int k = 0; k < Dim; ++k) {
    double f = (x[k] - box_.lo[k]) / (box_.hi[k] - box_.lo[k]);
    if (box_.periodic[k]) f -= std::floor(f);
    f = std::clamp(f, 0.0, std::nextafter(1.0, 0.0));
    c[k] = static_cast<std::uint64_t>(f * cells);
  }
  for (int b = bits - 1; b >= 0; --b)
    for (int k = 0; k < Dim; ++k) key = (key << 1) | ((c[k] >> b) & 1u);
  return key;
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
  std::vector<double> counts(std::size_t(1) << histogram_bits, 0.0);
  for (std::size_t i = 0; i < n; ++i) counts[key(p.x[i]) >> shift] += 1.0;
  if (!local_counts_only) comm_.sum(counts);
  const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
  const int ranks = comm_.size();
  cuts_.assign(ranks + 1, key_end);
  cuts_[0] = 0;
  double before = 0.0;
  int r = 1;
  for (std::size_t b = 0; b < counts.size() && r < ranks; ++b) {
    // Rank r starts at the first bin whose start has at least r / ranks of the particles before.
    while (r < ranks && before >= total * r / ranks) cuts_[r++] = std::uint64_t(b) << shift;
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
  halo_ = 0;
}

template <int Dim>
void DomainDecomposition<Dim>::migrate(ParticleSet<Dim>& p, std::size_t& n_owned,
                                       CarriedColumns<Dim> carried) {
  const int ranks = comm_.size();
  // The counts each rank would own under the current cuts decide whether to cut again.
  std::vector<double> destined(ranks, 0.0);
  for (std::size_t i = 0; i < n_owned; ++i) destined[owner(p.x[i])] += 1.0;
  comm_.sum(destined);
  const double total = std::accumulate(destined.begin(), destined.end(), 0.0);
  const double mean = total / ranks;
  const double worst = *std::max_element(destined.begin(), destined.end());
  if (mean > 0 && worst / mean - 1.0 > threshold_) cut(p, n_owned, false);

  // A column travels when it is live (one value per owned particle) on every rank, so that all
  // ranks agree on the width of a particle on the wire.
  std::size_t width = packed_width<Dim>();
  std::vector<bool> vector_live, scalar_live;
  for (auto* column : carried.vectors) {
    vector_live.push_back(comm_.all(column->size() == n_owned));
    if (vector_live.back()) width += Dim;
  }
  for (auto* column : carried.scalars) {
    scalar_live.push_back(comm_.all(column->size() == n_owned));
    if (scalar_live.back()) width += 1;
  }
  std::vector<std::vector<double>> send(ranks);
  for (std::size_t i = 0; i < n_owned; ++i) {
    const int r = owner(p.x[i]);
    pack_particle(p, i, send[r]);
    for (std::size_t c = 0; c < carried.vectors.size(); ++c)
      if (vector_live[c])
        for (int k = 0; k < Dim; ++k) send[r].push_back((*carried.vectors[c])[i][k]);
    for (std::size_t c = 0; c < carried.scalars.size(); ++c)
      if (scalar_live[c]) send[r].push_back((*carried.scalars[c])[i]);
    if (r != comm_.rank()) ++stats_.migrations;
  }
  const auto received = comm_.all_to_all(send);
  std::size_t n = 0;
  for (const auto& part : received) n += part.size() / width;
  p.resize(n);
  for (std::size_t c = 0; c < carried.vectors.size(); ++c)
    if (vector_live[c]) carried.vectors[c]->resize(n);
  for (std::size_t c = 0; c < carried.scalars.size(); ++c)
    if (scalar_live[c]) carried.scalars[c]->resize(n);
  std::size_t i = 0;
  for (const auto& part : received) {
    for (std::size_t at = 0; at + width <= part.size(); at += width, ++i) {
      const std::span<const double> row(part.data() + at, width);
      unpack_particle(row, p, i);
      std::size_t col = packed_width<Dim>();
      for (std::size_t c = 0; c < carried.vectors.size(); ++c) {
        if (!vector_live[c]) continue;
        for (int k = 0; k < Dim; ++k) (*carried.vectors[c])[i][k] = row[col++];
      }
      for (std::size_t c = 0; c < carried.scalars.size(); ++c)
        if (scalar_live[c]) (*carried.scalars[c])[i] = row[col++];
    }
  }
  n_owned = n;
  send_.clear();
  halo_ = 0;
  const double owned = static_cast<double>(n);
  const double largest = comm_.max(owned);
  const double average = comm_.sum(owned) / ranks;
  stats_.owned = n;
  stats_.imbalance = average > 0 ? largest / average - 1.0 : 0.0;
}

template <int Dim>
void DomainDecomposition<Dim>::make_halo(ParticleSet<Dim>& p, std::size_t n_owned,
                                         double reach_factor) {
  const int ranks = comm_.size();
  // Each rank's bounding box and largest h: count, lo (Dim), hi (Dim), h_max.
  std::vector<double> mine(2 * Dim + 2, 0.0);
  mine[0] = static_cast<double>(n_owned);
  for (int k = 0; k < Dim; ++k) {
    mine[1 + k] = std::numeric_limits<double>::infinity();
    mine[1 + Dim + k] = -std::numeric_limits<double>::infinity();
  }
  for (std::size_t i = 0; i < n_owned; ++i) {
    for (int k = 0; k < Dim; ++k) {
      mine[1 + k] = std::min(mine[1 + k], p.x[i][k]);
      mine[1 + Dim + k] = std::max(mine[1 + Dim + k], p.x[i][k]);
    }
    mine[1 + 2 * Dim] = std::max(mine[1 + 2 * Dim], p.h[i]);
  }
  const auto boxes = comm_.all_gather(mine);
  send_.assign(ranks, {});
  for (int r = 0; r < ranks; ++r) {
    if (r == comm_.rank() || boxes[r][0] == 0.0) continue;
    const double h_r = boxes[r][1 + 2 * Dim];
    for (std::size_t i = 0; i < n_owned; ++i) {
      double d2 = 0.0;
      for (int k = 0; k < Dim; ++k) {
        const double d = axis_distance(p.x[i][k], boxes[r][1 + k], boxes[r][1 + Dim + k],
                                       box_.periodic[k], box_.hi[k] - box_.lo[k]);
        d2 += d * d;
      }
      const double reach = reach_factor * std::max(p.h[i], h_r);
      if (d2 < reach * reach) send_[r].push_back(i);
    }
  }
  p.resize(n_owned);
  halo_ = 0;
  refresh_halo(p, n_owned);
  stats_.halo = halo_;
}

template <int Dim>
void DomainDecomposition<Dim>::refresh_halo(ParticleSet<Dim>& p, std::size_t n_owned) {
  const int ranks = comm_.size();
  std::vector<std::vector<double>> send(ranks);
  for (int r = 0; r < ranks && !send_.empty(); ++r) {
    send[r].reserve(send_[r].size() * packed_width<Dim>());
    for (const std::size_t i : send_[r]) pack_particle(p, i, send[r]);
  }
  const auto received = comm_.all_to_all(send);
  std::size_t n = 0;
  for (const auto& part : received) n += part.size() / packed_width<Dim>();
  if (halo_ != 0 && n != halo_)
    throw std::logic_error("refresh_halo: the halo changed size between rebuilds");
  halo_ = n;
  if (p.size() < n_owned + n) p.resize(n_owned + n);
  std::size_t i = n_owned;
  for (const auto& part : received)
    for (std::size_t at = 0; at < part.size(); at += packed_width<Dim>(), ++i)
      unpack_particle(std::span<const double>(part.data() + at, packed_width<Dim>()), p, i);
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
