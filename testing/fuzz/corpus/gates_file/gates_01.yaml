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

