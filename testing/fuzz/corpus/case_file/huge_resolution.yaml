Case:
  problem: sod
  dims: [1]
  end_time: 0.2
Resolution:
  default: 1e9
