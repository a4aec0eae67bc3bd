# Multi-resolution hydrostatic tank, 2D: water 0.3 m deep at rest in a tank 0.4 m wide, fine
# particles (0.005 m) in the bottom half, coarse (0.01 m) in the top half. The reverse
# (coarse bottom, fine top) by override:
#   scripts/run cases/hydrostatic_multires_2d.yaml particles.spacing=0.005 resolution.zones.0.spacing=0.01
# Check (tests/check_hydrostatic.py --interface 0.15): after 1 s the bottom pressure within 2%
# of rho g H, calm particles, and no particle drifts across the interface by more than one
# coarse spacing.
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: [0.0, -9.81]
particles:
  spacing: 0.01
resolution:
  zones:
    - {min: [0.0, 0.0], max: [0.4, 0.15], spacing: 0.005}
geometry:
  tank: {min: [0.0, 0.0], max: [0.4, 0.4]}
  fluid:
    - {min: [0.0, 0.0], max: [0.4, 0.3]}
time:
  end: 1.0
output:
  interval: 0.1
