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

