# Hydrostatic tank, 3D (small, for tests): water 0.1 m deep in a 0.2 x 0.1 m tank, l0 = 0.01.
#   scripts/run cases/hydrostatic_3d.yaml
dimension: 3
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: [0.0, 0.0, -9.81]
particles:
  spacing: 0.01
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [0.2, 0.1, 0.15]}
  fluid:
    - {min: [0.0, 0.0, 0.0], max: [0.2, 0.1, 0.1]}
time:
  end: 1.0
output:
  interval: 0.1
