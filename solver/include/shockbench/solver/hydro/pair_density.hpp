#pragma once
// Density sums of one particle with a symmetric pair kernel (Scheme::pair_kernel mean_h or
// kernel_average, SmoothingMode::stepwise; level_pair.hpp):
//   rho_i = m_i W(0, h_i) + sum_j m_j W_ij,   div = sum_j m_j dW_ij/dr v_ij . x_hat_ij,
//   curl = sum_j m_j dW_ij/dr (v_ij x x_hat_ij),
// W_ij = W(r, (h_i + h_j)/2) or [W(r, h_i) + W(r, h_j)]/2, zero beyond support max(h_i, h_j).
// The self term uses h_i (with h_i = h_j both choices give W(0, h_i)). Omega = 1: h does not
// follow rho. The sums are those of DensitySums (smoothing_length.hpp), so div v and curl v follow
// as for the other modes.

#include <cmath>
#include <cstdint>
#include <span>

#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/core/scheme.hpp>
#include <shockbench/solver/hydro/smoothing_length.hpp>
#include <shockbench/solver/neighbours/minimum_image.hpp>

namespace shockbench::solver {

template <typename K, int Dim, typename Separation>
DensitySums<Dim> pair_density_sums(const ParticleSet<Dim>& p, std::size_t i,
                                   std::span<const std::uint32_t> neighbours,
                                   const Separation& separation, PairKernel pair) {
  const double h_i = p.h[i];
  const Vec<Dim> x_i = p.x[i];
  const Vec<Dim> v_i = p.v[i];
  DensitySums<Dim> s;
  s.rho = p.m[i] * K::W(0.0, h_i);
  for (std::uint32_t j : neighbours) {
    const Vec<Dim> d = separation(x_i, p.x[j]);
    const double r2 = d.squaredNorm();
    const double h_j = p.h[j];
    const double reach = K::support * std::max(h_i, h_j);
    if (!(r2 < reach * reach)) continue;
    const double r = std::sqrt(r2);
    KernelSample w;
    if (pair == PairKernel::mean_h) {
      w = K::W_and_dWdr(r, 2.0 / (h_i + h_j));
    } else {
      const KernelSample a = K::W_and_dWdr(r, 1.0 / h_i);
      const KernelSample b = K::W_and_dWdr(r, 1.0 / h_j);
      w = {0.5 * (a.w + b.w), 0.5 * (a.dwdr + b.dwdr)};
    }
    const double m_j = p.m[j];
    s.rho += m_j * w.w;
    if (r > 0.0) {
      const Vec<Dim> x_hat = d / r;
      const Vec<Dim> dv = v_i - p.v[j];
      const double g = m_j * w.dwdr;
      s.div += g * dv.dot(x_hat);
      const auto c = cross_components<Dim>(dv, x_hat);
      for (int k = 0; k < curl_components<Dim>; ++k) s.curl[k] += g * c[k];
    }
  }
  return s;
}

}  // namespace shockbench::solver
