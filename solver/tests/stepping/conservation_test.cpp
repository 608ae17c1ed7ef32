// The full density -> equation of state -> switches -> forces pipeline on periodic particle sets:
// total momentum and total energy rates vanish to round-off; a uniform state at rest stays at rest.

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "hydro/force_loops.hpp"
#include "support/hydro_fixtures.hpp"
#include <gtest/gtest.h>

#include <shockbench/solver/core/equation_of_state.hpp>
#include <shockbench/solver/hydro/forces.hpp>
#include <shockbench/solver/hydro/switches.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::solver {
namespace {

using namespace shockbench::solver::testing;

template <typename K, int Dim>
void run_pipeline(ParticleSet<Dim>& p, const Box<Dim>& box, const Scheme& s,
                  PairSweep sweep = PairSweep::automatic) {
  DensityWorkspace<Dim> density_work;
  density_until_complete<K, Dim>(p, p.size(), box, s, 1.25 * K::support, density_work);
  apply_equation_of_state(p, IdealGas{s.gamma}, 0, p.size());
  update_switches(p, p.size(), 0.0, s);
  const NeighbourList list = brute_force_neighbours(p, box, K::support);
  ForceWorkspace<Dim> force_work;
  force_work.sweep = sweep;
  force_loop<K, Dim>(p, p.size(), list, box, s, force_work);
}

struct Totals {
  double momentum_error = 0.0;  // |sum m a| / sum |m a|
  double energy_error = 0.0;    // |sum m (v.a + du/dt)| / sum m (|v.a| + |du/dt|)
};

template <int Dim>
Totals totals(const ParticleSet<Dim>& p) {
  Vec<Dim> momentum = Vec<Dim>::Zero();
  double momentum_scale = 0.0, energy = 0.0, energy_scale = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    momentum += p.m[i] * p.a[i];
    momentum_scale += p.m[i] * p.a[i].norm();
    const double kinetic = p.v[i].dot(p.a[i]);
    energy += p.m[i] * (kinetic + p.dudt[i]);
    energy_scale += p.m[i] * (std::abs(kinetic) + std::abs(p.dudt[i]));
  }
  return {momentum.norm() / momentum_scale, std::abs(energy) / energy_scale};
}

std::string label(const Scheme& s) {
  return std::string(to_string(s.smoothing)) + "/" + std::string(to_string(s.momentum)) + "/"
         + std::string(to_string(s.viscosity)) + "/" + std::string(to_string(s.viscosity_switch))
         + (s.conductivity ? "/conductivity" : "");
}

// A jittered periodic set (seed) with h varied by +-10% per particle, so the pair terms see
// h_i != h_j even at fixed h, and alpha spread over the scheme's range (seed h_seed).
template <int Dim>
ParticleSet<Dim> varied_particles(int n, const Scheme& s, unsigned seed, unsigned h_seed) {
  ParticleSet<Dim> p = jittered<Dim>(n, s.eta, 0.3, 0.2, 0.8, seed);
  std::mt19937_64 rng(h_seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.h[i] *= 0.9 + 0.2 * unit(rng);
    p.alpha[i] = s.alpha_min + (s.alpha_max - s.alpha_min) * unit(rng);
  }
  return p;
}

template <int Dim>
void check_conservation(int n) {
  using K = Kernel<CubicSpline, Dim>;
  const Box<Dim> box = unit_box<Dim>(true);
  for (auto smoothing : {SmoothingMode::adaptive, SmoothingMode::fixed}) {
    for (auto momentum : {MomentumForm::grad_h, MomentumForm::monaghan92}) {
      for (auto viscosity : {ViscosityForm::alpha_beta, ViscosityForm::signal_velocity}) {
        for (auto type :
             {ViscositySwitch::none, ViscositySwitch::balsara, ViscositySwitch::morris_monaghan}) {
          for (bool conductivity : {false, true}) {
            Scheme s;
            s.smoothing = smoothing;
            s.momentum = momentum;
            s.viscosity = viscosity;
            s.viscosity_switch = type;
            s.conductivity = conductivity;
            const ParticleSet<Dim> p = varied_particles<Dim>(n, s, 1000 + Dim, 7);
            for (PairSweep sweep : {PairSweep::gather, PairSweep::symmetric}) {
              ParticleSet<Dim> q = p;
              run_pipeline<K, Dim>(q, box, s, sweep);
              const Totals t = totals(q);
              const std::string name = std::to_string(Dim) + "D " + label(s)
                                       + (sweep == PairSweep::gather ? " gather" : " symmetric");
              // Each pair is summed once from each side (or once for both); the sums carry
              // ~N_ngb ulps.
              ASSERT_LE(t.momentum_error, 1e-14) << name;
              ASSERT_LE(t.energy_error, 1e-13) << name;
            }
          }
        }
      }
    }
  }
}

