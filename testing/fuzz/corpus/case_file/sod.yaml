# Sod's shock tube (Sod 1978, JCP 27:1): the Riemann problem every SPH code is judged by.
# Left rho = 1, p = 1; right rho = 0.125, p = 0.1; gamma = 1.4; diaphragm at x = 0; t = 0.2.
# Equal-mass particles: the density jump is made by the lattice spacing (2:1 in 3D).
Case:
  problem: sod
  description: "Sod shock tube: rarefaction, contact and shock (exact: Riemann solver, Toro ch. 4)"
  dims: [1, 2, 3]
  end_time: 0.2
  snapshots: 2           # evenly spaced in time, the last at end_time
Resolution:
  default: 400           # particles per unit length on the left (densest) lattice
  ladder_1d: [100, 200, 400, 800, 1600]
  ladder_2d: [100, 200, 400, 800]
  ladder_3d: [64, 128, 256]
  quick_1d: [100, 200, 400, 800]
  quick_2d: [100, 200, 400]
  quick_3d: [64, 128]
InitialConditions:
  gamma: 1.4
  rho_left: 1.0
  p_left: 1.0
  v_left: 0.0
  rho_right: 0.125
  p_right: 0.1
  v_right: 0.0
  x_min: -0.5
  x_diaphragm: 0.0
  x_max: 0.5
  lattice: cubic
  # In 2D and 3D the lattices whose planes normal to x lie close together: a cubic lattice
  # stretched by the rarefaction parts its planes until the kernel no longer resolves them and
  # the pressure gradient along x is underestimated (docs/method.md, "Lattices under planar
  # expansion").
  lattice_2d: close_packed
  lattice_3d: body_centred
  transverse_rows: 16    # right-side rows across the periodic width (2D, 3D): wide enough for every variant's kernel
  x_faces: wall
Metrics:
  profile: x             # norms of particles against the exact solution at their x; 2D/3D also binned in x
  bins: 200
  x_window: [-0.4, 0.4]  # norms taken inside this window (the walls at +-0.5 stay out of it)
  jump_window_h: 0       # > 0 masks |x - jump| < k h around every jump of the exact solution
