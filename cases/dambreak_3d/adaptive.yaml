# 3D dam break of the seed paper (section 4.2, MARIN, Buchner 2002) with adaptive resolution:
# the set-up of multi.yaml (a 0.16 m periodic slice, probes P1 and P2 on the far wall), with
# refinement regions in place of its zones. The column starts coarse (0.04 m) but where a
# region covers it; water that enters a region splits to the region's spacing, and water
# that leaves one (by two coarse spacings) merges back (docs/numerics.md, "Adaptive
# resolution").
# Regions (the finest containing a point wins):
#   fine 0.01: the lower front of the column (x 0.64-1.2, z < 0.16), the floor layer z < 0.04
#              from x = 0.64 to the far wall, and the far-wall region the front runs up
#              (x > 2.88, z < 0.72), as the fine zones of multi.yaml;
#   medium 0.02: the floor strip z < 0.24 over the whole length;
#   coarse 0.04: the rest.
# In multi.yaml the water that reaches the far wall from higher up the column stays as coarse
# as it started; here it is refined on arrival, and the surge that leaves the floor layer
# merges back.
#   scripts/validate_dambreak_3d cases/dambreak_3d/adaptive.yaml --np 2
dimension: 3
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: [0.0, 0.0, -9.81]
particles:
  spacing: 0.04
resolution:
  refinement:
    - {min: [0.64, 0.0, 0.0], max: [1.2, 0.16, 0.16], spacing: 0.01}
    - {min: [2.88, 0.0, 0.0], max: [3.2, 0.16, 0.72], spacing: 0.01}
    - {min: [0.64, 0.0, 0.0], max: [3.2, 0.16, 0.04], spacing: 0.01}
    - {min: [0.0, 0.0, 0.0], max: [3.2, 0.16, 0.24], spacing: 0.02}
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [3.2, 0.16, 0.96]}
  periodic: [y]
  headroom: 1.92   # two tank heights: the run-up jet on the far wall throws droplets above 1.9 m
  fluid:
    - {min: [0.0, 0.0, 0.0], max: [1.2, 0.16, 0.6]}
probes:
  - {name: P1, position: [3.2, 0.08, 0.16]}
  - {name: P2, position: [3.2, 0.08, 0.584]}
series:
  interval: 0.0005
  reference_height: 0.6
time:
  end: 1.6
output:
  interval: 0.02
checkpoint:
  wall_interval: 600
petsc:
  pressure_ksp_rtol: 1.0e-8
