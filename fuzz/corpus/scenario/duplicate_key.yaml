robot:
  mass: 1
  mass: 2
