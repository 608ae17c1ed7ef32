# Accuracy gates: physical bounds against the exact solutions, one ctest test each (label
# accuracy, or slow). Bounds follow the physics where it speaks: discontinuous solutions converge
# at first order, so an order gate on the L1 norm of Sod's density is >= 0.8. Each gate says why
# in `reason`, and gives the value it measured (`measured`, the gate's own quantity) and the
# commit it was measured on (`commit`); a unit test checks that every measured value passes its
# own bound. Keys: docs/extending.md.

- id: sod-1d-density-L1-order
  case: sod
  dim: 1
  ladder: [100, 200, 400, 800, 1600]
  quantity: order
  field: rho
  norm: L1
  weighting: particle
  min: 0.8
  reason: "first order for a discontinuous solution"
  measured: 0.85282
  commit: e77b706

- id: sod-1d-density-L1-order-volume
  case: sod
  dim: 1
  ladder: [100, 200, 400, 800, 1600]
  quantity: order
  field: rho
  norm: L1
  weighting: volume
  min: 0.8
  reason: "the same with m/rho weighting"
  measured: 0.842152
  commit: e77b706

- id: sod-1d-pressure-L1-order
  case: sod
  dim: 1
  ladder: [100, 200, 400, 800, 1600]
  quantity: order
  field: p
  norm: L1
  min: 0.8
  reason: "first order"
  measured: 0.89057
  commit: e77b706

- id: sod-1d-velocity-L1-order
  case: sod
  dim: 1
  ladder: [100, 200, 400, 800, 1600]
  quantity: order
  field: u
  norm: L1
  min: 0.8
  reason: "first order"
  measured: 0.926642
  commit: e77b706

- id: sod-1d-density-L1-800
  case: sod
  dim: 1
  resolution: 800
  quantity: norm
  field: rho
  norm: L1
  max: 5.0e-3
  reason: "the 1D tube at 800 particles per unit length, with a quarter of the bound as margin"
  measured: 0.00400959
  commit: e77b706

- id: sod-1d-momentum-balance
  case: sod
  dim: 1
  resolution: 400
  quantity: conservation
  metric: momentum
  max: 1.0e-12
  reason: "P - P0 - wall impulse is round-off"
  measured: 1.78846e-16
  commit: e77b706

- id: sod-1d-energy
  case: sod
  dim: 1
  resolution: 400
  quantity: conservation
  metric: energy
  max: 1.0e-3
  reason: "global time steps: energy to the integrator's error"
  measured: 4.28421e-06
  commit: e77b706

- id: sod-1d-mass
  case: sod
  dim: 1
  resolution: 400
  quantity: conservation
  metric: mass
  max: 0.0
  reason: "particle masses never change: mass is exact"
  measured: 0
  commit: e77b706

- id: sod-1d-star-density-800
  case: sod
  dim: 1
  resolution: 800
  quantity: metric
  metric: star_density_error
  absolute: true
  max: 0.01
  reason: "the plateau between the rarefaction and the contact (its middle half) within 1% of the exact star density 0.4263; a self-similar wrong state (the cubic lattice's +19% in 3D) cannot pass"
  measured: 0.00182479
  commit: e77b706

- id: sod-1d-star-pressure-800
  case: sod
  dim: 1
  resolution: 800
  quantity: metric
  metric: star_pressure_error
  absolute: true
  max: 0.01
  reason: "the plateau between the rarefaction and the contact (its middle half) within 1% of the exact star pressure 0.3031; a self-similar wrong state (the cubic lattice's +19% in 3D) cannot pass"
  measured: 0.00263849
  commit: e77b706

- id: sod-1d-star-velocity-800
  case: sod
  dim: 1
  resolution: 800
  quantity: metric
  metric: star_velocity_error
  absolute: true
  max: 0.01
  reason: "the plateau between the rarefaction and the contact (its middle half) within 1% of the exact star velocity 0.9275; a self-similar wrong state (the cubic lattice's +19% in 3D) cannot pass"
  measured: 0.00196668
  commit: e77b706

