# Baseline head behaviour: a fixed pan/tilt sweep, blind to what the models need.
extends: paper.yaml
providers:
  HeadMotionRequest: ScanPattern
parameters:
  ScanPattern:
    pan: [1.6, 0.0, -1.6, -1.6, 0.0, 1.6]
    tilt: [0.25, 0.25, 0.25, 0.7, 0.7, 0.7]
    speed: 3.0
    dwellTime: 0.2
