# time.end is given twice: the reader names both lines.
dimension: 2
particles: {spacing: 0.01}
geometry:
  tank: {min: [0, 0], max: [0.4, 0.4]}
  fluid: [{min: [0, 0], max: [0.2, 0.2]}]
time:
  end: 0.1
  end: 0.2
