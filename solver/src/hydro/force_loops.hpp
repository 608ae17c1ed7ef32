#pragma once
// The loops of the force pass (forces.hpp), instantiated per kernel, dimension and formulation in
// hydro_dispatch.cpp: the pair buffers they collect the interacting neighbours into, the gather
// loop and the symmetric sweep, and force_loop, which picks one. Private to the solver; callers
// use compute_forces.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <vector>

#include <omp.h>

#include <shockbench/solver/core/box.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/core/scheme.hpp>
#include <shockbench/solver/hydro/forces.hpp>
#include <shockbench/solver/hydro/hydro_pair.hpp>
#include <shockbench/solver/hydro/pair_kicks.hpp>
#include <shockbench/solver/hydro/smoothing_length.hpp>
#include <shockbench/solver/hydro/switches.hpp>
#include <shockbench/solver/neighbours/minimum_image.hpp>
#include <shockbench/solver/neighbours/neighbour_list.hpp>

namespace shockbench::solver {

// Calls f.template operator()<Formulation<...>>() for the scheme's momentum form, viscosity form,
// conductivity flag and pair kernel. A symmetric pair kernel (Scheme::pair_kernel) makes grad_h
// and monaghan92 one form (Omega = 1, one kernel per pair): kernel_average is monaghan92's
// dW_bar, mean_h the MeanH formulation.
template <typename F>
decltype(auto) with_formulation(const Scheme& s, F&& f) {
  const auto pick = [&]<MomentumForm M, ViscosityForm V, bool MeanH>() -> decltype(auto) {
    if (s.conductivity) return f.template operator()<Formulation<M, V, true, MeanH>>();
    return f.template operator()<Formulation<M, V, false, MeanH>>();
  };
  const auto pick_v = [&]<MomentumForm M, bool MeanH = false>()->decltype(auto) {
    if (s.viscosity == ViscosityForm::alpha_beta) {
      return pick.template operator()<M, ViscosityForm::alpha_beta, MeanH>();
    }
    return pick.template operator()<M, ViscosityForm::signal_velocity, MeanH>();
  };
  if (s.pair_kernel == PairKernel::mean_h) {
    return pick_v.template operator()<MomentumForm::monaghan92, true>();
  }
  if (s.pair_kernel == PairKernel::kernel_average) {
    return pick_v.template operator()<MomentumForm::monaghan92>();
  }
  if (s.momentum == MomentumForm::grad_h) return pick_v.template operator()<MomentumForm::grad_h>();
  return pick_v.template operator()<MomentumForm::monaghan92>();
}

// Fills work.source for particles [0, n) from the particle fields and the scheme.
template <typename K, int Dim>
void prepare_force_sources(const ParticleSet<Dim>& p, const Scheme& s,
                           std::vector<ForceSource<Dim>>& source) {
  const std::size_t n = p.size();
  source.resize(n);
  const bool grad_h = s.momentum == MomentumForm::grad_h && s.pair_kernel == PairKernel::own;
  const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    ForceSource<Dim>& q = source[i];
    PairSide& side = q.side;
    const double rho = p.rho[i];
    const double h_inv = 1.0 / p.h[i];
    q.x = p.x[i];
    q.v = p.v[i];
    side.h = p.h[i];
    side.h_inv = h_inv;
    side.grad_norm = K::sigma * pow_dim<Dim>(h_inv) * h_inv;
    side.m = p.m[i];
    side.rho = rho;
    side.c = p.cs[i];
    side.pressure_term = p.p[i] / ((grad_h ? p.omega[i] : 1.0) * rho * rho);
    side.p = p.p[i];
    side.u = p.u[i];
    switch (s.viscosity_switch) {
      case ViscositySwitch::none:
        side.visc_scale = 1.0;
        break;
      case ViscositySwitch::balsara:
        side.visc_scale =
            balsara_factor(p.div_v[i], p.curl_v[i], p.cs[i], p.h[i], s.balsara_epsilon);
        break;
      case ViscositySwitch::morris_monaghan:
      case ViscositySwitch::cullen_dehnen:
        side.visc_scale = p.alpha[i] / s.alpha;
        break;
    }
  }
}

