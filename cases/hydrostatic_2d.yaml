# Hydrostatic tank, 2D: water 0.3 m deep at rest in a tank 0.4 m wide.
# Check: after 1 s, p = rho g (H - y) with the bottom pressure within 2%, and calm particles.
#   scripts/run cases/hydrostatic_2d.yaml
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
time:
  end: 1.0
output:
  interval: 0.1
# Pressure probes (series.h5): mid depth, near the bottom, and on the floor (a wall face).
probes:
  - {name: mid, position: [0.2, 0.15]}
  - {name: bottom, position: [0.2, 0.0125]}
  - {name: floor, position: [0.2, 0.0]}
