# 3D dam break of the seed paper (section 4.2), the MARIN set-up of Buchner (2002): water
# column H = 0.6 m high, 1.2 m long, against the left wall; pressure probes P1 and P2 on the
# far wall at 0.16 m and 0.584 m above the floor (../shared/validation/, SOURCES.md).
# Multi-MPS 0.01 / 0.02 / 0.04 m.
# Tank 3.20 m long (MARIN: 3.22 m; shortened by 0.02 m so that its length is a multiple of
# the coarsest spacing 0.04 m: the water travels 2.00 m instead of 2.02 m to the far wall),
# 0.96 m high (open top), and a 0.16 m slice of MARIN's 1 m wide tank, periodic across
# (geometry.periodic: [y], no side walls): the probes sit on the centre line of a wide tank,
# where the flow is two-dimensional in the mean, and side walls at 0.16 m cost the run-up to
# P2 (docs/validation.md, "Periodic sides"). The walled slice (tank side walls at 0.16 m) is
# `geometry.periodic=[]` on the command line.
# Zones (first match wins; faces on the 0.04 lattice):
#   fine 0.01: the lower front of the column (x 0.64-1.2, z < 0.16), where the surge front
#              comes from, and the far-wall region the front runs up (x > 2.88, z < 0.72);
#   fine 0.01: the floor layer z < 0.04 from x = 0.64 to the far wall, so that the floor and
#              the lowest side walls under the front's path are fine too (fine fluid over
#              coarser walls leaked through them: docs/validation.md, 3D dam break);
#   medium 0.02: the floor strip z < 0.24 over the whole length;
#   coarse 0.04: the rest.
#   scripts/validate_dambreak_3d cases/dambreak_3d/multi.yaml
dimension: 3
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: [0.0, 0.0, -9.81]
particles:
  spacing: 0.04
resolution:
  zones:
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
petsc:
  pressure_ksp_rtol: 1.0e-8
