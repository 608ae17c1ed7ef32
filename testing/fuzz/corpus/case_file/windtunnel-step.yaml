# The Mach 3 wind tunnel with a forward-facing step (Woodward & Colella 1984, JCP 54:115;
# docs/method.md sec. 4.1): [0, 3] x [0, 1], step 0.2 high from x = 0.6 to the right end, gamma = 1.4,
# initial and inflow state rho = 1.4, p = 1, u = 3 (c = 1); inflow left, outflow right, slip
# walls elsewhere; t = 4. One exact number: the flow stagnates in the step's lower corner behind
# the normal part of the bow shock, at the Rayleigh pitot pressure (12.06 p1 for M = 3).
Case:
  problem: windtunnel_step
  description: "Mach 3 wind tunnel with a step (Woodward & Colella 1984): pitot pressure in the step's corner, shock positions"
  dims: [2]
  end_time: 4.0
  snapshots: 4
  mach: 3.0
  step_x: 0.6
  step_height: 0.2
  length: 3.0
  height: 1.0
  margin_rows: 5
  departure_mach: 0.1    # exits: particles leaving faster than 0.1 c move on as ghosts (outflow.hpp); < 0: copies only
  corner_fix: false      # Woodward & Colella's entropy fix at the step's top corner (corner_fix.hpp)
  corner_fix_mode: density
  corner_fix_radius: 1.5 # in smoothing lengths
  corner_fix_entropy: normal_shock  # reference entropy: behind the normal shock, or the inflow's
Resolution:
  default: 40
  ladder_2d: [40, 80, 160]
  quick_2d: [40]
InitialConditions:
  gamma: 1.4
  rho: 1.4
  p: 1.0
Metrics:
  profile: x             # unused: the wind tunnel's metrics are its own (flow_metrics.hpp)
