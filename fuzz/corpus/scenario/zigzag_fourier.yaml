# The seed's §2.4: the zig-zag smoothed by its (exact) Fourier series, N harmonics.
q: 0.05
robot: {spine_length: 0.30, leg_lengths: [0.10, 0.12]}
terrain: {type: zigzag_fourier, angle_deg: 30, half_base: 0.10, gap: 0.05, harmonics: 15}