- id: sod-1d-shock-position-800
  case: sod
  dim: 1
  resolution: 800
  quantity: metric
  metric: shock_position_error
  absolute: true
  max: 0.015
  reason: "the right shock where the density falls through the mean of its sides, within 1.5% of the distance it has travelled; a shock 2% late fails"
  measured: 0.0063101
  commit: e77b706

- id: sod-2d-density-L1-400
  case: sod
  dim: 2
  resolution: 400
  quantity: norm
  field: rho
  norm: L1
  max: 6.5e-3
  reason: "the finest 2D quick rung on the close-packed lattice"
  measured: 0.00526422
  commit: e77b706

- id: sod-2d-density-L1-order
  case: sod
  dim: 2
  ladder: [100, 200, 400, 800]
  quantity: order
  field: rho
  norm: L1
  weighting: particle
  min: 0.45
  reason: "the cubic spline at eta = 1.2 on any 2D lattice keeps a self-similar error in the rarefaction (docs/method.md), so below first order; a lattice the kernel does not resolve under stretching (the simple cubic one) fails"
  measured: 0.574806
  commit: e77b706

- id: sod-2d-star-density-400
  case: sod
  dim: 2
  resolution: 400
  quantity: metric
  metric: star_density_error
  absolute: true
  max: 0.01
  reason: "the plateau between the rarefaction and the contact (its middle half) within 1% of the exact star density 0.4263; a self-similar wrong state (the cubic lattice's +19% in 3D) cannot pass"
  measured: 0.00153516
  commit: e77b706

- id: sod-2d-star-pressure-400
  case: sod
  dim: 2
  resolution: 400
  quantity: metric
  metric: star_pressure_error
  absolute: true
  max: 0.01
  reason: "the plateau between the rarefaction and the contact (its middle half) within 1% of the exact star pressure 0.3031; a self-similar wrong state (the cubic lattice's +19% in 3D) cannot pass"
  measured: 0.0025389
  commit: e77b706

- id: sod-2d-star-velocity-400
  case: sod
  dim: 2
  resolution: 400
  quantity: metric
  metric: star_velocity_error
  absolute: true
  max: 0.01
  reason: "the plateau between the rarefaction and the contact (its middle half) within 1% of the exact star velocity 0.9275; a self-similar wrong state (the cubic lattice's +19% in 3D) cannot pass"
  measured: 0.000743943
  commit: e77b706

- id: sod-2d-shock-position-400
  case: sod
  dim: 2
  resolution: 400
  quantity: metric
  metric: shock_position_error
  absolute: true
  max: 0.015
  reason: "the right shock where the density falls through the mean of its sides, within 1.5% of the distance it has travelled; a shock 2% late fails"
  measured: 0.00968155
  commit: e77b706

- id: sod-3d-density-L1-128
  case: sod
  dim: 3
  resolution: 128
  quantity: norm
  field: rho
  norm: L1
  max: 1.3e-2
  reason: "the finest 3D quick rung on the body-centred lattice"
  measured: 0.0104244
  commit: e77b706

- id: sod-3d-density-L1-order
  case: sod
  dim: 3
  ladder: [64, 128, 256]
  quantity: order
  field: rho
  norm: L1
  weighting: particle
  min: 0.45
  reason: "the cubic spline at eta = 1.2 on a 3D lattice keeps a self-similar error in the rarefaction (docs/method.md), so below first order"
  measured: 0.515519
  commit: e77b706

- id: sod-3d-star-density-128
  case: sod
  dim: 3
  resolution: 128
  quantity: metric
  metric: star_density_error
  absolute: true
  max: 0.01
  reason: "the plateau between the rarefaction and the contact (its middle half) within 1% of the exact star density 0.4263; a self-similar wrong state (the cubic lattice's +19% in 3D) cannot pass"
  measured: 0.00189792
  commit: e77b706

