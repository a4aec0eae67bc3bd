# 3D dam break of the seed paper (section 4.2), the MARIN set-up of Buchner (2002): water
# column H = 0.6 m high, 1.2 m long, against the left wall; pressure probes P1 and P2 on the
# far wall at 0.16 m and 0.584 m above the floor (../shared/validation/, SOURCES.md).
# Uniform 0.02 m: multi.yaml without its zones, to set the multi-resolution zones apart
# from the 3D method (docs/validation.md, 3D dam break).
# Tank 3.20 m long (MARIN: 3.22 m; shortened by 0.02 m so that its length is a multiple of
# the 0.04 m of multi.yaml: the water travels 2.00 m instead of 2.02 m to the far wall),
# 0.16 m wide (a slice: the experiment is two-dimensional in the mean, and 0.16 m keeps the
# side walls' share of particles small enough for 2 cores), 0.96 m high (open top).
#   scripts/validate_dambreak_3d cases/dambreak_3d/uniform_002.yaml
dimension: 3
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: [0.0, 0.0, -9.81]
particles:
  spacing: 0.02
geometry:
  tank: {min: [0.0, 0.0, 0.0], max: [3.2, 0.16, 0.96]}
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
