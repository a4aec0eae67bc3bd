# Hydrostatic tank with a refinement region, 2D: water 0.3 m deep at rest in a tank 0.4 m
# wide, coarse (0.01 m) but in a vertical band x 0.15-0.25 m across the middle, where the
# fluid splits to 0.005 m before the first step (docs/numerics.md, "Adaptive resolution").
# Check (tests/check_hydrostatic.py --jump 0.15 --jump 0.25): after 1 s the bottom pressure
# within 2% of rho g H, calm particles, and no pressure jump at the band's faces above 2% of
# rho g H.
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: [0.0, -9.81]
particles:
  spacing: 0.01
resolution:
  refinement:
    - {min: [0.15, 0.0], max: [0.25, 0.4], spacing: 0.005}
geometry:
  tank: {min: [0.0, 0.0], max: [0.4, 0.4]}
  fluid:
    - {min: [0.0, 0.0], max: [0.4, 0.3]}
time:
  end: 1.0
output:
  interval: 0.1