- id: sod-3d-star-pressure-128
  case: sod
  dim: 3
  resolution: 128
  quantity: metric
  metric: star_pressure_error
  absolute: true
  max: 0.01
  reason: "the plateau between the rarefaction and the contact (its middle half) within 1% of the exact star pressure 0.3031; a self-similar wrong state (the cubic lattice's +19% in 3D) cannot pass"
  measured: 0.00289763
  commit: e77b706

- id: sod-3d-star-velocity-128
  case: sod
  dim: 3
  resolution: 128
  quantity: metric
  metric: star_velocity_error
  absolute: true
  max: 0.01
  reason: "the plateau between the rarefaction and the contact (its middle half) within 1% of the exact star velocity 0.9275; a self-similar wrong state (the cubic lattice's +19% in 3D) cannot pass"
  measured: 0.00567156
  commit: e77b706

- id: sod-3d-shock-position-128
  case: sod
  dim: 3
  resolution: 128
  quantity: metric
  metric: shock_position_error
  absolute: true
  max: 0.015
  reason: "the right shock where the density falls through the mean of its sides, within 1.5% of the distance it has travelled; a shock 2% late fails"
  measured: 0.00407306
  commit: e77b706

- id: sod-3d-quintic-density-L1-order
  case: sod
  dim: 3
  variant: quintic
  ladder: [64, 128, 256]
  quantity: order
  field: rho
  norm: L1
  weighting: particle
  min: 0.8
  reason: "first order for a discontinuous solution: the M6 kernel resolves the stretched lattice"
  measured: 0.924906
  commit: e77b706

- id: sod-3d-quintic-density-L1-128
  case: sod
  dim: 3
  variant: quintic
  resolution: 128
  quantity: norm
  field: rho
  norm: L1
  max: 8.0e-3
  reason: "Phantom's 3D Sod at the same resolution (quintic, close-packed, hfact 1.0) gives 7.36e-3"
  measured: 0.00765161
  commit: e77b706

- id: sod-2d-quintic-no-conductivity-density-L1-order
  case: sod
  dim: 2
  variant: quintic-no-conductivity
  ladder: [100, 200, 400, 800]
  quantity: order
  field: rho
  norm: L1
  weighting: particle
  min: 0.78
  reason: "first order for a discontinuous solution, the variant that resolves the stretched lattice and leaves the rarefaction undiffused"
  measured: 0.801822
  commit: e77b706

- id: sod-3d-quintic-no-conductivity-density-L1-order
  case: sod
  dim: 3
  variant: quintic-no-conductivity
  ladder: [64, 128, 256]
  quantity: order
  field: rho
  norm: L1
  weighting: particle
  min: 0.8
  reason: "first order for a discontinuous solution"
  measured: 0.981615
  commit: e77b706

- id: sod-3d-quintic-no-conductivity-density-L1-128
  case: sod
  dim: 3
  variant: quintic-no-conductivity
  resolution: 128
  quantity: norm
  field: rho
  norm: L1
  max: 7.4e-3
  reason: "at most Phantom's 7.36e-3 for its 3D Sod at the same resolution (quintic, close-packed, hfact 1.0, with conductivity)"
  measured: 0.00578761
  commit: e77b706

- id: sod-3d-binned-density-L1-vs-1d
  case: sod
  dim: 3
  resolution: 64
  quantity: norm_ratio
  field: rho
  norm: L1
  weighting: bin
  profile: binned-x
  ratio_dim: 1
  ratio_resolution: 64
  max: 2.0
  reason: "beside sod-3d-density-L1-128: a 3D tube is as good as 1D at the same resolution to within 2x"
  measured: 0.633702
  commit: e77b706

- id: sedov-2d-shock-radius-128
  case: sedov
  dim: 2
  resolution: 128
  quantity: metric
  metric: shock_radius_error
  absolute: true
  max: 0.02
  reason: "peak of the binned radial density within 2% of the exact radius"
  measured: 0.0151481
  commit: e77b706

