# 2D dam break with an obstacle (seed paper section 4.1) with adaptive resolution: the set-up
# of multi.yaml with refinement regions in place of its zones, and no fine zone in the column.
# The column starts medium (0.004 m) below 0.144 m and coarse (0.008 m) above; water splits
# to 0.002 m where it enters the front's path along the floor or the box around the obstacle,
# and merges back two coarse spacings after it leaves them (docs/numerics.md, "Adaptive
# resolution").
# Regions (the finest containing a point wins):
#   fine 0.002: the floor along the front's path (x 0.128-0.376, y < 0.024) and a box around
#               the obstacle (x 0.248-0.376, y < 0.104), as the fine zones of multi.yaml;
#   medium 0.004: y < 0.144 over the whole tank;
#   coarse 0.008: the rest.
#   scripts/validate_obstacle_2d     (Uni-Fine, Uni-Coarse, Multi and this case)
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: [0.0, -9.81]
particles:
  spacing: 0.008
resolution:
  refinement:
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
