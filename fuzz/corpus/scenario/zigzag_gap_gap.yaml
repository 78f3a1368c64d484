# Zig-zag case 5: both feet in one wide gap: the flat-ground case (θ = 0 locally).
q: 0.24
robot: {spine_length: 0.30, leg_lengths: [0.10, 0.12]}
terrain: {type: zigzag, angle_deg: 30, half_base: 0.10, gap: 0.40}
