# Sliding down a 20° slope: μ_s = 0.3 < tan 20° so it cannot stay; μ_k = 0.2 brakes it.
q: 0.0
robot:
  spine_length: 0.30
  leg_lengths: [0.10, 0.10]
  friction: {static: 0.3, kinetic: 0.2}
terrain: {type: slope, angle_deg: 20}
dynamics: {t_end: 1.0}
