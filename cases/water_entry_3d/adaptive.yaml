# 3D water entry of a horizontal circular cylinder (seed paper section 4.3; Greenhow & Lin
# 1983) with adaptive resolution: the set-up of multi.yaml (read its header: tank, cylinder,
# free fall to the impact at t0 = 0.301 s) with refinement regions in place of its zones.
# The finest spacing (0.005 m, the paper's) follows the cylinder: a box 0.05 m beyond the
# cylinder on every side moves with it, so the water splits as the cylinder reaches it and
# merges back two coarse spacings after the cylinder has passed (docs/numerics.md, "Adaptive
# resolution"). multi.yaml keeps a fixed fine box x 0.40-0.60, z 0.20-0.92 instead.
# Regions (the finest containing a point wins):
#   fine 0.005:   the box around the cylinder, moving with it;
#   medium 0.01:  x 0.20-0.80 from the floor up (multi.yaml's medium zone, extended to the floor:
#                 fine water pushed below the cylinder's region then meets a 0.01 m floor, not
#                 a 0.02 m one; with a 0.02 m floor it blew up at 0.434 s, docs/validation.md);
#   coarse 0.02:  the rest.
#   scripts/validate_water_entry cases/water_entry_3d/adaptive.yaml --np 2
dimension: 3
fluid:
  density: 1000.0
  viscosity: 1.01e-6
  gravity: [0.0, 0.0, -9.81]
particles:
  spacing: 0.02
resolution:
  refinement:
    - {body: cylinder, margin: 0.05, spacing: 0.005}
    - {min: [0.20, 0.0, 0.0], max: [0.80, 0.12, 0.92], spacing: 0.01}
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
checkpoint:
  wall_interval: 600
petsc:
  pressure_ksp_rtol: 1.0e-8
