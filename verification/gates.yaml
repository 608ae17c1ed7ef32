# Accuracy gates: physical bounds against the exact solutions, one ctest test each (label
# accuracy). Each gives the value measured when it was set and the margin. Bounds follow the
# physics where it speaks: discontinuous solutions converge at first order, so an order gate on
# the L1 norm of Sod's density is >= 0.8.
# Measured 2026-12-14, commit of issue 3, on the 2-core CI machine kind.

- id: sod-1d-density-L1-order
  case: sod
  dim: 1
  ladder: [100, 200, 400, 800, 1600]
  quantity: order
  field: rho
  norm: L1
  weighting: particle
  min: 0.8
  reason: "first order for a discontinuous solution; measured 0.827 over 100-1600, margin 0.027"

- id: sod-1d-density-L1-order-volume
  case: sod
  dim: 1
  ladder: [100, 200, 400, 800, 1600]
  quantity: order
  field: rho
  norm: L1
  weighting: volume
  min: 0.8
  reason: "the same with m/rho weighting; measured 0.827, margin 0.027"

- id: sod-1d-pressure-L1-order
  case: sod
  dim: 1
  ladder: [100, 200, 400, 800, 1600]
  quantity: order
  field: p
  norm: L1
  min: 0.8
  reason: "first order; measured 0.865, margin 0.065"

- id: sod-1d-velocity-L1-order
  case: sod
  dim: 1
  ladder: [100, 200, 400, 800, 1600]
  quantity: order
  field: u
  norm: L1
  min: 0.8
  reason: "first order; measured 0.927, margin 0.13"

- id: sod-1d-density-L1-800
  case: sod
  dim: 1
  resolution: 800
  quantity: norm
  field: rho
  norm: L1
  max: 5.0e-3
  reason: "measured 4.16e-3 at 800 particles per unit length, margin 20%"

- id: sod-1d-momentum-balance
  case: sod
  dim: 1
  resolution: 400
  quantity: conservation
  metric: momentum
  max: 1.0e-12
  reason: "P - P0 - wall impulse is round-off; measured ~2e-16"

- id: sod-1d-energy
  case: sod
  dim: 1
  resolution: 400
  quantity: conservation
  metric: energy
  max: 1.0e-3
  reason: "global time steps: energy to the integrator's error; measured ~2e-6"

- id: sod-1d-mass
  case: sod
  dim: 1
  resolution: 400
  quantity: conservation
  metric: mass
  max: 0.0
  reason: "particle masses never change: mass is exact"

# Regularized SPH (variant rsph: one level, M4' scatter every 5 steps). Measured 2026-12-14 on
# the 2-core machine; the ladder costs ~4 s of one core.
- id: sod-1d-rsph-density-L1-800
  case: sod
  dim: 1
  variant: rsph
  resolution: 800
  quantity: norm
  field: rho
  norm: L1
  max: 4.2e-3
  reason: "measured 3.47e-3 at 800 (standard: 4.16e-3), margin 20%"

- id: sod-1d-rsph-density-L1-order
  case: sod
  dim: 1
  variant: rsph
  ladder: [100, 200, 400, 800, 1600]
  quantity: order
  field: rho
  norm: L1
  min: 0.3
  reason: "NOT first order: measured 0.386 over 100-1600 (pair rates 0.73, 0.46, 0.22, 0.18; a floor near 3e-3 that N_reg 1-20 does not move); a guard against getting worse, margin 0.086"

- id: sod-1d-rsph-momentum-balance
  case: sod
  dim: 1
  variant: rsph
  resolution: 400
  quantity: conservation
  metric: momentum
  max: 1.0e-12
  reason: "P - P0 - wall impulse of the integrator, the remaps booked apart; measured 1.8e-16"

- id: sod-1d-rsph-mass
  case: sod
  dim: 1
  variant: rsph
  resolution: 400
  quantity: conservation
  metric: mass
  max: 1.0e-14
  reason: "the integrator never changes masses and the scatter's own drift (2e-16) is booked apart; measured 0"