// The interacting neighbours of one particle in structure-of-arrays form: x_ab, |x_ab|^2,
// v_ab . x_ab and the neighbour's PairSide, so that the interaction loop vectorises (with
// AVX-512, eight pairs at a time). Reused between particles and calls.
//
// The columns have a fixed length, kStride slots, so that each is a constant offset from the
// one storage pointer. With a pointer per column the copy loop of collect() ran out of
// registers and moved a pointer into place for each of its 15 stores (perf, wind tunnel). The
// length is not a power of two (2112 bytes), so the columns do not fall into the same L1 sets.
// A row with more candidates than kChunk is taken in chunks.
template <int Dim>
struct PairBuffer {
  enum Field : int {
    r2 = Dim,
    v_dot_x,
    h,
    h_inv,
    grad_norm,
    m,
    rho,
    c,
    pressure_term,
    visc_scale,
    p,
    u,
    closing,  // individual time steps: the pair's kick weights less the row's own
    opening,
    own_step,  // 1: the pair's next kick ends the row's next step (a revision: the change)
    count
  };
  // The SIMD width the pair loops are padded to. A half row holds about 9 interacting pairs (a
  // full one 18): unpadded, the scalar remainder of the 8-wide loop took 3 times the time of
  // the vector body (perf, wind tunnel).
  static constexpr std::size_t kLanes = 8;
  static constexpr std::size_t kStride = 264;
  static constexpr std::size_t kChunk = kStride - kLanes;  // candidates per collect()

  std::vector<double> storage = std::vector<double>(count * kStride, 0.0);
  std::vector<std::uint32_t> partner = std::vector<std::uint32_t>(kStride, 0);
  std::vector<std::uint32_t> index;  // the symmetric sweep's row half

  double* field(int f) { return storage.data() + static_cast<std::size_t>(f) * kStride; }

  // Fills slots [n, n rounded up to kLanes) with pairs that add nothing: massless (the pair
  // terms of side a are all times m_b), at rest relative to a (w = 0: no viscosity), silent (c =
  // 0: their signal speed is c_a, which v_sig starts from) and beyond the support (r2 = r2_far >
  // 0, so 1/r is finite). Their other fields are whatever finite values the slots last held
  // (zeros, or a neighbour's); the symmetric sweep does not scatter them. Returns the padded
  // count; n <= kChunk.
  std::size_t pad(std::size_t n, double r2_far) {
    const std::size_t end = (n + kLanes - 1) / kLanes * kLanes;
    for (std::size_t k = n; k < end; ++k) {
      field(r2)[k] = r2_far;
      field(v_dot_x)[k] = 0.0;
      field(m)[k] = 0.0;
      field(c)[k] = 0.0;
      field(closing)[k] = 0.0;
      field(opening)[k] = 0.0;
      field(own_step)[k] = 0.0;
    }
    return end;
  }
};

// One PairBuffer per thread: the pair scratch a ForceWorkspace holds (forces.hpp).
template <int Dim>
struct PairBuffers {
  std::vector<PairBuffer<Dim>> buffers;
};

// A row's own kick weights (pair_kicks.hpp), which its rates are kicked with whole: the pair
// kicks add the difference. A revision weighs every pair by itself.
struct OwnWeights {
  double closing = 0.0;
  double opening = 0.0;
  bool revision = false;
};

// The columns of a PairBuffer, each a constant offset from one pointer (held in a local, so
// that it stays in a register). Both sweeps fill them with collect() and read them with side().
template <int Dim>
struct PairColumns {
  using F = PairBuffer<Dim>;
  double* base;
  std::uint32_t* partner;

  explicit PairColumns(PairBuffer<Dim>& b) : base(b.storage.data()), partner(b.partner.data()) {}

