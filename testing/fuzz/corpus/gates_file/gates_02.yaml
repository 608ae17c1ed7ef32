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

