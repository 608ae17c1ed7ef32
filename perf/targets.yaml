# Throughput targets of ShockBench, at one thread (perf record's default). The dashboard
# (`shockbench perf dashboard`) draws each "max" target as a line on its benchmark's plot and lists
# every target with met / missed for the newest record that has the benchmark.
#
# Keys of an entry (perf/include/shockbench/perf/targets.hpp):
#   label        what the dashboard shows
#   benchmark    the exact Google Benchmark run name
#   quantity     a user counter of that benchmark (time/pair, s_per_particle: seconds per item),
#                or cpu_time / real_time (ns per iteration); default cpu_time
#   scale        factor from the quantity to the unit shown (1e9: seconds -> ns); default 1
#   unit         the unit shown; default ns
#   max          the median, in unit, must be at most this
#   min_speedup  with baseline (another run name, same record, same quantity):
#                median(baseline) / median(benchmark) must be at least this
# A target whose benchmark is not in any record is listed as "no data yet".
targets:
  - label: kernel + gradient, 3D (cubic spline)
    benchmark: kernel_value_gradient/cubic/3D
    quantity: time/pair
    scale: 1.0e9
    unit: ns/pair
    max: 1.5

  # bench_neighbours: build + lists at N = 1e6 exactly (100^3, 1000^2; a perturbed lattice, h =
  # 1.2 dx, support 2h) in an open cube, from random memory order (order:1) and from the same
  # particles sorted by cell (order:2: how the solver keeps them, sorting at every rebuild). The
  # quantity is CPU time per iteration (one thread: robust against other jobs on the machine;
  # the benchmark's own counters follow wall time), scale 1e-6 turns ns per 1e6 particles into
  # ns/particle. The nanoflann baseline runs on the same input in the same record.
  - label: neighbour search, 3D, 1e6 particles, ~58 neighbours, random order
    benchmark: CellListBuildAndLists/3D/N:1000000/order:1/periodic:0/shape:0/real_time
    quantity: cpu_time
    scale: 1.0e-6
    unit: ns/particle
    max: 250
  - label: neighbour search, 3D, 1e6 particles, ~58 neighbours, sorted by cell
    benchmark: CellListBuildAndLists/3D/N:1000000/order:2/periodic:0/shape:0/real_time
    quantity: cpu_time
    scale: 1.0e-6
    unit: ns/particle
    max: 250
  - label: neighbour search, 2D, 1e6 particles, ~19 neighbours, random order
    benchmark: CellListBuildAndLists/2D/N:1000000/order:1/periodic:0/shape:0/real_time
    quantity: cpu_time
    scale: 1.0e-6
    unit: ns/particle
    max: 80
  - label: neighbour search, 2D, 1e6 particles, ~19 neighbours, sorted by cell
    benchmark: CellListBuildAndLists/2D/N:1000000/order:2/periodic:0/shape:0/real_time
    quantity: cpu_time
    scale: 1.0e-6
    unit: ns/particle
    max: 80
  - label: cell list against nanoflann's k-d tree, 3D, 1e6 particles, random order (same run)
    benchmark: CellListBuildAndLists/3D/N:1000000/order:1/periodic:0/shape:0/real_time
    baseline: KdTreeBuildAndLists/3D/N:1000000/order:1/periodic:0/shape:0/real_time
    quantity: cpu_time
    min_speedup: 8
  - label: cell list against nanoflann's k-d tree, 3D, 1e6 particles, sorted by cell (same run)
    benchmark: CellListBuildAndLists/3D/N:1000000/order:2/periodic:0/shape:0/real_time
    baseline: KdTreeBuildAndLists/3D/N:1000000/order:2/periodic:0/shape:0/real_time
    quantity: cpu_time
    min_speedup: 8
  - label: cell list against nanoflann's k-d tree, 2D, 1e6 particles, sorted by cell (same run)
    benchmark: CellListBuildAndLists/2D/N:1000000/order:2/periodic:0/shape:0/real_time
    baseline: KdTreeBuildAndLists/2D/N:1000000/order:2/periodic:0/shape:0/real_time
    quantity: cpu_time
    min_speedup: 8

  # bench_step: one Simulation<3>::step of the standard variant on the 3D Sedov lattice (55^3 =
  # 166375 particles, ~58 neighbours within 2h), process CPU time, one thread.
  - label: full step, 3D Sedov lattice (166375 particles, ~58 neighbours), standard
    benchmark: FullStep/sedov/3D/standard/process_time
    quantity: s_per_particle_step
    scale: 1.0e6
    unit: µs/particle-step
    max: 2.5
