# The example's bounds on its Sod snapshot, in the format of ShockBench's verification/gates.yaml,
# judged by the installed `shockbench judge` (the test sod.judge_gates). The snapshot is the exact
# solution written as 400 particles on [-0.5, 0.5], so the norms bound rounding alone.

- id: example-sod-density-L1
  case: sod
  dim: 1
  resolution: 400
  quantity: norm
  field: rho
  norm: L1
  max: 1.0e-12
  reason: "the exact density written as binary64: nothing but rounding may differ"
  measured: 0

- id: example-sod-pressure-Linf
  case: sod
  dim: 1
  resolution: 400
  quantity: norm
  field: p
  norm: Linf
  max: 1.0e-14
  reason: "the pressure went through the equation of state: a few roundings of values up to 1"
  measured: 2.2204e-16

- id: example-sod-shock-position
  case: sod
  dim: 1
  resolution: 400
  quantity: metric
  metric: shock_position_error
  absolute: true
  max: 4.0e-3
  reason: "the shock is found between two particles: half a spacing (1.25e-3) of the 0.35 it travelled"
  measured: 1.23033e-3
