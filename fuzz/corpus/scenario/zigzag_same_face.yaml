# Zig-zag case 1: both feet on faces of the same slope (here parallel rising faces).
q: 0.02
robot: {spine_length: 0.30, leg_lengths: [0.10, 0.12]}
terrain: {type: zigzag, angle_deg: 30, half_base: 0.10, gap: 0.05}
