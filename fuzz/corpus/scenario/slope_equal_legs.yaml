# The seed's Diagram 1.2: both legs of length h on a slope of angle θ.
q: 0.0
robot:
  spine_length: 0.30
  leg_lengths: [0.10, 0.10]
  mass: 1.0
  friction: {static: 0.6, kinetic: 0.5}
terrain:
  type: slope
  angle_deg: 20
