# Momentum balance of a closed run (docs/numerics.md, "Momentum"): water in a
# cup made of three fixed boxes (their reactions are reported in series.h5, the tank walls'
# are not), a free box floating in it, the tank walls 0.05 m away. Eq 5's symmetric gradient
# with body_force.method: reaction, no collisions, no wall guard, no viscosity: fluid + free
# body momentum changes by gravity minus the cup's forces, to round-off
# (tests/check_momentum.py).
dimension: 2
fluid:
  density: 1000.0
  viscosity: 0.0
  gravity: [0.0, -9.81]
particles:
  spacing: 0.01
geometry:
  tank: {min: [0.0, 0.0], max: [0.4, 0.4]}
  fluid:
    - {min: [0.08, 0.08], max: [0.32, 0.2]}
bodies:
  - {name: floor, shape: box, min: [0.05, 0.05], max: [0.35, 0.08], motion: fixed, density: 1000}
  - {name: left, shape: box, min: [0.05, 0.08], max: [0.08, 0.25], motion: fixed, density: 1000}
  - {name: right, shape: box, min: [0.32, 0.08], max: [0.35, 0.25], motion: fixed, density: 1000}
  - {name: B, shape: box, min: [0.16, 0.12], max: [0.24, 0.16], density: 700, motion: vertical}
ppe:
  gradient: symmetric        # Eq 18 as written: the pairwise-conservative form
  gradient_correction: false
  gradient_reference: pressure
body_force:
  method: reaction
collision:
  enabled: false
  wall_guard: false
time:
  end: 1.0
  dt: 0.0005
  max_steps: 20
output:
  interval: 0
  every_steps: 1
