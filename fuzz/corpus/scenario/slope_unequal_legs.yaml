# The seed's Diagram 1.3: the front leg extended to h2 > h1, the robot pitched by β.
q: 0.0
robot:
  spine_length: 0.30
  leg_lengths: [0.10, 0.15]
  mass: 1.0
  friction: {static: 0.6, kinetic: 0.5}
terrain:
  type: slope
  angle_deg: 20
