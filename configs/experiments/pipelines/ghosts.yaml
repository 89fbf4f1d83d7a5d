# The ghost experiment's pipeline (configs/experiments/ghosts.yaml): Table I's, on a scenario where
# the pole crosses the view 1.5 m ahead; the head looks 1.5 m ahead and turns 2 rad to the right
# (away from where the pole stops) at 22 s, standing still throughout. The Evaluator follows the
# pole's cells in VisionObstacleLayer (its ghost metric, docs/experiments.md).
extends: obstacle-accuracy.yaml
scenario: ../../scenarios/ghosts.yaml
providers:
  WalkRequest: off
parameters:
  FixedHead: { distance: 1.5, awayAt: 22.0, awayPan: -2.0 }
  Evaluator: { ghostTarget: obstacle0, ghostAwayAt: 22.0 }
