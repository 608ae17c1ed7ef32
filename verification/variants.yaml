# Method variants, by name. Each sets Scheme keys over the defaults (the keys and allowed values
# are those of `shockbench run --help-scheme`; every key is echoed into the outputs). Adding a
# variant is a few lines here.

standard:
  Variant:
    description: "cubic spline, grad-h, signal-velocity viscosity with the Morris-Monaghan switch, conductivity (Price 2012)"
  Scheme:
    kernel: cubic
    eta: 1.2
    smoothing: adaptive
    momentum: grad_h
    viscosity: signal_velocity
    viscosity_switch: morris_monaghan
    alpha: 1.0
    alpha_min: 0.1
    beta: 2.0
    conductivity: true

monaghan92:
  Variant:
    description: "Monaghan 1992: symmetrised momentum, alpha-beta viscosity with constant alpha = 1, beta = 2, no switch, no conductivity"
  Scheme:
    kernel: cubic
    eta: 1.2
    smoothing: adaptive
    momentum: monaghan92
    viscosity: alpha_beta
    viscosity_switch: none
    alpha: 1.0
    beta: 2.0
    conductivity: false

balsara:
  Variant:
    description: "standard with the Balsara (1995) shear limiter on a constant alpha = 1 instead of the time-dependent switch"
  Scheme:
    kernel: cubic
    eta: 1.2
    smoothing: adaptive
    momentum: grad_h
    viscosity: signal_velocity
    viscosity_switch: balsara
    alpha: 1.0
    beta: 2.0
    conductivity: true

cullen-dehnen:
  Variant:
    description: "standard with the Cullen & Dehnen (2010) switch"
  Scheme:
    kernel: cubic
    eta: 1.2
    smoothing: adaptive
    momentum: grad_h
    viscosity: signal_velocity
    viscosity_switch: cullen_dehnen
    alpha: 1.0
    alpha_min: 0.0
    beta: 2.0
    conductivity: true

wendland-c4:
  Variant:
    description: "standard with the Wendland C4 kernel (Dehnen & Aly 2012), eta = 1.5"
  Scheme:
    kernel: wendland-c4
    eta: 1.5
    smoothing: adaptive
    momentum: grad_h
    viscosity: signal_velocity
    viscosity_switch: morris_monaghan
    alpha: 1.0
    alpha_min: 0.1
    beta: 2.0
    conductivity: true

quintic:
  Variant:
    description: "standard with the M6 quintic spline, eta = 1.0"
  Scheme:
    kernel: quintic
    eta: 1.0
    smoothing: adaptive
    momentum: grad_h
    viscosity: signal_velocity
    viscosity_switch: morris_monaghan
    alpha: 1.0
    alpha_min: 0.1
    beta: 2.0
    conductivity: true

quintic-no-conductivity:
  Variant:
    description: "quintic without artificial conductivity: its 2D and 3D shock tubes converge at first order (docs/method.md sec. 9)"
  Scheme:
    kernel: quintic
    eta: 1.0
    smoothing: adaptive
    momentum: grad_h
    viscosity: signal_velocity
    viscosity_switch: morris_monaghan
    alpha: 1.0
    alpha_min: 0.1
    beta: 2.0
    conductivity: false

fixed-h:
  Variant:
    description: "standard with a fixed smoothing length h = eta dx of the initial lattice"
  Scheme:
    kernel: cubic
    eta: 1.2
    smoothing: fixed
    momentum: grad_h
    viscosity: signal_velocity
    viscosity_switch: morris_monaghan
    alpha: 1.0
    alpha_min: 0.1
    beta: 2.0
    conductivity: true

no-conductivity:
  Variant:
    description: "standard without artificial conductivity"
  Scheme:
    kernel: cubic
    eta: 1.2
    smoothing: adaptive
    momentum: grad_h
    viscosity: signal_velocity
    viscosity_switch: morris_monaghan
    alpha: 1.0
    alpha_min: 0.1
    beta: 2.0
    conductivity: false

rsph:
  Variant:
    description: "Regularized SPH, one level: stepwise h (h = eta Delta, fixed between regularizations), kernel-averaged pair kernel, alpha-beta viscosity (alpha = 1, beta = 2), scatter regularization (interpolating M4prime remeshing kernel) onto the lattice every 5 steps, initial state sampled onto it (Omang, Borve & Trulsen)"
  Scheme:
    kernel: cubic
    eta: 1.2
    smoothing: stepwise
    pair_kernel: kernel_average
    momentum: monaghan92
    viscosity: alpha_beta
    viscosity_switch: none
    alpha: 1.0
    beta: 2.0
    conductivity: false
  Regularization:
    enabled: true
    interval: 5
    transfer: scatter
    transfer_kernel: m4prime
    levels: 0
    coarse_spacing: 1

rsph-levels:
  Variant:
    description: "rsph with two levels (h_1 = h_0 / 2): coarse lattice 2 / resolution, the fine one (1 / resolution, as rsph) where h |grad f| / f > 0.1 for f = rho or p, with a buffer of 2 coarse smoothing lengths; levels change at each regularization (every 5 steps)"
  Scheme:
    kernel: cubic
    eta: 1.2
    smoothing: stepwise
    pair_kernel: kernel_average
    momentum: monaghan92
    viscosity: alpha_beta
    viscosity_switch: none
    alpha: 1.0
    beta: 2.0
    conductivity: false
  Regularization:
    enabled: true
    interval: 5
    transfer: scatter
    transfer_kernel: m4prime
    levels: 1
    coarse_spacing: 2
    refine: true
    refine_field: both
    r_up: 0.1
    r_down: 0.02
    buffer: 2
