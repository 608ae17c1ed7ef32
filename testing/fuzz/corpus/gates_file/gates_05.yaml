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
