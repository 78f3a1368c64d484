# Cylinders of identical radius, the seed's Case 1: foot B's tip rests on the next disc.
q: 0.02
robot: {spine_length: 0.30, leg_lengths: [0.10, 0.12]}
terrain: {type: cylinders, radius: 0.05, gap: 0.05}
