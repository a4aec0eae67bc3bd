# Small 3D dam break (tests and benchmarks): a 0.15 x 0.1 x 0.3 m column at the left wall of
# a 0.6 m long, 0.1 m wide tank (the 2D Koshizuka & Oka set-up extruded), l0 = 0.01.
#   scripts/run cases/dambreak_3d_small.yaml
dimension: 3
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: [0.0, 0.0, -9.81]
particles:
  spacing: 0.01
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [0.6, 0.1, 0.4]}
  fluid:
    - {min: [0.0, 0.0, 0.0], max: [0.15, 0.1, 0.3]}
time:
  end: 0.3
output:
  interval: 0.01