- id: sedov-2d-momentum-128
  case: sedov
  dim: 2
  resolution: 128
  quantity: conservation
  metric: momentum
  max: 1.0e-12
  reason: "periodic box, pairwise-antisymmetric forces: round-off"
  measured: 1.20392e-17
  commit: e77b706

- id: sedov-2d-energy-128
  case: sedov
  dim: 2
  resolution: 128
  quantity: conservation
  metric: energy
  max: 1.0e-3
  reason: "global time steps: the integrator's error"
  measured: 0.000286744
  commit: e77b706

- id: sedov-2d-mass-128
  case: sedov
  dim: 2
  resolution: 128
  quantity: conservation
  metric: mass
  max: 0.0
  reason: "particles keep their masses: exact"
  measured: 0
  commit: e77b706

- id: sedov-3d-shock-radius-32
  case: sedov
  dim: 3
  resolution: 32
  quantity: metric
  metric: shock_radius_error
  absolute: true
  max: 0.02
  reason: "peak of the binned radial density within 2% of the exact radius"
  measured: 0.00309428
  commit: e77b706

- id: sedov-3d-energy-32
  case: sedov
  dim: 3
  resolution: 32
  quantity: conservation
  metric: energy
  max: 1.0e-3
  reason: "global time steps: the integrator's error"
  measured: 0.000461619
  commit: e77b706

- id: sedov-3d-momentum-32
  case: sedov
  dim: 3
  resolution: 32
  quantity: conservation
  metric: momentum
  max: 1.0e-12
  reason: "periodic box: round-off"
  measured: 3.52966e-18
  commit: e77b706

- id: sedov-3d-shock-radius-32-individual
  case: sedov
  dim: 3
  resolution: 32
  set: ["Run:timesteps=individual", "Run:bin_limit=1"]
  quantity: metric
  metric: shock_radius_error
  absolute: true
  max: 0.02
  reason: "individual time steps with the limiter and the wake-up: the blast front within 2% of the exact radius, as with global steps"
  measured: 0.00311333
  commit: c313d94

- id: sedov-3d-energy-32-individual
  case: sedov
  dim: 3
  resolution: 32
  set: ["Run:timesteps=individual", "Run:bin_limit=1"]
  quantity: conservation
  metric: energy
  max: 1.0e-3
  reason: "individual time steps, neighbours at most a factor 2 apart (Phantom's limiter): the global run's bound, checked where every step has ended"
  measured: 0.000493136
  commit: c313d94

- id: sedov-3d-momentum-32-individual
  case: sedov
  dim: 3
  resolution: 32
  set: ["Run:timesteps=individual", "Run:bin_limit=1"]
  quantity: conservation
  metric: momentum
  max: 1.0e-12
  reason: "periodic box, individual time steps: every pair kicked by equal and opposite impulses whatever the two bins (pair kicks), so round-off"
  measured: 1.42634e-18
  commit: c313d94

- id: sedov-2d-energy-128-individual
  case: sedov
  dim: 2
  resolution: 128
  set: ["Run:timesteps=individual"]
  quantity: conservation
  metric: energy
  max: 1.0e-3
  reason: "individual time steps (default limiter): the global run's bound, checked where every step has ended"
  measured: 0.000218513
  commit: c313d94

- id: sedov-2d-momentum-128-individual
  case: sedov
  dim: 2
  resolution: 128
  set: ["Run:timesteps=individual"]
  quantity: conservation
  metric: momentum
  max: 1.0e-12
  reason: "periodic box, individual time steps: every pair kicked by equal and opposite impulses whatever the two bins (pair kicks), so round-off"
  measured: 7.14168e-18
  commit: c313d94

- id: sedov-2d-shock-radius-128-individual
  case: sedov
  dim: 2
  resolution: 128
  set: ["Run:timesteps=individual"]
  quantity: metric
  metric: shock_radius_error
  absolute: true
  max: 0.02
  reason: "individual time steps (default limiter): the blast front within 2% of the exact radius, as with global steps"
  measured: 0.0148123
  commit: c313d94

