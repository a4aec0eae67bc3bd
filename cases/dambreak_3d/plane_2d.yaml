# The MARIN dam break of Buchner (2002) in 2D: the set-up of multi.yaml and coarse.yaml in
# the vertical plane (the experiment is two-dimensional in the mean; the data in
# ../shared/validation/ are the 2D series). Water column H = 0.6 m high, 1.2 m long, against
# the left wall of a tank 3.22 m long (MARIN's length: a uniform 0.01 m lattice needs no
# shortening); pressure probes P1 and P2 on the far wall at 0.16 m and 0.584 m above the floor.
# Uniform 0.01 m, the finest spacing of multi.yaml: 7,200 fluid particles. It separates what
# the 3D slice adds (side walls, coarse zones) from what the method does in the plane.
#   scripts/validate_dambreak_3d cases/dambreak_3d/plane_2d.yaml
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: [0.0, -9.81]
particles:
  spacing: 0.01
geometry:
  tank: {min: [0.0, 0.0], max: [3.22, 1.0]}
  headroom: 1.92   # the run-up jet on the far wall throws droplets above 1.9 m
  fluid:
    - {min: [0.0, 0.0], max: [1.2, 0.6]}
probes:
  - {name: P1, position: [3.22, 0.16]}
  - {name: P2, position: [3.22, 0.584]}
series:
  interval: 0.0005
  reference_height: 0.6
time:
  end: 1.6
output:
  interval: 0.02
petsc:
  pressure_ksp_rtol: 1.0e-8