  double* column(int f) const { return base + static_cast<std::size_t>(f) * F::kStride; }
  double* dx(int d) const { return column(d < Dim ? d : 0); }
  double* r2() const { return column(F::r2); }
  double* v_dot_x() const { return column(F::v_dot_x); }
  double* h() const { return column(F::h); }
  double* closing() const { return column(F::closing); }
  double* opening() const { return column(F::opening); }
  double* own_step() const { return column(F::own_step); }

  // Collects the candidates of particle a that interact with it (|x_ab| < support max(h_a,
  // h_b), x_ab != 0) into slots 0..n-1 and returns n; at most kChunk candidates. Branch-free
  // compaction: every candidate is written at slot n and n advances only for an interacting
  // one. About a third of the listed candidates (the skin, the max(h_a, h_b) rule) fail the
  // test in no predictable order; a branch on it mispredicted so often that this copy loop cost
  // more than the SIMD sum after it. The lines of the candidates a few ahead are prefetched
  // (they lie scattered over a few cell rows).
  //
  // Clocked (individual time steps, pair_kicks.hpp): each slot also gets the pair's closing and
  // opening weights less the row's own, and a row that is not evaluated (`row.evaluated` false)
  // keeps only its evaluated partners. A revision (own.revision) has only its opening weight.
  template <bool Conduction, bool Clocked = false, typename Separation>
  std::size_t collect(const ForceSource<Dim>& a, std::span<const std::uint32_t> candidates,
                      std::span<const ForceSource<Dim>> src, const Separation& separation,
                      double support2, const PairClock* clocks = nullptr,
                      const PairClock& row = PairClock{}, const OwnWeights& own = {}) const {
    std::size_t n = 0;
    const std::size_t count = candidates.size();
    double* const col = base;
    constexpr std::size_t S = F::kStride;
    for (std::size_t k = 0; k < count; ++k) {
      if (k + kPrefetchAhead < count) {
        const ForceSource<Dim>* ahead = &src[candidates[k + kPrefetchAhead]];
        __builtin_prefetch(ahead);
        __builtin_prefetch(reinterpret_cast<const char*>(ahead) + 64);
      }
      const std::uint32_t j = candidates[k];
      const ForceSource<Dim>& b = src[j];
      const Vec<Dim> x_ab = separation(a.x, b.x);
      const double r2_ab = x_ab.squaredNorm();
      const double h_max = std::max(a.side.h, b.side.h);
      bool interacts = (r2_ab < support2 * h_max * h_max) & (r2_ab != 0.0);
      double* const slot = col + n;
      if constexpr (Clocked) {
        const PairClock& other = clocks[j];
        if (own.revision) {
          slot[F::closing * S] = 0.0;
          slot[F::opening * S] = pair_revision_weight(row, other);
          slot[F::own_step * S] =
              (other.revised >= row.revised ? 1.0 : 0.0) - (other.next >= row.next ? 1.0 : 0.0);
        } else {
          interacts = interacts & (row.evaluated | other.evaluated);
          slot[F::closing * S] = pair_closing_weight(row, other) - own.closing;
          slot[F::opening * S] = pair_opening_weight(row, other) - own.opening;
          slot[F::own_step * S] = other.next >= row.next ? 1.0 : 0.0;
        }
      }
      for (int d = 0; d < Dim; ++d) slot[d * S] = x_ab[d];
      slot[F::r2 * S] = r2_ab;
      slot[F::v_dot_x * S] = (a.v - b.v).dot(x_ab);
      slot[F::h * S] = b.side.h;
      slot[F::h_inv * S] = b.side.h_inv;
      slot[F::grad_norm * S] = b.side.grad_norm;
      slot[F::m * S] = b.side.m;
      slot[F::rho * S] = b.side.rho;
      slot[F::c * S] = b.side.c;
      slot[F::pressure_term * S] = b.side.pressure_term;
      slot[F::visc_scale * S] = b.side.visc_scale;
      if constexpr (Conduction) {
        slot[F::p * S] = b.side.p;
        slot[F::u * S] = b.side.u;
      }
      partner[n] = j;
      n += interacts ? 1 : 0;
    }
    return n;
  }

