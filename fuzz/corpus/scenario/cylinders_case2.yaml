# The seed's Case 2: the side of leg B is tangent to a disc; the tip hangs beyond it.
q: 0.0
robot: {spine_length: 0.30, leg_lengths: [0.20, 0.10]}
terrain:
  type: cylinders
  discs: [[0.40, 0.08]]
