# Steady supersonic flow over a ramp (docs/method.md sec. 4.2): an attached oblique shock from the
# ramp's foot whose angle beta follows the theta-beta-M relation (weak branch,
# reference::ObliqueShock; NACA Report 1135). Inflow at the left (rho = 1.4, p = 1, speed M with
# gamma = 1.4 so that c = 1), outflow at the right and at the top, slip walls on the floor and
# the ramp. M = 2 past theta_max (22.97 deg) gives a detached bow shock: the metrics then report
# its stand-off distance instead of an angle.
Case:
  problem: wedge
  description: "Oblique wedge: steady attached shock angle and plateau against the theta-beta-M relation (weak branch)"
  dims: [2]
  end_time: 3.0          # long enough for the shock to be steady
  snapshots: 1
  mach: 3.0
  theta_deg: 20.0
  x_ramp: 0.25           # the ramp starts at (x_ramp, 0)
  length: 2.0            # measured domain [0, length] x [0, height]
  height: 1.0
  margin_rows: 5         # outflow margin beyond the exit faces, in lattice rows
  departure_mach: 0.1    # exits: particles leaving faster than 0.1 c move on as ghosts (outflow.hpp); < 0: copies only
  exit_pressure: free    # free, or exact: subsonic departures take the exact solution's pressure (the far field)
Run:
  # Outflow particles are removed at once, not at the next rebuild (simulation.hpp): a particle
  # waiting beyond the top exit stays under the forces where it would have departed, and moved
  # the shock at the exit enough that the angle error at 1/200 (0.097 deg) exceeded 1/100's.
  defer_removals: false
Resolution:
  default: 50            # particles per unit length (lattice spacing 1 / resolution)
  ladder_2d: [50, 100, 200]
  quick_2d: [50]
InitialConditions:
  gamma: 1.4
  rho: 1.4
  p: 1.0
Metrics:
  profile: x             # unused: the wedge's metrics are its own (flow_metrics.hpp)