  // The neighbour's side of slot k.
  template <bool Conduction>
  PairSide side(std::size_t k) const {
    constexpr std::size_t S = F::kStride;
    const double* const slot = base + k;
    PairSide sb;
    sb.h = slot[F::h * S];
    sb.h_inv = slot[F::h_inv * S];
    sb.grad_norm = slot[F::grad_norm * S];
    sb.m = slot[F::m * S];
    sb.rho = slot[F::rho * S];
    sb.c = slot[F::c * S];
    sb.pressure_term = slot[F::pressure_term * S];
    sb.visc_scale = slot[F::visc_scale * S];
    if constexpr (Conduction) {
      sb.p = slot[F::p * S];
      sb.u = slot[F::u * S];
    }
    return sb;
  }
};

// The gather loop for one compile-time formulation: per particle, collect the neighbours within
// support max(h_a, h_b) into the buffer (scalar), then sum pair_interaction over them (SIMD).
//
// Clocked (individual time steps): the rows also sum their pair kicks into kick_v, kick_u
// (forces.hpp); a row that is not evaluated writes nothing else.
template <typename K, typename Form, int Dim, bool Clocked = false, typename Separation>
void force_gather(ParticleSet<Dim>& p, std::size_t n_active, const NeighbourList& list,
                  const Separation& separation, const PairCoefficients& coefficients,
                  std::span<const ForceSource<Dim>> src, std::span<double> v_sig,
                  std::vector<PairBuffer<Dim>>& buffers, std::span<const std::uint32_t> only,
                  ForceWorkspace<Dim>* kicks = nullptr) {
  using F = PairBuffer<Dim>;
  const auto count = static_cast<std::ptrdiff_t>(only.empty() ? n_active : only.size());
  const double support2 = K::support * K::support;
  buffers.resize(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel
  {
    PairBuffer<Dim>& buffer = buffers[static_cast<std::size_t>(omp_get_thread_num())];
    const PairColumns<Dim> col(buffer);
#pragma omp for schedule(dynamic, 64)
    for (std::ptrdiff_t k = 0; k < count; ++k) {
      const std::size_t i = only.empty() ? std::size_t(k) : only[std::size_t(k)];
      const ForceSource<Dim>& a = src[i];
      std::span<const std::uint32_t> neighbours = list.of(i);
      const PairSide sa = a.side;
      double a0 = 0.0, a1 = 0.0, a2 = 0.0, du_dt = 0.0, v_max = sa.c;
      double c0 = 0.0, c1 = 0.0, c2 = 0.0, c_du = 0.0, o0 = 0.0, o1 = 0.0, o2 = 0.0, o_du = 0.0;
      double s0 = 0.0, s1 = 0.0, s2 = 0.0, s_du = 0.0;
      PairClock row;
      OwnWeights own;
      if constexpr (Clocked) {
        row = kicks->clocks[i];
        own.revision = kicks->revising;
        if (!kicks->marked[i]) {
          // Only the marked partners count: picked by a flag, before any neighbour is read.
          if (buffer.index.size() < neighbours.size()) buffer.index.resize(2 * neighbours.size());
          std::uint32_t* const kept = buffer.index.data();
          std::size_t n_kept = 0;
          for (const std::uint32_t j : neighbours) {
            kept[n_kept] = j;
            n_kept += kicks->marked[j];
          }
          neighbours = std::span<const std::uint32_t>(kept, n_kept);
        }
        if (row.evaluated && !own.revision) {
          own.closing = pair_closing_weight(row, far_clock());
          own.opening = pair_opening_weight(row, far_clock());
        }
      }
      for (std::size_t first = 0; first < neighbours.size(); first += F::kChunk) {
        const auto chunk =
            neighbours.subspan(first, std::min(F::kChunk, neighbours.size() - first));
        std::size_t n = col.template collect<Form::conduction, Clocked>(
            a, chunk, src, separation, support2, Clocked ? kicks->clocks.data() : nullptr, row,
            own);
        n = buffer.pad(n, 4.0 * support2 * a.side.h * a.side.h);
        const double* d0 = col.dx(0);
        const double* d1 = col.dx(1);
        const double* d2 = col.dx(2);
        const double* r2s = col.r2();
        const double* v_dot_xs = col.v_dot_x();
        const double* wc = col.closing();
        const double* wo = col.opening();
        const double* ws = col.own_step();
#pragma omp simd reduction(+ : a0, a1, a2, du_dt, c0, c1, c2, c_du, o0, o1, o2, o_du, s0, s1, s2, \
                               s_du) reduction(max : v_max)
        for (std::size_t k = 0; k < n; ++k) {
          const PairSide sb = col.template side<Form::conduction>(k);
          const PairScalars s =
              pair_interaction<K, Form>(sa, sb, r2s[k], v_dot_xs[k], coefficients);
          a0 -= s.radial * d0[k];
          if constexpr (Dim > 1) a1 -= s.radial * d1[k];
          if constexpr (Dim > 2) a2 -= s.radial * d2[k];
          du_dt += s.du_dt;
          v_max = std::max(v_max, s.v_sig);
          if constexpr (Clocked) {
            const double close = s.radial * wc[k];
            const double open = s.radial * wo[k];
            c0 -= close * d0[k];
            o0 -= open * d0[k];
            if constexpr (Dim > 1) c1 -= close * d1[k];
            if constexpr (Dim > 1) o1 -= open * d1[k];
            if constexpr (Dim > 2) c2 -= close * d2[k];
            if constexpr (Dim > 2) o2 -= open * d2[k];
            c_du += s.du_dt * wc[k];
            o_du += s.du_dt * wo[k];
            const double kept = s.radial * ws[k];
            s0 -= kept * d0[k];
            if constexpr (Dim > 1) s1 -= kept * d1[k];
            if constexpr (Dim > 2) s2 -= kept * d2[k];
            s_du += s.du_dt * ws[k];
          }
        }
      }
      if constexpr (Clocked) {
        Vec<Dim> close, open;
        close[0] = c0;
        open[0] = o0;
        if constexpr (Dim > 1) close[1] = c1;
        if constexpr (Dim > 1) open[1] = o1;
        if constexpr (Dim > 2) close[2] = c2;
        if constexpr (Dim > 2) open[2] = o2;
        kicks->close_v[i] = close;
        kicks->open_v[i] = open;
        kicks->close_u[i] = c_du;
        kicks->open_u[i] = o_du;
        if (!row.evaluated) continue;
        Vec<Dim> self;
        self[0] = s0;
        if constexpr (Dim > 1) self[1] = s1;
        if constexpr (Dim > 2) self[2] = s2;
        if (kicks->revising) {  // the change of the set kicked on its own step
          kicks->own_step_a[i] += self;
          kicks->own_step_dudt[i] += s_du;
          continue;
        }
        kicks->own_step_a[i] = self;
        kicks->own_step_dudt[i] = s_du;
      }
      Vec<Dim> acc;
      acc[0] = a0;
      if constexpr (Dim > 1) acc[1] = a1;
      if constexpr (Dim > 2) acc[2] = a2;
      p.a[i] = acc;
      p.dudt[i] = du_dt;
      v_sig[i] = v_max;
    }
  }
}

