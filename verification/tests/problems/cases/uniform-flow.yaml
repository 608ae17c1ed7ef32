# The worked example of docs/extending.md (uniform_flow.hpp): a uniform gas streaming through a
# periodic box, judged against that same state.
Case:
  problem: uniform_flow
  description: "Uniform flow: a state the scheme must leave alone"
  dims: [1, 2]
  end_time: 0.5
  snapshots: 1
Resolution:
  default: 32
  ladder_1d: [32]
  quick_1d: [32]
InitialConditions:
  gamma: 1.4
  rho: 1.0
  p: 1.0
  speed: 0.5
  length: 1.0
Metrics:
  profile: x
  bins: 8
