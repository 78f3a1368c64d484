# The seed's §2.4: sliding on the Fourier-smoothed zig-zag with a little friction.
q: 0.03
robot:
  spine_length: 0.30
  leg_lengths: [0.10, 0.12]
  friction: {static: 0.05, kinetic: 0.04}
terrain: {type: zigzag_fourier, angle_deg: 15, half_base: 0.15, gap: 0.0, harmonics: 9}
dynamics: {t_end: 3.0}
