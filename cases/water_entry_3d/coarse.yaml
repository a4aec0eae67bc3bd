# 3D water entry of a horizontal circular cylinder (seed paper section 4.3; Greenhow & Lin
# 1983): D = 0.11 m, density 1000 kg/m^3 (neutrally buoyant; other densities by override,
# e.g. bodies.0.density=500), centre 0.5 m above the still water, released at rest.
# Free fall of 0.5 - 0.055 = 0.445 m brings the bottom to the water at t0 = 0.301 s with
# 2.955 m/s: the paper's impact time and speed. We model that free fall (no imposed entry
# speed), so the impact comes out of the run (docs/validation.md).
# Tank 1.0 m long, 0.12 m wide (the cylinder spans it from wall to wall: a 2D flow in a 3D
# solver), 0.6 m high; water 0.3 m deep. nu = 1.01e-6.
# Coarse: multi.yaml at twice the spacings, 0.01 / 0.02 / 0.04 m, for quick checks (first
# match wins, faces on the 0.04 lattice):
#   fine 0.01:    x 0.40-0.60, z 0.20-0.92 (the cylinder's path and the splash);
#   medium 0.02: x 0.00-1.00, z 0.12-0.92 (the whole free surface: 0.3 m is on the 0.02
#                 lattice, not on the 0.04 one, whose top particles would stick out 0.02 m);
#   coarse 0.04:  the rest, below z = 0.12.
#   scripts/validate_water_entry cases/water_entry_3d/coarse.yaml
dimension: 3
fluid:
  density: 1000.0
  viscosity: 1.01e-6
  gravity: [0.0, 0.0, -9.81]
particles:
  spacing: 0.04
resolution:
  zones:
    - {min: [0.40, 0.0, 0.20], max: [0.60, 0.12, 0.92], spacing: 0.01}
    - {min: [0.0, 0.0, 0.12], max: [1.0, 0.12, 0.92], spacing: 0.02}
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [1.0, 0.12, 0.6]}
  fluid:
    - {min: [0.0, 0.0, 0.0], max: [1.0, 0.12, 0.3]}
bodies:
  - {name: cylinder, shape: cylinder, centre: [0.5, 0.06, 0.8], radius: 0.055, density: 1000.0, motion: vertical}
series:
  interval: 0.0005
time:
  end: 0.45
output:
  interval: 0.01
petsc:
  pressure_ksp_rtol: 1.0e-8
