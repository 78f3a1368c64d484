# Zig-zag case 4: one foot on a face, the other in a flat gap.
q: 0.16
robot: {spine_length: 0.30, leg_lengths: [0.10, 0.12]}
terrain: {type: zigzag, angle_deg: 30, half_base: 0.10, gap: 0.05}
