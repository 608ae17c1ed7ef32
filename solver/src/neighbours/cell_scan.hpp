#pragma once
// The two inner loops of the cell list (private to solver/src), in float: sixteen lanes with
// AVX-512, eight with AVX2, or scalar, all taking exactly the same decisions and producing the
// same order.
//   gather: copy the candidates of one home cell (its neighbouring cells, each with its own
//           offset into the home cell's frame) into one contiguous buffer, dropping those too
//           far from the home cell to pair with any of its particles;
//   scan:   one home particle against the whole buffer.
// One contiguous candidate range per home particle keeps the loop-exit branch predictable.

#include <array>
#include <bit>
#include <cstdint>

#if defined(__AVX512F__) || defined(__AVX2__)
#include <immintrin.h>
#endif

namespace shockbench::solver::detail {

// Structure-of-arrays candidates; loads may read up to 15 entries past a range's end, so every
// array is padded by at least 16 finite entries.
template <int Dim>
struct Candidates {
  std::array<const float*, Dim> x;  // position in a float frame
  const float* r2;                  // interaction radius squared
  const std::uint32_t* id;          // particle index written into the lists
};
template <int Dim>
struct CandidateBuffer {  // the gather output, with room for 16 entries of store overrun
  std::array<float*, Dim> x;
  float* r2;
  std::uint32_t* id;
};

#if defined(__AVX2__) && !defined(__AVX512F__)
// permutation[m] moves the lanes set in the 8-bit mask m to the front, in lane order.
struct CompressTable {
  alignas(32) std::uint32_t permutation[256][8];
};
constexpr CompressTable make_compress_table() {
  CompressTable t{};
  for (unsigned m = 0; m < 256; ++m) {
    unsigned n = 0;
    for (unsigned lane = 0; lane < 8; ++lane) {
      if ((m >> lane) & 1u) t.permutation[m][n++] = lane;
    }
  }
  return t;
}
inline constexpr CompressTable compress_table = make_compress_table();
inline __m256i compress_permutation(unsigned mask) {
  return _mm256_load_si256(reinterpret_cast<const __m256i*>(compress_table.permutation[mask]));
}
#endif

#if defined(__AVX512F__)
// _mm512_max_ps in its masked form: GCC 12 warns on the undefined pass-through of the plain one.
inline __m512 max16(__m512 a, __m512 b) {
  return _mm512_mask_max_ps(a, 0xFFFF, a, b);
}
#endif

// Appends to `buffer` (from index n) the candidates k in [begin, end), moved into the home frame
// (x - offset), unless their squared distance to the home cell [0, size] is at least
// max(home_r2, r2[k]) * (1 + slack) + band: such a candidate is out of reach of every particle
// of the home cell. Returns the new number of entries.
template <int Dim>
inline std::uint32_t gather(const Candidates<Dim>& a, std::uint32_t begin, std::uint32_t end,
                            const std::array<float, Dim>& offset,
                            const std::array<float, Dim>& size, float home_r2, float slack,
                            float band, const CandidateBuffer<Dim>& out, std::uint32_t n) {
#if defined(__AVX512F__)
  const __m512 zero = _mm512_setzero_ps();
  const __m512 vhome = _mm512_set1_ps(home_r2);
  const __m512 vslack = _mm512_set1_ps(1.0f + slack);
  const __m512 vband = _mm512_set1_ps(band);
  for (std::uint32_t j = begin; j < end; j += 16) {
    const std::uint32_t left = end - j;
    const __mmask16 live = static_cast<__mmask16>(left >= 16 ? 0xFFFFu : (1u << left) - 1u);
    __m512 q[Dim];
    __m512 d2 = zero;
    for (int d = 0; d < Dim; ++d) {
      q[d] = _mm512_sub_ps(_mm512_loadu_ps(a.x[d] + j), _mm512_set1_ps(offset[d]));
      const __m512 gap = max16(
          max16(_mm512_sub_ps(zero, q[d]), _mm512_sub_ps(q[d], _mm512_set1_ps(size[d]))), zero);
      d2 = _mm512_fmadd_ps(gap, gap, d2);
    }
    const __m512 r2 = _mm512_loadu_ps(a.r2 + j);
    const __m512 reach = _mm512_fmadd_ps(max16(vhome, r2), vslack, vband);
    const __mmask16 keep = _mm512_mask_cmp_ps_mask(live, d2, reach, _CMP_LT_OQ);
    for (int d = 0; d < Dim; ++d)
      _mm512_storeu_ps(out.x[d] + n, _mm512_maskz_compress_ps(keep, q[d]));
    _mm512_storeu_ps(out.r2 + n, _mm512_maskz_compress_ps(keep, r2));
    _mm512_storeu_si512(
        static_cast<void*>(out.id + n),
        _mm512_maskz_compress_epi32(keep, _mm512_loadu_si512(static_cast<const void*>(a.id + j))));
    n += static_cast<std::uint32_t>(std::popcount(static_cast<unsigned>(keep)));
  }
#elif defined(__AVX2__)
  const __m256 zero = _mm256_setzero_ps();
  const __m256 vhome = _mm256_set1_ps(home_r2);
  const __m256 vslack = _mm256_set1_ps(1.0f + slack);
  const __m256 vband = _mm256_set1_ps(band);
  for (std::uint32_t j = begin; j < end; j += 8) {
    const std::uint32_t left = end - j;
    const unsigned live = left >= 8 ? 0xFFu : (1u << left) - 1u;
    __m256 q[Dim];
    __m256 d2 = zero;
    for (int d = 0; d < Dim; ++d) {
      q[d] = _mm256_sub_ps(_mm256_loadu_ps(a.x[d] + j), _mm256_set1_ps(offset[d]));
      const __m256 gap = _mm256_max_ps(
          _mm256_max_ps(_mm256_sub_ps(zero, q[d]), _mm256_sub_ps(q[d], _mm256_set1_ps(size[d]))),
          zero);
      d2 = _mm256_fmadd_ps(gap, gap, d2);
    }
    const __m256 r2 = _mm256_loadu_ps(a.r2 + j);
    const __m256 reach = _mm256_fmadd_ps(_mm256_max_ps(vhome, r2), vslack, vband);
    const unsigned keep =
        live & static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(d2, reach, _CMP_LT_OQ)));
    const __m256i perm = compress_permutation(keep);
    for (int d = 0; d < Dim; ++d) {
      _mm256_storeu_ps(out.x[d] + n, _mm256_permutevar8x32_ps(q[d], perm));
    }
    _mm256_storeu_ps(out.r2 + n, _mm256_permutevar8x32_ps(r2, perm));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out.id + n),
                        _mm256_permutevar8x32_epi32(
                            _mm256_loadu_si256(reinterpret_cast<const __m256i*>(a.id + j)), perm));
    n += static_cast<std::uint32_t>(std::popcount(keep));
  }
