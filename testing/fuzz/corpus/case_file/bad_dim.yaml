Case:
  problem: sedov
  dims: [4]