- id: noh-2d-post-shock-density-100-individual
  case: noh
  dim: 2
  resolution: 100
  set: ["Run:timesteps=individual"]
  quantity: metric
  metric: post_shock_density_error
  absolute: true
  max: 0.05
  reason: "individual time steps (default limiter): mean density between 3h and the shock within 5% of 16 (Noh 1987), as with global steps"
  measured: 0.0406042
  commit: c313d94

- id: noh-2d-post-shock-density-100
  case: noh
  dim: 2
  resolution: 100
  quantity: metric
  metric: post_shock_density_error
  absolute: true
  max: 0.05
  reason: "mean density between 3h and the shock within 5% of 16 (Noh 1987)"
  measured: 0.0397331
  commit: e77b706

- id: sedov-2d-binned-density-L1-128
  case: sedov
  dim: 2
  resolution: 128
  field: rho
  norm: L1
  weighting: bin
  profile: binned-r
  quantity: norm
  max: 0.115
  reason: "the radially binned density against the exact blast at the finest 2D quick rung"
  measured: 0.0937341
  commit: e77b706

- id: sedov-2d-binned-density-L1-order-64-128
  case: sedov
  dim: 2
  ladder: [64, 128]
  field: rho
  norm: L1
  weighting: bin
  profile: binned-r
  quantity: order
  min: 0.9
  reason: "the binned density converges at first order or better over the quick rungs"
  measured: 1.23199
  commit: e77b706

- id: sedov-3d-binned-density-L1-32
  case: sedov
  dim: 3
  resolution: 32
  field: rho
  norm: L1
  weighting: bin
  profile: binned-r
  quantity: norm
  max: 0.45
  reason: "the radially binned density against the exact blast at the 3D quick rung"
  measured: 0.374471
  commit: e77b706

- id: sedov-3d-binned-density-L1-order-16-32
  case: sedov
  dim: 3
  ladder: [16, 32]
  field: rho
  norm: L1
  weighting: bin
  profile: binned-r
  quantity: order
  min: 0.35
  reason: "at 16-32 particles per unit length the shell is a few h wide, so the rate is pre-asymptotic"
  measured: 0.473446
  commit: e77b706

- id: noh-2d-density-L1-100
  case: noh
  dim: 2
  resolution: 100
  field: rho
  norm: L1
  weighting: particle
  quantity: norm
  max: 1.05
  reason: "density L1 outside the wall-heating core at the finest 2D quick rung"
  measured: 0.889268
  commit: e77b706

- id: noh-2d-density-L1-order-50-100
  case: noh
  dim: 2
  ladder: [50, 100]
  field: rho
  norm: L1
  weighting: particle
  quantity: order
  min: 0.8
  reason: "first order for a discontinuous solution over the quick rungs"
  measured: 1.00933
  commit: e77b706

- id: noh-3d-density-L1-25
  case: noh
  dim: 3
  resolution: 25
  field: rho
  norm: L1
  weighting: particle
  quantity: norm
  max: 25.0
  reason: "at 25 particles per unit length the shocked sphere holds five particles across, far from the exact 64; a guard against getting worse"
  measured: 22.162
  commit: e77b706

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

- id: sedov-3d-shock-radius-128-ranks2
  case: sedov
  dim: 3
  resolution: 128
  quantity: metric
  metric: shock_radius_error
  absolute: true
  max: 0.02
  label: slow
  ranks: 2
  reason: "2.1 million particles decomposed over two ranks: the binned peak within 2% of the exact radius (a bin is 1.2% of it)"
  measured: -0.00771298
  commit: d107bb1