// The symmetric sweep for one compile-time formulation, on one thread: particle i takes the
// listed j > i (the lists are symmetric, so each pair comes once), collects the interacting ones
// into the buffer as force_gather does, evaluates both sides in SIMD and adds j's side to j
// (ghosts, j >= n_active, take nothing). a, du/dt and v_sig of the active particles are summed
// into, in the order of the lower index: deterministic.
template <typename K, typename Form, int Dim, typename Separation>
void force_symmetric(ParticleSet<Dim>& p, std::size_t n_active, const NeighbourList& list,
                     const Separation& separation, const PairCoefficients& coefficients,
                     std::span<const ForceSource<Dim>> src, std::span<double> v_sig,
                     PairBuffer<Dim>& buffer) {
  using F = PairBuffer<Dim>;
  const double support2 = K::support * K::support;
  for (std::size_t i = 0; i < n_active; ++i) {
    p.a[i] = Vec<Dim>::Zero();
    p.dudt[i] = 0.0;
    v_sig[i] = src[i].side.c;
  }
  const PairColumns<Dim> col(buffer);
  for (std::size_t i = 0; i < n_active; ++i) {
    const ForceSource<Dim>& a = src[i];
    const auto neighbours = list.of(i);
    if (buffer.index.size() < neighbours.size()) buffer.index.resize(2 * neighbours.size());
    // The upper half of the row, by index alone (no neighbour data read for the lower half).
    std::uint32_t* const upper = buffer.index.data();
    std::size_t n_upper = 0;
    for (std::uint32_t j : neighbours) {
      upper[n_upper] = j;
      n_upper += j > i ? 1 : 0;
    }
    const PairSide sa = a.side;
    double a0 = 0.0, a1 = 0.0, a2 = 0.0, du_dt = 0.0, v_max = 0.0;
    for (std::size_t first = 0; first < n_upper; first += F::kChunk) {
      const std::size_t n_pairs = col.template collect<Form::conduction>(
          a, std::span<const std::uint32_t>(upper + first, std::min(F::kChunk, n_upper - first)),
          src, separation, support2);
      const std::size_t n = buffer.pad(n_pairs, 4.0 * support2 * a.side.h * a.side.h);
      // The pair results of j's side go back into the buffer (radial into r2, du_b into v_dot_x,
      // v_sig into h: each slot is read before it is written).
      const double* d0 = col.dx(0);
      const double* d1 = col.dx(1);
      const double* d2 = col.dx(2);
      double* const r2s = col.r2();
      double* const v_dot_xs = col.v_dot_x();
      double* const hs = col.h();
      const std::uint32_t* const js = col.partner;
#pragma omp simd reduction(+ : a0, a1, a2, du_dt) reduction(max : v_max)
      for (std::size_t k = 0; k < n; ++k) {
        const PairSide sb = col.template side<Form::conduction>(k);
        const PairBoth s =
            pair_interaction_both<K, Form>(sa, sb, r2s[k], v_dot_xs[k], coefficients);
        const double radial_a = sb.m * s.radial;
        a0 -= radial_a * d0[k];
        if constexpr (Dim > 1) a1 -= radial_a * d1[k];
        if constexpr (Dim > 2) a2 -= radial_a * d2[k];
        du_dt += sb.m * s.du_a;
        v_max = std::max(v_max, s.v_sig);
        r2s[k] = sa.m * s.radial;
        v_dot_xs[k] = sa.m * s.du_b;
        hs[k] = s.v_sig;
      }
      for (std::size_t k = 0; k < n_pairs; ++k) {
        const std::uint32_t j = js[k];
        if (j >= n_active) continue;
        Vec<Dim> x_ab;
        x_ab[0] = d0[k];
        if constexpr (Dim > 1) x_ab[1] = d1[k];
        if constexpr (Dim > 2) x_ab[2] = d2[k];
        p.a[j] += r2s[k] * x_ab;
        p.dudt[j] += v_dot_xs[k];
        v_sig[j] = std::max(v_sig[j], hs[k]);
      }
    }
    Vec<Dim> acc;
    acc[0] = a0;
    if constexpr (Dim > 1) acc[1] = a1;
    if constexpr (Dim > 2) acc[2] = a2;
    p.a[i] += acc;
    p.dudt[i] += du_dt;
    v_sig[i] = std::max(v_sig[i], v_max);
  }
}

