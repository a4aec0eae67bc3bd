dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: [0.0, -9.81]
particles:
  # spacing
  spacing: 0.01
geometry:
  tank: {min: [0.0, 0.0], max: [0.4, 0.4]}
  fluid:
    # the water
    - {min: [0.0, 0.0], max: [0.4, 0.3]}
time:
  ednd: 1.0

  end: 1.0
