m: &m 3
robot: {mass: *m, leg_lengths[1]: 0.15}