template <int Dim>
void reset_kicks(ForceWorkspace<Dim>& work, std::size_t n) {
  work.close_v.assign(n, Vec<Dim>::Zero());
  work.open_v.assign(n, Vec<Dim>::Zero());
  work.close_u.assign(n, 0.0);
  work.open_u.assign(n, 0.0);
  work.own_step_a.resize(n);
  work.own_step_dudt.resize(n);
}

template <typename K, int Dim>
void force_loop(ParticleSet<Dim>& particles, std::size_t n_active, const NeighbourList& list,
                const Box<Dim>& box, const Scheme& scheme, ForceWorkspace<Dim>& work,
                std::span<const std::uint32_t> only = {}) {
  if (n_active > particles.size() || list.particles() < n_active) {
    throw std::invalid_argument("forces: n_active must not exceed the particles or the list");
  }
  prepare_force_sources<K, Dim>(particles, scheme, work.source);
  if (!work.pairs) work.pairs = std::make_unique<PairBuffers<Dim>>();
  std::vector<PairBuffer<Dim>>& buffers = work.pairs->buffers;
  work.v_sig.resize(n_active);
  if (work.pair_kicks) {
    if (work.clocks.size() != particles.size())
      throw std::invalid_argument("forces: a clock for every particle, ghosts included");
    reset_kicks(work, n_active);
  }
  const PairCoefficients coefficients = PairCoefficients::from(scheme);
  const bool symmetric = only.empty()
                         && (work.sweep == PairSweep::symmetric
                             || (work.sweep == PairSweep::automatic && omp_get_max_threads() == 1));
  with_separation(box, [&](const auto& separation) {
    with_formulation(scheme, [&]<typename Form>() {
      if (work.pair_kicks) {
        const std::span<const ForceSource<Dim>> sources(work.source);
        force_gather<K, Form, Dim, true>(particles, n_active, list, separation, coefficients,
                                         sources, work.v_sig, buffers, only, &work);
        if (!work.passive.empty())
          force_gather<K, Form, Dim, true>(particles, n_active, list, separation, coefficients,
                                           sources, work.v_sig, buffers, work.passive, &work);
      } else if (symmetric) {
        buffers.resize(std::max<std::size_t>(buffers.size(), 1));
        force_symmetric<K, Form, Dim>(particles, n_active, list, separation, coefficients,
                                      std::span<const ForceSource<Dim>>(work.source), work.v_sig,
                                      buffers[0]);
      } else {
        force_gather<K, Form, Dim>(particles, n_active, list, separation, coefficients,
                                   std::span<const ForceSource<Dim>>(work.source), work.v_sig,
                                   buffers, only);
      }
    });
  });
}

// The revision of the pair kicks (revise_pair_kicks): the gather loop over `rows` on the
// sources of the last pass.
template <typename K, int Dim>
void revision_loop(ParticleSet<Dim>& particles, std::size_t n_active, const NeighbourList& list,
                   const Box<Dim>& box, const Scheme& scheme, ForceWorkspace<Dim>& work,
                   std::span<const std::uint32_t> rows) {
  if (work.clocks.size() != particles.size() || work.source.size() != particles.size())
    throw std::invalid_argument("revise_pair_kicks: the clocks and sources of every particle");
  if (rows.empty()) return;
  if (!work.pairs) work.pairs = std::make_unique<PairBuffers<Dim>>();
  reset_kicks(work, n_active);
  const PairCoefficients coefficients = PairCoefficients::from(scheme);
  work.revising = true;
  with_separation(box, [&](const auto& separation) {
    with_formulation(scheme, [&]<typename Form>() {
      force_gather<K, Form, Dim, true>(particles, n_active, list, separation, coefficients,
                                       std::span<const ForceSource<Dim>>(work.source), work.v_sig,
                                       work.pairs->buffers, rows, &work);
    });
  });
  work.revising = false;
}

}  // namespace shockbench::solver
