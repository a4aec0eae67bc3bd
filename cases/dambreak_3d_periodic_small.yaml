# The small 3D dam break (dambreak_3d_small.yaml) as a slice of an infinitely wide tank:
# periodic along y, no side walls (geometry.periodic; docs/numerics.md, "Periodic axes").
# The flow stays uniform along y, the same in every y layer (tests/check_periodic.py).
#   scripts/run cases/dambreak_3d_periodic_small.yaml
dimension: 3
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: [0.0, 0.0, -9.81]
particles:
  spacing: 0.01
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [0.6, 0.1, 0.4]}
  periodic: [y]
  fluid:
    - {min: [0.0, 0.0, 0.0], max: [0.15, 0.1, 0.3]}
time:
  end: 0.3
output:
  interval: 0.01
