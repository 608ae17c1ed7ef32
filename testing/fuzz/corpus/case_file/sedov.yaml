# Sedov-Taylor blast wave (Sedov 1959; exact solution after Kamm & Timmes 2007): energy E = 1 in
# cold gas (rho0 = 1, p0 = 1e-5), deposited with kernel weights near the origin of [-0.5, 0.5]^d.
Case:
  problem: sedov
  description: "Sedov-Taylor point blast: shock radius and post-shock peak (exact: Kamm & Timmes 2007)"
  dims: [2, 3]
  end_time_2d: 0.1       # shock radius 0.318
  end_time_3d: 0.08      # shock radius 0.376
  snapshots: 2
Resolution:
  default: 64
  ladder_2d: [64, 128, 256]
  ladder_3d: [16, 32, 64]
  quick_2d: [64, 128]
  quick_3d: [32]
InitialConditions:
  gamma: 1.4
  rho0: 1.0
  p0: 1.0e-5
  energy: 1.0
  half_size: 0.5
  deposit_h: 2.0         # deposit kernel width in mean spacings
  lattice: cubic
  faces: periodic
Metrics:
  profile: r
  bins: 100
  r_window: [0.0, 0.45]
  origin_window_h: 2     # e = p/((gamma-1) rho) is infinite at the centre: norms leave out r < 2h
  jump_window_h: 0
Regularization:
  start: transfer        # RSPH variants: the initial state onto the lattice by the transfer (nearest-particle sampling would misplace the unresolved central state)