- id: sedov-3d-peak-density-128-ranks2
  case: sedov
  dim: 3
  resolution: 128
  quantity: metric
  metric: peak_density
  min: 3.3
  label: slow
  ranks: 2
  reason: "the binned peak keeps growing toward the exact 6 at twice the finest 3D rung's resolution; a guard below its value"
  measured: 3.59698
  commit: d107bb1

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
- id: wedge-2d-beta-50
  case: wedge
  dim: 2
  resolution: 50
  quantity: metric
  metric: beta_error_deg
  absolute: true
  max: 0.5
  reason: "|beta - beta_exact| <= 0.5 deg"
  measured: 0.10522
  commit: e77b706

- id: wedge-2d-pressure-plateau-50
  case: wedge
  dim: 2
  resolution: 50
  quantity: metric
  metric: p2_p1_error
  absolute: true
  max: 0.02
  reason: "plateau p2/p1 within 2% of 3.771"
  measured: 0.00275541
  commit: e77b706

- id: wedge-2d-density-plateau-50
  case: wedge
  dim: 2
  resolution: 50
  quantity: metric
  metric: rho2_rho1_error
  absolute: true
  max: 0.02
  reason: "plateau rho2/rho1 within 2% of 2.418"
  measured: 0.00160072
  commit: e77b706

- id: wedge-2d-mass-balance-50
  case: wedge
  dim: 2
  resolution: 50
  quantity: conservation
  metric: mass
  max: 1.0e-12
  reason: "M - M0 = inflow - outflow (boundary_spec.hpp) to round-off"
  measured: 1.03355e-14
  commit: e77b706

- id: wedge-2d-energy-balance-50
  case: wedge
  dim: 2
  resolution: 50
  quantity: conservation
  metric: energy
  max: 1.0e-3
  reason: "E - E0 - W = inflow - outflow to the integrator's error"
  measured: 7.5455e-05
  commit: e77b706

- id: wedge-2d-beta-100
  case: wedge
  dim: 2
  resolution: 100
  quantity: metric
  metric: beta_error_deg
  absolute: true
  max: 0.5
  label: slow
  reason: "|beta - beta_exact| <= 0.5 deg at the middle resolution"
  measured: 0.0857
  commit: 89cca57

- id: wedge-2d-pressure-plateau-100
  case: wedge
  dim: 2
  resolution: 100
  quantity: metric
  metric: p2_p1_error
  absolute: true
  max: 0.02
  label: slow
  reason: "plateau p2/p1 within 2%"
  measured: 0.0029
  commit: 89cca57

- id: wedge-2d-density-plateau-100
  case: wedge
  dim: 2
  resolution: 100
  quantity: metric
  metric: rho2_rho1_error
  absolute: true
  max: 0.02
  label: slow
  reason: "plateau rho2/rho1 within 2%"
  measured: 0.0021
  commit: 89cca57

- id: wedge-2d-beta-error-falls-50-100
  case: wedge
  dim: 2
  resolution: 100
  ratio_resolution: 50
  quantity: metric_ratio
  metric: beta_error_deg
  absolute: true
  max: 1.0
  label: slow
  reason: "the angle error decreases with resolution: |error| at 100 / at 50"
  measured: 0.81
  commit: 89cca57

- id: wedge-2d-beta-error-falls-100-200
  case: wedge
  dim: 2
  resolution: 200
  ratio_resolution: 100
  quantity: metric_ratio
  metric: beta_error_deg
  absolute: true
  max: 1.0
  label: slow
  reason: "the angle error keeps falling: |error| at 200 / at 100"
  measured: 0.89
  commit: 97713e9

# Regularized SPH on the wedge: rsph at 50, its lattice reaching 3 coarse spacings past
# the right exit (case_run.cpp). Measured 2026-12-20 with departures at the exits: beta -0.217 deg,
# p2/p1 -0.29%, rho2/rho1 -0.17% (standard: +0.105 deg, -0.27%, -0.16%; with copies rsph gave
# -0.129 deg, +0.30%).
- id: wedge-2d-rsph-beta-50
  case: wedge
  dim: 2
  variant: rsph
  resolution: 50
  quantity: metric
  metric: beta_error_deg
  absolute: true
  max: 0.5
  reason: "|beta - beta_exact| <= 0.5 deg"
  measured: 0.207979
  commit: e77b706

