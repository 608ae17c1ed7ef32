# Noh's implosion (Noh 1987, JCP 72:78): cold gas (rho0 = 1, p0 = 1e-6, gamma = 5/3) moving at
# v = -r_hat onto the origin of [-1, 1]^d. The stagnation shock moves out at 1/3; behind it
# rho = 16 (2D), 64 (3D). SPH shows "wall heating": a density dip at the origin.
Case:
  problem: noh
  description: "Noh implosion: post-shock density and wall heating (exact: Noh 1987)"
  dims: [2, 3]
  end_time: 0.6
  snapshots: 2
Resolution:
  default: 100
  ladder_2d: [50, 100, 200]
  ladder_3d: [25, 50]
  quick_2d: [50, 100]
  quick_3d: [25]
InitialConditions:
  gamma: 1.6666666666666667
  rho0: 1.0
  speed: 1.0
  p0: 1.0e-6
  half_size: 1.0
  lattice: cubic
Metrics:
  profile: r
  bins: 100
  r_window: [0.0, 0.3]   # the outer edge is untreated: only r < 1 - 0.6 - 2h is valid at t = 0.6
  origin_window_h: 3     # wall heating: norms leave out r < 3h
  jump_window_h: 0
Regularization:
  start: transfer        # RSPH variants: the initial state onto the lattice by the transfer (nearest-particle sampling would misplace the unresolved central state)
