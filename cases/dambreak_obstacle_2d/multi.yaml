# 2D dam break with an obstacle on the floor (Koshizuka, Tamako & Oka 1995; the seed paper's
# section 4.1): water column 0.146 m x 0.292 m at the left wall of a tank 0.584 m long,
# obstacle 0.024 m x 0.048 m on the floor from x = 0.292 m (../shared/validation/GEOMETRY.md).
# Multi-MPS: 0.002 / 0.004 / 0.008 m. Sizes travel with the particles, so the fine zone is
# where the particles of the surge front and of the jet start: in Uni-Fine, every fluid
# particle past the obstacle at 0.2 s started in the column's front slab x > 0.129 m, below
# 0.18 m (docs/validation.md). Fine (0.002): that slab (0.128-0.152 x 0-0.168), the floor
# along the front's path to the obstacle (0.128-0.376 x 0-0.024) and a box around the
# obstacle (0.248-0.376 x 0-0.104); medium (0.004) up to 0.144 m; coarse (0.008) above.
# Zones are listed first match first; their faces lie on the 0.008 lattice.
# docs/validation.md has the figure of the sizes. Compared with uni_fine.yaml and
# uni_coarse.yaml by
#   scripts/validate_obstacle_2d
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: [0.0, -9.81]
particles:
  spacing: 0.008
resolution:
  zones:
    - {min: [0.128, 0.0], max: [0.152, 0.168], spacing: 0.002}
    - {min: [0.248, 0.0], max: [0.376, 0.104], spacing: 0.002}
    - {min: [0.128, 0.0], max: [0.376, 0.024], spacing: 0.002}
    - {min: [0.0, 0.0], max: [0.584, 0.144], spacing: 0.004}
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
