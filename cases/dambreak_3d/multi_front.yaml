# 3D dam break of the seed paper (section 4.2), the MARIN set-up of Buchner (2002), as
# multi.yaml (read its header: tank, probes, periodic slice, zones) with one more fine zone:
# the column's front strip x 0.96-1.2 m over its whole height at 0.01 m. The water that runs
# up the far wall past P2 starts there, at every height of the column (particle ids traced
# back from P2 at tau 4.7-5.7; docs/validation.md, "P2 and the zones"). In
# multi.yaml most of that strip is 0.02 or 0.04 m.
#   scripts/validate_dambreak_3d cases/dambreak_3d/multi_front.yaml --np 2
dimension: 3
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: [0.0, 0.0, -9.81]
particles:
  spacing: 0.04
resolution:
  zones:
    - {min: [0.96, 0.0, 0.0], max: [1.2, 0.16, 0.6], spacing: 0.01}   # the column's front strip, full height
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
