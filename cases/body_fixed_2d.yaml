# A fixed box held in the hydrostatic tank of hydrostatic_2d.yaml: 0.1 m x 0.05 m, centre at
# 0.125 m depth. Check: the force of Eq 22 is the buoyancy rho g V = 49.05 N per metre of depth.
#   build/mrmps cases/body_fixed_2d.yaml output.dir=runs/body_fixed_2d
#   PYTHONPATH=scripts /usr/bin/python3 tests/check_series.py buoyancy runs/body_fixed_2d --body box --volume 0.005 --from 0.1
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: [0.0, -9.81]
particles:
  spacing: 0.005
geometry:
  tank: {min: [0.0, 0.0], max: [0.4, 0.4]}
  fluid:
    - {min: [0.0, 0.0], max: [0.4, 0.3]}
bodies:
  - {name: box, shape: box, min: [0.15, 0.15], max: [0.25, 0.20], density: 1000, motion: fixed}
probes:
  - {name: above, position: [0.2, 0.21]}
  - {name: below, position: [0.2, 0.14]}
time:
  end: 0.3
output:
  interval: 0.05
