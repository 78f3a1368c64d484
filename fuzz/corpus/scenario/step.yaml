# A step with a vertical face (a polyline): foot B rests on the step's top.
q: 0.0
robot: {spine_length: 0.30, leg_lengths: [0.10, 0.12]}
terrain:
  type: polyline
  points: [[-1.0, 0.0], [0.2, 0.0], [0.2, 0.05], [1.0, 0.05]]
