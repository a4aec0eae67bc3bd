# malformed: an unclosed flow sequence
dimension: 2
particles:
  spacing: 0.01
geometry:
  tank: {min: [0.0, 0.0], max: [0.4, 0.4
time:
  end: 1.0
