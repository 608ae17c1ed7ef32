- id: sod-1d-density-L1-order
  case: sod
  dim: 1
  ladder: [100, 200, 400, 800, 1600]
  quantiy: order
  field: rho
  norm: L1
  weighting: particle
  min: 0.8
  reason: "first order for a discontinuous solution"
  measured: 0.85282
  commit: e77b706

