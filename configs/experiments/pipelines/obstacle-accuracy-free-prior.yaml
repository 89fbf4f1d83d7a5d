# Table I's pipeline with VisionObstacleMapper's free prior on (docs/mapping.md "One frame is no
# obstacle"): a cell seen black in one frame only is no obstacle. Off by default (docs/mapping.md
# "On the planner"); docs/experiments.md "Table I on the calibrated robot" gives Table I both ways:
#   fovea experiment run configs/experiments/obstacle-accuracy-calibrated.yaml \
#     --pipeline configs/experiments/pipelines/obstacle-accuracy-free-prior.yaml
extends: obstacle-accuracy.yaml
parameters:
  VisionObstacleMapper: { freePrior: 0.5 }
