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

