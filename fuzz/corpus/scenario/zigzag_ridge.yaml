# Zig-zag case 3: the feet on two faces back to back, the body over a peak.
q: 0.06
robot: {spine_length: 0.30, leg_lengths: [0.10, 0.12]}
terrain: {type: zigzag, angle_deg: 30, half_base: 0.10, gap: 0.05}
