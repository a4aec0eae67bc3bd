# 2D dam break with an obstacle on the floor (Koshizuka, Tamako & Oka 1995; the seed paper's
# section 4.1): water column 0.146 m x 0.292 m at the left wall of a tank 0.584 m long,
# obstacle 0.024 m x 0.048 m on the floor from x = 0.292 m (../shared/validation/GEOMETRY.md).
# Uni-Fine: one resolution, l0 = 0.002 m. Compared with uni_coarse.yaml and multi.yaml by
#   scripts/validate_obstacle_2d
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: [0.0, -9.81]
particles:
  spacing: 0.002
geometry:
  tank: {min: [0.0, 0.0], max: [0.584, 0.584]}
  fluid:
    - {min: [0.0, 0.0], max: [0.146, 0.292]}
  obstacles:
    - {min: [0.292, 0.0], max: [0.316, 0.048]}
time:
  end: 0.3
output:
  interval: 0.01
petsc:
  pressure_ksp_rtol: 1.0e-8
