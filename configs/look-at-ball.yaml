# Baseline head behaviour of Table II: look at the ball, sweep to search while the ball model is
# invalid. Everything else is the default pipeline.
extends: paper.yaml
providers:
  HeadMotionRequest: LookAtBall
parameters:
  LookAtBall: { searchPanSpeed: 1.5, searchTilt: 0.35 }
