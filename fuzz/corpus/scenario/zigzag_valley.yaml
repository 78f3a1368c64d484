# Zig-zag case 2: the feet on two faces that face each other (a V valley).
q: 0.25
robot: {spine_length: 0.30, leg_lengths: [0.10, 0.12]}
terrain: {type: zigzag, angle_deg: 30, half_base: 0.20, gap: 0.0}