#else
  for (std::uint32_t k = begin; k < end; ++k) {
    float d2 = 0.0f;
    std::array<float, Dim> q{};
    for (int d = 0; d < Dim; ++d) {
      q[d] = a.x[d][k] - offset[d];
      float gap = -q[d] > q[d] - size[d] ? -q[d] : q[d] - size[d];
      gap = gap > 0.0f ? gap : 0.0f;
      d2 += gap * gap;
    }
    const float r2 = a.r2[k];
    if (d2 < (home_r2 > r2 ? home_r2 : r2) * (1.0f + slack) + band) {
      for (int d = 0; d < Dim; ++d) out.x[d][n] = q[d];
      out.r2[n] = r2;
      out.id[n] = a.id[k];
      ++n;
    }
  }
#endif
  return n;
}

// Appends to `out` the ids of the candidates k in [0, end), id[k] != self, with
//   |p - x[k]|^2 < max(r2i, r2[k]).
// A candidate whose float distance lies within `band` of the threshold is decided by exact(k)
// instead (double precision, the oracle's formula). `out` needs 16 spare entries past the last
// one written. Candidates are appended in increasing k.
template <int Dim, class Exact>
inline std::uint32_t* scan(const Candidates<Dim>& a, std::uint32_t end,
                           const std::array<float, Dim>& p, float r2i, float band,
                           std::uint32_t self, std::uint32_t* out, const Exact& exact) {
#if defined(__AVX512F__)
  __m512 vp[Dim];
  for (int d = 0; d < Dim; ++d) vp[d] = _mm512_set1_ps(p[d]);
  const __m512 vr2i = _mm512_set1_ps(r2i);
  const __m512 vband = _mm512_set1_ps(band);
  const __m512i vself = _mm512_set1_epi32(static_cast<int>(self));
  for (std::uint32_t j = 0; j < end; j += 16) {
    const __m512 dx = _mm512_sub_ps(vp[0], _mm512_loadu_ps(a.x[0] + j));
    __m512 d2 = _mm512_mul_ps(dx, dx);
    for (int d = 1; d < Dim; ++d) {
      const __m512 dd = _mm512_sub_ps(vp[d], _mm512_loadu_ps(a.x[d] + j));
      d2 = _mm512_fmadd_ps(dd, dd, d2);
    }
    const __m512 threshold = max16(vr2i, _mm512_loadu_ps(a.r2 + j));
    const __m512i ids = _mm512_loadu_si512(static_cast<const void*>(a.id + j));
    const std::uint32_t left = end - j;
    const __mmask16 live = _mm512_mask_cmpneq_epi32_mask(
        static_cast<__mmask16>(left >= 16 ? 0xFFFFu : (1u << left) - 1u), ids, vself);
    unsigned in = _mm512_mask_cmp_ps_mask(live, d2, _mm512_sub_ps(threshold, vband), _CMP_LT_OQ);
    unsigned maybe = _mm512_mask_cmp_ps_mask(static_cast<__mmask16>(live & ~in), d2,
                                             _mm512_add_ps(threshold, vband), _CMP_LT_OQ);
    while (maybe != 0u) [[unlikely]] {
        const int lane = std::countr_zero(maybe);
        if (exact(j + static_cast<std::uint32_t>(lane))) in |= 1u << lane;
        maybe &= maybe - 1u;
      }
    _mm512_storeu_si512(static_cast<void*>(out),
                        _mm512_maskz_compress_epi32(static_cast<__mmask16>(in), ids));
    out += std::popcount(in);
  }
#elif defined(__AVX2__)
  __m256 vp[Dim];
  for (int d = 0; d < Dim; ++d) vp[d] = _mm256_set1_ps(p[d]);
  const __m256 vr2i = _mm256_set1_ps(r2i);
  const __m256 vband = _mm256_set1_ps(band);
  const __m256i vself = _mm256_set1_epi32(static_cast<int>(self));
  for (std::uint32_t j = 0; j < end; j += 8) {
    const __m256 dx = _mm256_sub_ps(vp[0], _mm256_loadu_ps(a.x[0] + j));
    __m256 d2 = _mm256_mul_ps(dx, dx);
    for (int d = 1; d < Dim; ++d) {
      const __m256 dd = _mm256_sub_ps(vp[d], _mm256_loadu_ps(a.x[d] + j));
      d2 = _mm256_fmadd_ps(dd, dd, d2);
    }
    const __m256 threshold = _mm256_max_ps(vr2i, _mm256_loadu_ps(a.r2 + j));
    const __m256i ids = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(a.id + j));
    const std::uint32_t left = end - j;
    const unsigned is_self = static_cast<unsigned>(
        _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(ids, vself))));
    const unsigned live = (left >= 8 ? 0xFFu : (1u << left) - 1u) & ~is_self;
    unsigned in = live
                  & static_cast<unsigned>(_mm256_movemask_ps(
                      _mm256_cmp_ps(d2, _mm256_sub_ps(threshold, vband), _CMP_LT_OQ)));
    unsigned maybe = live & ~in
                     & static_cast<unsigned>(_mm256_movemask_ps(
                         _mm256_cmp_ps(d2, _mm256_add_ps(threshold, vband), _CMP_LT_OQ)));
    while (maybe != 0u) [[unlikely]] {
        const int lane = std::countr_zero(maybe);
        if (exact(j + static_cast<std::uint32_t>(lane))) in |= 1u << lane;
        maybe &= maybe - 1u;
      }
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out),
                        _mm256_permutevar8x32_epi32(ids, compress_permutation(in)));
    out += std::popcount(in);
  }