TEST(Conservation, MomentumAndEnergyRatesVanishToRoundOff1D) {
  check_conservation<1>(40);
}
TEST(Conservation, MomentumAndEnergyRatesVanishToRoundOff2D) {
  check_conservation<2>(12);
}
TEST(Conservation, MomentumAndEnergyRatesVanishToRoundOff3D) {
  check_conservation<3>(7);
}

template <int Dim>
void check_rest(int n, SmoothingMode smoothing) {
  using K = Kernel<CubicSpline, Dim>;
  Scheme s;
  s.smoothing = smoothing;
  s.conductivity = true;
  ParticleSet<Dim> p = lattice<Dim>(n, 1.3, s.eta, 2.0);
  run_pipeline<K, Dim>(p, unit_box<Dim>(true), s);
  // Pressure acceleration scale P/(rho h); lattice symmetry cancels it to round-off.
  const double scale = p.p[0] / (p.rho[0] * p.h[0]);
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_LE(p.a[i].norm(), 1e-12 * scale) << Dim << "D particle " << i;
    ASSERT_LE(std::abs(p.dudt[i]), 1e-12 * scale) << Dim << "D particle " << i;
  }
}

TEST(Conservation, UniformStateAtRestStaysAtRest) {
  for (auto mode : {SmoothingMode::adaptive, SmoothingMode::fixed}) {
    check_rest<1>(32, mode);
    check_rest<2>(12, mode);
    check_rest<3>(7, mode);
  }
}

TEST(Forces, GhostsActAsNeighboursOnlyAndDispatchMatchesTemplatedLoopForEveryKernel) {
  for (const KernelType type : all_kernel_types) {
    with_kernel<2>(type, [&]<typename K>() {
      Scheme s;
      s.kernel = type;
      s.eta = default_eta_of(type);
      s.viscosity_switch = ViscositySwitch::balsara;
      s.conductivity = true;
      ParticleSet<2> p = jittered<2>(10, s.eta, 0.3, 0.2, 0.8, 5);
      const Box<2> box = unit_box<2>(true);
      run_pipeline<K, 2>(p, box, s);
      const ParticleSet<2> full = p;
      const NeighbourList list = brute_force_neighbours(p, box, K::support);
      const std::size_t n_active = p.size() / 3;
      for (std::size_t i = 0; i < p.size(); ++i) p.dudt[i] = -99.0;
      ForceWorkspace<2> work;
      compute_forces(p, n_active, list, box, s, work);
      EXPECT_EQ(work.v_sig.size(), n_active);
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (i < n_active) {
          // Library (dispatch) and test builds may contract to FMA differently: round-off only.
          EXPECT_LE((p.a[i] - full.a[i]).norm(), 1e-13 * full.a[i].norm())
              << to_string(type) << " particle " << i;
          EXPECT_LE(std::abs(p.dudt[i] - full.dudt[i]), 1e-13 * std::abs(full.dudt[i]))
              << to_string(type) << " particle " << i;
        } else {
          EXPECT_EQ(p.dudt[i], -99.0) << to_string(type) << ": ghost " << i << " written";
        }
      }
      return 0;
    });
  }
}

