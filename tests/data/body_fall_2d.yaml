# A box falling in air above the water of a shallow tank (tests: free fall of the body
# integrator). Fixed dt, so the discrete solution is z_n = z0 + n dt v0 - g dt^2 n (n+1) / 2.
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: [0.0, -9.81]
particles:
  spacing: 0.01
geometry:
  tank: {min: [0.0, 0.0], max: [0.4, 0.4]}
  fluid:
    - {min: [0.0, 0.0], max: [0.4, 0.1]}
bodies:
  - {name: B, shape: box, min: [0.16, 0.66], max: [0.24, 0.72], density: 500, velocity: 0.5}
time:
  end: 0.2
  dt: 0.001
output:
  interval: 0.1