- id: wedge-2d-rsph-pressure-plateau-50
  case: wedge
  dim: 2
  variant: rsph
  resolution: 50
  quantity: metric
  metric: p2_p1_error
  absolute: true
  max: 0.02
  reason: "plateau p2/p1 within 2% of 3.771"
  measured: 0.00543608
  commit: e77b706

- id: wedge-2d-rsph-mass-balance-50
  case: wedge
  dim: 2
  variant: rsph
  resolution: 50
  quantity: conservation
  metric: mass
  max: 1.0e-12
  reason: "inflow - outflow, the remaps' own drift booked apart"
  measured: 1.85198e-15
  commit: e77b706

# The wedge sweep: M = 3 at theta = 10, 15, 25, 30 deg and M = 2 at 10, 15, 20 deg, each at
# resolution 50 (~15-40 s of one core). Exact beta from reference::ObliqueShock, weak branch:
# M3: 27.383, 32.240, 44.136, 52.014; M2: 39.314, 45.344, 53.423 deg. Measured 2026-12-21. M = 2,
# theta = 25 deg is past theta_max (22.97 deg): the harness reports the stand-off instead.

- id: wedge-2d-beta-50-m3-theta10
  case: wedge
  dim: 2
  resolution: 50
  set: ["Case:theta_deg=10"]
  quantity: metric
  metric: beta_error_deg
  absolute: true
  max: 0.5
  reason: "M = 3, theta = 10 deg, beta_exact = 27.383 deg"
  measured: 0.00846825
  commit: e77b706

- id: wedge-2d-beta-50-m3-theta15
  case: wedge
  dim: 2
  resolution: 50
  set: ["Case:theta_deg=15"]
  quantity: metric
  metric: beta_error_deg
  absolute: true
  max: 0.5
  reason: "M = 3, theta = 15 deg, beta_exact = 32.24 deg"
  measured: 0.0236638
  commit: e77b706

- id: wedge-2d-beta-50-m3-theta25
  case: wedge
  dim: 2
  resolution: 50
  set: ["Case:theta_deg=25"]
  quantity: metric
  metric: beta_error_deg
  absolute: true
  max: 0.5
  reason: "M = 3, theta = 25 deg, beta_exact = 44.136 deg"
  measured: 0.160113
  commit: e77b706

- id: wedge-2d-beta-50-m2-theta10
  case: wedge
  dim: 2
  resolution: 50
  set: ["Case:theta_deg=10", "Case:mach=2"]
  quantity: metric
  metric: beta_error_deg
  absolute: true
  max: 0.5
  reason: "M = 2, theta = 10 deg, beta_exact = 39.314 deg"
  measured: 0.269155
  commit: e77b706

- id: wedge-2d-beta-50-m2-theta15
  case: wedge
  dim: 2
  resolution: 50
  set: ["Case:theta_deg=15", "Case:mach=2"]
  quantity: metric
  metric: beta_error_deg
  absolute: true
  max: 0.5
  reason: "M = 2, theta = 15 deg, beta_exact = 45.344 deg"
  measured: 0.00513666
  commit: e77b706

- id: wedge-2d-beta-50-m2-theta20
  case: wedge
  dim: 2
  resolution: 50
  set: ["Case:theta_deg=20", "Case:mach=2"]
  quantity: metric
  metric: beta_error_deg
  absolute: true
  max: 0.5
  reason: "M = 2, theta = 20 deg, beta_exact = 53.423 deg"
  measured: 0.0660697
  commit: e77b706

- id: wedge-2d-detached-50-m2-theta25
  case: wedge
  dim: 2
  resolution: 50
  set: ["Case:theta_deg=25", "Case:mach=2"]
  quantity: metric
  metric: theta_over_theta_max
  min: 1.0
  reason: "past theta_max (22.97 deg) the harness must call the shock detached and report a stand-off instead of an angle"
  measured: 1.08821
  commit: e77b706