// The symmetric sweep (each pair once, both sides) against the gather (each pair from each
// side), for every pair formulation, in 2D and 3D, with a third of the set as ghosts (neighbours
// only, never written): the same accelerations and heating rates to round-off, and the same
// signal speeds bit for bit (c_i + c_j - beta min(w, 0) is symmetric and exact).
template <int Dim>
void check_sweeps_agree(int n) {
  using K = Kernel<CubicSpline, Dim>;
  const Box<Dim> box = unit_box<Dim>(true);
  std::size_t cases = 0;
  for (auto kernel : {PairKernel::own, PairKernel::kernel_average, PairKernel::mean_h}) {
    for (auto momentum : {MomentumForm::grad_h, MomentumForm::monaghan92}) {
      for (auto viscosity : {ViscosityForm::alpha_beta, ViscosityForm::signal_velocity}) {
        for (bool conductivity : {false, true}) {
          Scheme s;
          s.pair_kernel = kernel;
          s.smoothing =
              kernel == PairKernel::own ? SmoothingMode::adaptive : SmoothingMode::stepwise;
          s.momentum = momentum;
          s.viscosity = viscosity;
          s.viscosity_switch = ViscositySwitch::morris_monaghan;
          s.conductivity = conductivity;
          ParticleSet<Dim> p = varied_particles<Dim>(n, s, 2000 + Dim, 9);
          run_pipeline<K, Dim>(p, box, s, PairSweep::gather);
          const NeighbourList list = brute_force_neighbours(p, box, K::support);
          const std::size_t n_active = 2 * p.size() / 3;
          ParticleSet<Dim> g = p, y = p;
          for (std::size_t i = n_active; i < p.size(); ++i) g.dudt[i] = y.dudt[i] = -99.0;
          ForceWorkspace<Dim> wg, wy;
          wg.sweep = PairSweep::gather;
          wy.sweep = PairSweep::symmetric;
          force_loop<K, Dim>(g, n_active, list, box, s, wg);
          force_loop<K, Dim>(y, n_active, list, box, s, wy);
          double a_scale = 0.0, du_scale = 0.0;
          for (std::size_t i = 0; i < n_active; ++i) {
            a_scale = std::max(a_scale, g.a[i].norm());
            du_scale = std::max(du_scale, std::abs(g.dudt[i]));
          }
          const std::string name =
              std::to_string(Dim) + "D " + label(s) + " pair kernel " + std::to_string(int(kernel));
          for (std::size_t i = 0; i < p.size(); ++i) {
            if (i < n_active) {
              ASSERT_LE((y.a[i] - g.a[i]).norm(), 1e-13 * a_scale) << name << " particle " << i;
              ASSERT_LE(std::abs(y.dudt[i] - g.dudt[i]), 1e-13 * du_scale)
                  << name << " particle " << i;
              ASSERT_EQ(wy.v_sig[i], wg.v_sig[i]) << name << " particle " << i;
            } else {
              ASSERT_EQ(y.dudt[i], -99.0) << name << ": ghost " << i << " must not be written";
            }
          }
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(cases, 24u);
}

// Rows longer than PairBuffer::kChunk are taken in chunks. A list with a wide skin (every
// particle of the box a candidate), each row shuffled so that interacting pairs fall on both
// sides of a chunk boundary, must give the forces of the tight list: the same pairs, summed in
// another order and in two parts (round-off), for both sweeps.
TEST(Forces, ListsLongerThanAChunkGiveTheForcesOfTheTightList) {
  using K = Kernel<CubicSpline, 2>;
  const Box<2> box = unit_box<2>(true);
  Scheme s;
  s.viscosity_switch = ViscositySwitch::morris_monaghan;
  s.conductivity = true;
  ParticleSet<2> p = varied_particles<2>(20, s, 3000, 11);
  run_pipeline<K, 2>(p, box, s, PairSweep::gather);
  const NeighbourList tight = brute_force_neighbours(p, box, K::support);
  NeighbourList wide = brute_force_neighbours(p, box, 8.5 * K::support);
  std::mt19937_64 rng(5);
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::shuffle(wide.index.begin() + static_cast<std::ptrdiff_t>(wide.offset[i]),
                 wide.index.begin() + static_cast<std::ptrdiff_t>(wide.offset[i + 1]), rng);
  }
  std::size_t longest = 0;
  for (std::size_t i = 0; i < p.size(); ++i) longest = std::max(longest, wide.of(i).size());
  ASSERT_GT(longest, PairBuffer<2>::kChunk);
  ASSERT_LT(longest, 2 * PairBuffer<2>::kChunk);
  for (PairSweep sweep : {PairSweep::gather, PairSweep::symmetric}) {
    ParticleSet<2> a = p, b = p;
    ForceWorkspace<2> wa, wb;
    wa.sweep = wb.sweep = sweep;
    force_loop<K, 2>(a, p.size(), tight, box, s, wa);
    force_loop<K, 2>(b, p.size(), wide, box, s, wb);
    double a_scale = 0.0, du_scale = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      a_scale = std::max(a_scale, a.a[i].norm());
      du_scale = std::max(du_scale, std::abs(a.dudt[i]));
    }
    const char* name = sweep == PairSweep::gather ? "gather" : "symmetric";
    for (std::size_t i = 0; i < p.size(); ++i) {
      ASSERT_LE((b.a[i] - a.a[i]).norm(), 1e-13 * a_scale) << name << " particle " << i;
      ASSERT_LE(std::abs(b.dudt[i] - a.dudt[i]), 1e-13 * du_scale) << name << " particle " << i;
      ASSERT_EQ(wb.v_sig[i], wa.v_sig[i]) << name << " particle " << i;
    }
  }
}

TEST(Forces, SymmetricSweepAgreesWithTheGather2D) {
  check_sweeps_agree<2>(12);
}
TEST(Forces, SymmetricSweepAgreesWithTheGather3D) {
  check_sweeps_agree<3>(7);
}

}  // namespace
}  // namespace shockbench::solver
