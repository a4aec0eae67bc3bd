# The MARIN dam break of Buchner (2002) in 2D with the zones of multi.yaml: the x-z plane of
# multi.yaml as x-y (tank 3.20 m, as multi.yaml's lattice of 0.04 m needs; column 1.2 x 0.6 m;
# P1 and P2 on the far wall at 0.16 m and 0.584 m). Levels 0.01 (column foot, floor layer on
# the front's path, the far-wall region), 0.02 (the lowest 0.24 m) and 0.04 (the rest): 2,868
# particles, 43 core-s to 1.6 s on 1 rank. It separates what the 3D slice adds to the zone
# layout of the paper from what the zones do in the plane (docs/validation.md, "Energy").
#   scripts/validate_dambreak_3d cases/dambreak_3d/plane_multi_2d.yaml --np 1
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: [0.0, -9.81]
particles:
  spacing: 0.04
resolution:
  zones:
    - {min: [0.64, 0.0], max: [1.2, 0.16], spacing: 0.01}
    - {min: [2.88, 0.0], max: [3.2, 0.72], spacing: 0.01}
    - {min: [0.64, 0.0], max: [3.2, 0.04], spacing: 0.01}
    - {min: [0.0, 0.0], max: [3.2, 0.24], spacing: 0.02}
geometry:
  tank: {min: [0.0, 0.0], max: [3.2, 0.96]}
  headroom: 1.92   # the run-up jet on the far wall throws droplets above 1.9 m
  fluid:
    - {min: [0.0, 0.0], max: [1.2, 0.6]}
probes:
  - {name: P1, position: [3.2, 0.16]}
  - {name: P2, position: [3.2, 0.584]}
series:
  interval: 0.0005
  reference_height: 0.6
time:
  end: 1.6
output:
  interval: 0.02
petsc:
  pressure_ksp_rtol: 1.0e-8
