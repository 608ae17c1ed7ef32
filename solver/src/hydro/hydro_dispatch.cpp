// Run-time kernel dispatch of the density and force passes, instantiated once here for every
// kernel and dimension so that callers pay neither the compile time nor a per-pair branch.

#include "hydro/force_loops.hpp"

#include <shockbench/solver/core/kernel_type.hpp>
#include <shockbench/solver/hydro/density.hpp>
#include <shockbench/solver/hydro/forces.hpp>

namespace shockbench::solver {

template <int Dim>
DensityReport compute_density(ParticleSet<Dim>& particles, std::size_t n_active,
                              const NeighbourList& list, std::span<const double> reach,
                              const Box<Dim>& box, const Scheme& scheme,
                              DensityWorkspace<Dim>& work, const DensityOptions& options) {
  scheme.validate();
  return with_kernel<Dim>(scheme.kernel, [&]<typename K>() {
    return density_loop<K, Dim>(particles, n_active, list, reach, box, scheme, work, options);
  });
}

// The pair buffers are complete only here, so the workspace's special members live here too.
template <int Dim>
ForceWorkspace<Dim>::ForceWorkspace() = default;
template <int Dim>
ForceWorkspace<Dim>::ForceWorkspace(const ForceWorkspace& other)
    : source(other.source),
      v_sig(other.v_sig),
      pairs(other.pairs ? std::make_unique<PairBuffers<Dim>>(*other.pairs) : nullptr),
      sweep(other.sweep),
      clocks(other.clocks),
      marked(other.marked),
      pair_kicks(other.pair_kicks),
      revising(other.revising),
      passive(other.passive),
      close_v(other.close_v),
      open_v(other.open_v),
      close_u(other.close_u),
      open_u(other.open_u),
      own_step_a(other.own_step_a),
      own_step_dudt(other.own_step_dudt) {}
template <int Dim>
ForceWorkspace<Dim>::ForceWorkspace(ForceWorkspace&& other) noexcept = default;
template <int Dim>
ForceWorkspace<Dim>& ForceWorkspace<Dim>::operator=(const ForceWorkspace& other) {
  if (this != &other) *this = ForceWorkspace(other);
  return *this;
}
template <int Dim>
ForceWorkspace<Dim>& ForceWorkspace<Dim>::operator=(ForceWorkspace&& other) noexcept = default;
template <int Dim>
ForceWorkspace<Dim>::~ForceWorkspace() = default;

template <int Dim>
void compute_forces(ParticleSet<Dim>& particles, std::size_t n_active, const NeighbourList& list,
                    const Box<Dim>& box, const Scheme& scheme, ForceWorkspace<Dim>& work,
                    std::span<const std::uint32_t> only) {
  scheme.validate();
  with_kernel<Dim>(scheme.kernel, [&]<typename K>() {
    force_loop<K, Dim>(particles, n_active, list, box, scheme, work, only);
  });
}

template <int Dim>
void revise_pair_kicks(ParticleSet<Dim>& particles, std::size_t n_active, const NeighbourList& list,
                       const Box<Dim>& box, const Scheme& scheme, ForceWorkspace<Dim>& work,
                       std::span<const std::uint32_t> rows) {
  with_kernel<Dim>(scheme.kernel, [&]<typename K>() {
    revision_loop<K, Dim>(particles, n_active, list, box, scheme, work, rows);
  });
}

#define SHOCKBENCH_INSTANTIATE(D)                                                                  \
  template DensityReport compute_density<D>(ParticleSet<D>&, std::size_t, const NeighbourList&,    \
                                            std::span<const double>, const Box<D>&, const Scheme&, \
                                            DensityWorkspace<D>&, const DensityOptions&);          \
  template void compute_forces<D>(ParticleSet<D>&, std::size_t, const NeighbourList&,              \
                                  const Box<D>&, const Scheme&, ForceWorkspace<D>&,                \
                                  std::span<const std::uint32_t>);                                 \
  template void revise_pair_kicks<D>(ParticleSet<D>&, std::size_t, const NeighbourList&,           \
                                     const Box<D>&, const Scheme&, ForceWorkspace<D>&,             \
                                     std::span<const std::uint32_t>);                              \
  template struct ForceWorkspace<D>;
SHOCKBENCH_INSTANTIATE(1)
SHOCKBENCH_INSTANTIATE(2)
SHOCKBENCH_INSTANTIATE(3)
#undef SHOCKBENCH_INSTANTIATE

}  // namespace shockbench::solver
