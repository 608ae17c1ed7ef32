- id: noh-3d-post-shock-density-25
  case: noh
  dim: 3
  resolution: 25
  metric: post_shock_density_error
  absolute: true
  quantity: metric
  max: 0.65
  reason: "the same coarseness: the shocked sphere is unresolved (post-shock density 26.2 of 64)"
  measured: 0.590141
  commit: e77b706

- id: noh-2d-density-L1-order-50-200
  case: noh
  dim: 2
  ladder: [50, 100, 200]
  quantity: order
  field: rho
  norm: L1
  weighting: particle
  min: 0.8
  label: slow
  reason: "first order over the whole 2D ladder"
  measured: 1.00
  commit: 8337b85

- id: noh-3d-post-shock-density-50
  case: noh
  dim: 3
  resolution: 50
  quantity: metric
  metric: post_shock_density_error
  absolute: true
  max: 0.35
  label: slow
  reason: "the same coarseness: the shocked sphere is unresolved"
  measured: 0.268
  commit: 8337b85

- id: sedov-2d-shock-radius-256
  case: sedov
  dim: 2
  resolution: 256
  quantity: metric
  metric: shock_radius_error
  absolute: true
  max: 0.02
  reason: "the finest 2D rung: within 2% of the exact radius"
  measured: 0.00584259
  commit: e77b706

- id: sedov-3d-shock-radius-64
  case: sedov
  dim: 3
  resolution: 64
  quantity: metric
  metric: shock_radius_error
  absolute: true
  max: 0.02
  reason: "the finest 3D rung: within 2% of the exact radius"
  measured: 0.000530245
  commit: e77b706

- id: sedov-2d-peak-density-256
  case: sedov
  dim: 2
  resolution: 256
  quantity: metric
  metric: peak_density
  min: 4.0
  reason: "the binned peak grows toward the exact 6 with resolution; a guard below the finest 2D rung's value"
  measured: 4.33398
  commit: e77b706

- id: sedov-3d-peak-density-64
  case: sedov
  dim: 3
  resolution: 64
  quantity: metric
  metric: peak_density
  min: 2.6
  reason: "the binned peak grows toward the exact 6 with resolution; a guard below the finest 3D rung's value"
  measured: 2.89458
  commit: e77b706

- id: sedov-2d-binned-density-L1-order
  case: sedov
  dim: 2
  ladder: [64, 128, 256]
  field: rho
  norm: L1
  weighting: bin
  profile: binned-r
  quantity: order
  min: 0.45
  reason: "below first order: the binned L1 stalls over the finest rungs while the peak still grows, the shell's error dominating; a guard"
  measured: 0.582071
  commit: e77b706

- id: sedov-3d-binned-density-L1-order
  case: sedov
  dim: 3
  ladder: [16, 32, 64]
  field: rho
  norm: L1
  weighting: bin
  profile: binned-r
  quantity: order
  min: 0.5
  reason: "pre-asymptotic at 16-64 particles per unit length"
  measured: 0.624241
  commit: e77b706

- id: noh-3d-density-L1-order-25-50
  case: noh
  dim: 3
  ladder: [25, 50]
  quantity: order
  field: rho
  norm: L1
  weighting: particle
  min: 0.4
  label: slow
  reason: "the 3D ladder: the shocked sphere is 5 and 10 particles across"
  measured: 0.50
  commit: 40ec5b6

- id: noh-2d-post-shock-density-200
  case: noh
  dim: 2
  resolution: 200
  quantity: metric
  metric: post_shock_density_error
  absolute: true
  max: 0.05
  label: slow
  reason: "within 5% of 16 outside 3h"
  measured: 0.0192
  commit: 3e4976c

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
  reason: "Regularized SPH on the 1D tube at 800 particles per unit length, held to the standard variant's bound"
  measured: 0.00335591
  commit: e77b706

- id: sod-1d-rsph-density-L1-order
  case: sod
  dim: 1
  variant: rsph
  ladder: [100, 200, 400, 800, 1600]
  quantity: order
  field: rho
  norm: L1
  min: 0.3
  reason: "Regularized SPH does NOT converge at first order on Sod: its L1 meets a floor that the regularization interval does not move (docs/design-notes.md); a guard against getting worse"
  measured: 0.396666
  commit: e77b706

- id: sod-1d-rsph-momentum-balance
  case: sod
  dim: 1
  variant: rsph
  resolution: 400
  quantity: conservation
  metric: momentum
  max: 1.0e-12
  reason: "P - P0 - wall impulse of the integrator, the remaps booked apart"
  measured: 1.15625e-16
  commit: e77b706

- id: sod-1d-rsph-mass
  case: sod
  dim: 1
  variant: rsph
  resolution: 400
  quantity: conservation
  metric: mass
  max: 1.0e-14
  reason: "the integrator never changes masses and the scatter's own drift is booked apart"
  measured: 0
  commit: e77b706

# The oblique wedge: M = 3, theta = 20 deg, beta_exact = 37.764 deg (NACA 1135 weak
# branch, reference::ObliqueShock), p2/p1 = 3.771, rho2/rho1 = 2.418. Measured 2026-12-21, with
# departures at the exits (outflow.hpp) and removals at once (the case file says why). Resolution
# 50 runs in ~10 s of one core (accuracy); the middle of the ladder, 100, in ~65 s (slow); 200 in
# ~8 minutes.
