# The seed's §2.3: h = A·sin(2πx/T) + A/2.
q: 0.05
robot: {spine_length: 0.30, leg_lengths: [0.10, 0.12]}
terrain: {type: sinusoid, amplitude: 0.02, period: 0.40, phase_deg: 0, offset: 0.01}