- id: wedge-2d-beta-50-m3-theta30
  case: wedge
  dim: 2
  resolution: 50
  set: ["Case:theta_deg=30"]
  quantity: metric
  metric: beta_error_deg
  absolute: true
  max: 0.5
  reason: "beta_exact 52.014 deg through the subsonic top exit (normal Mach 0.70)"
  measured: 0.0473537
  commit: e77b706

# The Mach 3 wind tunnel with a step: the pressure in the step's lower corner at t = 4
# against the Rayleigh pitot ratio p02/p1 = 12.061 (NACA 1135 eq. 100, M = 3, gamma = 1.4).
# Measured 2026-12-20 with departures at the exits and removals waiting for a rebuild: 11.75
# (-2.58%) at 40, 11.88 (-1.48%) at 80, the middle of the ladder, 11.98 (-0.68%) at 160 (with
# copies: -3.1%, -1.06%, -0.13%); the 80 run takes ~2.7 minutes of one core (slow).
- id: windtunnel-step-2d-pitot-80
  case: windtunnel-step
  dim: 2
  resolution: 80
  quantity: metric
  metric: corner_pressure_error
  absolute: true
  max: 0.05
  label: slow
  reason: "corner pressure within 5% of the pitot value 12.06"
  measured: 0.0148
  commit: 97713e9

- id: windtunnel-step-2d-mass-balance-80
  case: windtunnel-step
  dim: 2
  resolution: 80
  quantity: conservation
  metric: mass
  max: 1.0e-12
  label: slow
  reason: "M - M0 = inflow - outflow to round-off"
  measured: 1.8e-14
  commit: 97713e9

# Regularization interval N_reg: rsph on Sod at 400 with N_reg = 1, 2, 5, 10, 20 (the
# report plots L1 and the contact width against N_reg). Contact width x(10%) - x(90%) of the
# density jump (contact_width.hpp); the standard variant's at 400 is 0.0451. Measured 2026-12-20.

- id: sod-1d-rsph-contact-width-400-nreg1
  case: sod
  dim: 1
  variant: rsph
  resolution: 400
  set: ["Regularization:interval=1"]
  quantity: metric
  metric: contact_width
  max: 0.0225
  reason: "regularization keeps the contact at most half as wide as standard SPH's 0.0451"
  measured: 0.0147827
  commit: e77b706

- id: sod-1d-rsph-contact-width-400-nreg2
  case: sod
  dim: 1
  variant: rsph
  resolution: 400
  set: ["Regularization:interval=2"]
  quantity: metric
  metric: contact_width
  max: 0.0225
  reason: "regularization keeps the contact at most half as wide as standard SPH's 0.0451"
  measured: 0.0134553
  commit: e77b706

- id: sod-1d-rsph-contact-width-400-nreg5
  case: sod
  dim: 1
  variant: rsph
  resolution: 400
  set: ["Regularization:interval=5"]
  quantity: metric
  metric: contact_width
  max: 0.0225
  reason: "regularization keeps the contact at most half as wide as standard SPH's 0.0451"
  measured: 0.0116329
  commit: e77b706

- id: sod-1d-rsph-contact-width-400-nreg10
  case: sod
  dim: 1
  variant: rsph
  resolution: 400
  set: ["Regularization:interval=10"]
  quantity: metric
  metric: contact_width
  max: 0.0225
  reason: "regularization keeps the contact at most half as wide as standard SPH's 0.0451"
  measured: 0.00709587
  commit: e77b706

- id: sod-1d-rsph-contact-width-400-nreg20
  case: sod
  dim: 1
  variant: rsph
  resolution: 400
  set: ["Regularization:interval=20"]
  quantity: metric
  metric: contact_width
  max: 0.0225
  reason: "regularization keeps the contact at most half as wide as standard SPH's 0.0451"
  measured: 0.0109278
  commit: e77b706