#else
  for (std::uint32_t k = 0; k < end; ++k) {
    if (a.id[k] == self) continue;
    float d2 = 0.0f;
    for (int d = 0; d < Dim; ++d) {
      const float dd = p[d] - a.x[d][k];
      d2 += dd * dd;
    }
    const float threshold = r2i > a.r2[k] ? r2i : a.r2[k];
    if (d2 < threshold - band || (d2 < threshold + band && exact(k))) *out++ = a.id[k];
  }
#endif
  return out;
}

// Two home particles against the same candidates: the same rows as scan() for a, then for b,
// written one after the other from `out` (returned: the end of each). Sharing the loads and the
// loop gives the processor two independent chains to overlap. `scratch` holds b's row on the way
// and needs end + 16 entries; `out` needs room for both rows plus 16.
template <int Dim, class ExactA, class ExactB>
inline std::array<std::uint32_t*, 2> scan_pair(const Candidates<Dim>& a, std::uint32_t end,
                                               const std::array<float, Dim>& pa, float r2a,
                                               std::uint32_t self_a, const ExactA& exact_a,
                                               const std::array<float, Dim>& pb, float r2b,
                                               std::uint32_t self_b, const ExactB& exact_b,
                                               float band, std::uint32_t* out,
                                               std::uint32_t* scratch) {
#if defined(__AVX512F__)
  __m512 va[Dim], vb[Dim];
  for (int d = 0; d < Dim; ++d) {
    va[d] = _mm512_set1_ps(pa[d]);
    vb[d] = _mm512_set1_ps(pb[d]);
  }
  const __m512 vr2a = _mm512_set1_ps(r2a), vr2b = _mm512_set1_ps(r2b);
  const __m512 vband = _mm512_set1_ps(band);
  const __m512i vself_a = _mm512_set1_epi32(static_cast<int>(self_a));
  const __m512i vself_b = _mm512_set1_epi32(static_cast<int>(self_b));
  std::uint32_t* wa = out;
  std::uint32_t* wb = scratch;
  for (std::uint32_t j = 0; j < end; j += 16) {
    __m512 x = _mm512_loadu_ps(a.x[0] + j);
    __m512 da = _mm512_sub_ps(va[0], x), db = _mm512_sub_ps(vb[0], x);
    __m512 d2a = _mm512_mul_ps(da, da), d2b = _mm512_mul_ps(db, db);
    for (int d = 1; d < Dim; ++d) {
      x = _mm512_loadu_ps(a.x[d] + j);
      da = _mm512_sub_ps(va[d], x);
      db = _mm512_sub_ps(vb[d], x);
      d2a = _mm512_fmadd_ps(da, da, d2a);
      d2b = _mm512_fmadd_ps(db, db, d2b);
    }
    const __m512 r2 = _mm512_loadu_ps(a.r2 + j);
    const __m512 ta = max16(vr2a, r2), tb = max16(vr2b, r2);
    const __m512i ids = _mm512_loadu_si512(static_cast<const void*>(a.id + j));
    const std::uint32_t left = end - j;
    const auto tail = static_cast<__mmask16>(left >= 16 ? 0xFFFFu : (1u << left) - 1u);
    const __mmask16 live_a = _mm512_mask_cmpneq_epi32_mask(tail, ids, vself_a);
    const __mmask16 live_b = _mm512_mask_cmpneq_epi32_mask(tail, ids, vself_b);
    unsigned in_a = _mm512_mask_cmp_ps_mask(live_a, d2a, _mm512_sub_ps(ta, vband), _CMP_LT_OQ);
    unsigned in_b = _mm512_mask_cmp_ps_mask(live_b, d2b, _mm512_sub_ps(tb, vband), _CMP_LT_OQ);
    unsigned maybe_a = _mm512_mask_cmp_ps_mask(static_cast<__mmask16>(live_a & ~in_a), d2a,
                                               _mm512_add_ps(ta, vband), _CMP_LT_OQ);
    unsigned maybe_b = _mm512_mask_cmp_ps_mask(static_cast<__mmask16>(live_b & ~in_b), d2b,
                                               _mm512_add_ps(tb, vband), _CMP_LT_OQ);
    if ((maybe_a | maybe_b) != 0u) [[unlikely]] {
      for (; maybe_a != 0u; maybe_a &= maybe_a - 1u) {
        const int lane = std::countr_zero(maybe_a);
        if (exact_a(j + static_cast<std::uint32_t>(lane))) in_a |= 1u << lane;
      }
      for (; maybe_b != 0u; maybe_b &= maybe_b - 1u) {
        const int lane = std::countr_zero(maybe_b);
        if (exact_b(j + static_cast<std::uint32_t>(lane))) in_b |= 1u << lane;
      }
    }
    _mm512_storeu_si512(static_cast<void*>(wa),
                        _mm512_maskz_compress_epi32(static_cast<__mmask16>(in_a), ids));
    _mm512_storeu_si512(static_cast<void*>(wb),
                        _mm512_maskz_compress_epi32(static_cast<__mmask16>(in_b), ids));
    wa += std::popcount(in_a);
    wb += std::popcount(in_b);
  }
  const std::uint32_t nb = static_cast<std::uint32_t>(wb - scratch);
  for (std::uint32_t e = 0; e < nb; e += 16) {
    _mm512_storeu_si512(static_cast<void*>(wa + e),
                        _mm512_loadu_si512(static_cast<const void*>(scratch + e)));
  }
  return {wa, wa + nb};
#else
  (void)scratch;
  std::uint32_t* const ea = scan<Dim>(a, end, pa, r2a, band, self_a, out, exact_a);
  return {ea, scan<Dim>(a, end, pb, r2b, band, self_b, ea, exact_b)};
#endif
}

}  // namespace shockbench::solver::detail
