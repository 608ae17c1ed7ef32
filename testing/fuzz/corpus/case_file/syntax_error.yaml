Case: [1, 2
