// Neighbour search: the cell list (solver::CellList) against nanoflann's k-d tree radius search
// and the O(N^2) oracle, on a perturbed lattice (h = 1.2 dx, support 2h: about 18 neighbours in
// 2D, 56 in 3D) in lattice, random, and random-then-sorted-by-cell memory order, periodic or open,
// in a cube or a thin slab. Build, lists and both are timed apart. Every benchmark checks its
// pair count against the fixture's reference (nanoflann for open boxes) and its mean neighbours.
//
// Every benchmark runs its operation once before timing: the first call allocates and page-faults
// the buffers (hundreds of MB at N = 1e6), which every later rebuild reuses.
//
// Arguments: N (about; the lattice is rounded), order (0 lattice, 1 random, 2 random then sorted
// by cell), periodic (0/1), shape (0 cube, 1 slab of 8 layers). Threads: OMP_NUM_THREADS.
// Report medians: --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <map>
#include <memory>
#include <tuple>

#include "kd_tree_search.hpp"
#include "neighbour_fixtures.hpp"
#include <benchmark/benchmark.h>
#include <omp.h>

#include <shockbench/solver/neighbours/brute_force_search.hpp>
#include <shockbench/solver/neighbours/cell_list.hpp>

namespace shockbench::perf {
namespace {

using solver::CellList;
using solver::NeighbourList;

template <int Dim>
const Fixture<Dim>& fixture(const benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto order = static_cast<Order>(state.range(1));
  const bool periodic = state.range(2) != 0;
  const auto shape = static_cast<Shape>(state.range(3));
  static std::map<std::tuple<std::size_t, int, bool, int>, std::unique_ptr<Fixture<Dim>>> cache;
  auto& slot = cache[{n, int(order), periodic, int(shape)}];
  if (slot) return *slot;
  auto f = std::make_unique<Fixture<Dim>>(
      make_lattice<Dim>(n, order == Order::sorted ? Order::random : order, periodic, shape));
  if (order == Order::sorted) {
    CellList<Dim> cells(kSupport);
    cells.build(f->particles, f->box);
    permute_xh(f->particles, cells.sort_order());
  }
  NeighbourList list;
  if (!periodic) {
    KdTreeSearch<Dim> tree;
    tree.build(f->particles.x);
    tree.neighbours(kSupport * kHOverDx * f->dx, list);
  } else if (f->particles.size() <= 20000) {
    list = solver::brute_force_neighbours(f->particles, f->box, kSupport);
  } else {  // no independent periodic search at this size: the runs must agree with each other
    CellList<Dim> cells(kSupport);
    cells.build(f->particles, f->box);
    cells.neighbours(list);
  }
  f->reference_pairs = list.pairs();
  slot = std::move(f);
  return *slot;
}

void set_threads(benchmark::State& state) {
  state.counters["threads"] = omp_get_max_threads();
}

template <int Dim>
void CellListBuild(benchmark::State& state) {
  const Fixture<Dim>& f = fixture<Dim>(state);
  CellList<Dim> cells(kSupport);
  cells.build(f.particles, f.box);  // warm-up: first-build allocations are not timed
  for (auto _ : state) {
    cells.build(f.particles, f.box);
    benchmark::ClobberMemory();
  }
  NeighbourList list;
  cells.neighbours(list);
  if (!check_pairs(state, f, list.pairs())) return;
  set_rates(state, f.particles.size(), list.pairs());
  set_threads(state);
}

template <int Dim>
void CellListLists(benchmark::State& state) {
  const Fixture<Dim>& f = fixture<Dim>(state);
  CellList<Dim> cells(kSupport);
  cells.build(f.particles, f.box);
  NeighbourList list;
  cells.neighbours(list);  // warm-up: the first call allocates (and page-faults) the lists
  for (auto _ : state) {
    cells.neighbours(list);
    benchmark::DoNotOptimize(list.index.data());
    benchmark::ClobberMemory();
  }
  if (!check_pairs(state, f, list.pairs())) return;
  set_rates(state, f.particles.size(), list.pairs());
  set_threads(state);
}

template <int Dim>
void CellListBuildAndLists(benchmark::State& state) {
  const Fixture<Dim>& f = fixture<Dim>(state);
  CellList<Dim> cells(kSupport);
  NeighbourList list;
  cells.build(f.particles, f.box);  // warm-up: buffers are reused by every rebuild after this
  cells.neighbours(list);
  for (auto _ : state) {
    cells.build(f.particles, f.box);
    cells.neighbours(list);
    benchmark::DoNotOptimize(list.index.data());
    benchmark::ClobberMemory();
  }
  if (!check_pairs(state, f, list.pairs())) return;
  set_rates(state, f.particles.size(), list.pairs());
  set_threads(state);
}

// The whole rebuild from random memory order with a full particle set: build, sort every field by
// cell (ParticleSet::permute), lists.
template <int Dim>
void CellListSortAndLists(benchmark::State& state) {
  const Fixture<Dim>& f = fixture<Dim>(state);
  solver::ParticleSet<Dim> random;
  random.resize(f.particles.size());
  random.x = f.particles.x;
  random.h = f.particles.h;
  CellList<Dim> cells(kSupport);
  NeighbourList list;
  {  // warm-up
    solver::ParticleSet<Dim> p = random;
    cells.build(p, f.box);
    cells.sort_by_cell(p);
    cells.neighbours(list);
  }
  for (auto _ : state) {
    state.PauseTiming();
    solver::ParticleSet<Dim> p = random;
    state.ResumeTiming();
    cells.build(p, f.box);
    cells.sort_by_cell(p);
    cells.neighbours(list);
    benchmark::DoNotOptimize(list.index.data());
    benchmark::ClobberMemory();
  }
  if (!check_pairs(state, f, list.pairs())) return;
  set_rates(state, f.particles.size(), list.pairs());
  set_threads(state);
}

template <int Dim>
void KdTreeBuild(benchmark::State& state) {
  const Fixture<Dim>& f = fixture<Dim>(state);
  KdTreeSearch<Dim> tree;
  for (auto _ : state) {
    tree.build(f.particles.x);
    benchmark::ClobberMemory();
  }
  NeighbourList list;
  tree.neighbours(kSupport * kHOverDx * f.dx, list);
  if (!check_pairs(state, f, list.pairs())) return;
  set_rates(state, f.particles.size(), list.pairs());
  set_threads(state);
}

template <int Dim>
void KdTreeLists(benchmark::State& state) {
  const Fixture<Dim>& f = fixture<Dim>(state);
  KdTreeSearch<Dim> tree;
  tree.build(f.particles.x);
  NeighbourList list;
  tree.neighbours(kSupport * kHOverDx * f.dx, list);  // warm-up, as for the cell list
  for (auto _ : state) {
    tree.neighbours(kSupport * kHOverDx * f.dx, list);
    benchmark::DoNotOptimize(list.index.data());
    benchmark::ClobberMemory();
  }
  if (!check_pairs(state, f, list.pairs())) return;
  set_rates(state, f.particles.size(), list.pairs());
  set_threads(state);
}

template <int Dim>
void KdTreeBuildAndLists(benchmark::State& state) {
  const Fixture<Dim>& f = fixture<Dim>(state);
  KdTreeSearch<Dim> tree;
  NeighbourList list;
  tree.build(f.particles.x);  // warm-up, as for the cell list
  tree.neighbours(kSupport * kHOverDx * f.dx, list);
  for (auto _ : state) {
    tree.build(f.particles.x);
    tree.neighbours(kSupport * kHOverDx * f.dx, list);
    benchmark::DoNotOptimize(list.index.data());
    benchmark::ClobberMemory();
  }
  if (!check_pairs(state, f, list.pairs())) return;
  set_rates(state, f.particles.size(), list.pairs());
  set_threads(state);
}

template <int Dim>
void BruteForce(benchmark::State& state) {
  const Fixture<Dim>& f = fixture<Dim>(state);
  NeighbourList list;
  for (auto _ : state) {
    list = solver::brute_force_neighbours(f.particles, f.box, kSupport);
    benchmark::DoNotOptimize(list.index.data());
  }
  if (!check_pairs(state, f, list.pairs())) return;
  set_rates(state, f.particles.size(), list.pairs());
}

const std::vector<std::int64_t> kSizes{10000, 100000, 1000000};
const std::vector<std::int64_t> kOrders{0, 1, 2};
const std::vector<std::string> kArgNames{"N", "order", "periodic", "shape"};

template <int Dim>
void register_dim(const std::string& dim) {
  const auto reg = [&](const std::string& name, void (*fn)(benchmark::State&),
                       const std::vector<std::vector<std::int64_t>>& args) {
    benchmark::RegisterBenchmark((name + "/" + dim).c_str(), fn)
        ->ArgsProduct(args)
        ->ArgNames(kArgNames)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  };
  const std::vector<std::vector<std::int64_t>> cell_args{kSizes, kOrders, {0, 1}, {0}};
  const std::vector<std::vector<std::int64_t>> open_args{kSizes, kOrders, {0}, {0}};
  reg("CellListBuild", CellListBuild<Dim>, cell_args);
  reg("CellListLists", CellListLists<Dim>, cell_args);
  reg("CellListBuildAndLists", CellListBuildAndLists<Dim>, cell_args);
  reg("CellListSortAndLists", CellListSortAndLists<Dim>, {{100000, 1000000}, {1}, {1}, {0}});
  reg("KdTreeBuild", KdTreeBuild<Dim>, open_args);
  reg("KdTreeLists", KdTreeLists<Dim>, open_args);
  reg("KdTreeBuildAndLists", KdTreeBuildAndLists<Dim>, open_args);
  reg("BruteForce", BruteForce<Dim>, {{1000, 10000}, {0}, {0, 1}, {0}});
  if (Dim == 3) {  // quasi-2D slab, 8 layers across z
    const std::vector<std::vector<std::int64_t>> slab{kSizes, {0, 2}, {0, 1}, {1}};
    reg("CellListBuildAndLists", CellListBuildAndLists<Dim>, slab);
    reg("KdTreeBuildAndLists", KdTreeBuildAndLists<Dim>, {kSizes, {0, 2}, {0}, {1}});
  }
}

const bool registered = [] {
  register_dim<2>("2D");
  register_dim<3>("3D");
  return true;
}();

}  // namespace
}  // namespace shockbench::perf
