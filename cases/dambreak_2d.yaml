# 2D dam break of Koshizuka & Oka (1996): water column 0.146 m wide, 0.292 m high, at the
# left wall of a tank 0.584 m long. Surge front compared with Martin & Moyce (1952) and
# Koshizuka et al. (1995): scripts/dambreak_front.py runs/dambreak_2d
#   scripts/run cases/dambreak_2d.yaml
#   scripts/run cases/dambreak_2d.yaml particles.spacing=0.004 time.end=0.3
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
time:
  end: 0.4
output:
  interval: 0.01
petsc:
  pressure_ksp_rtol: 1.0e-8
