# The default pipeline with the shared obstacle layer (docs/mapping.md "Shared layer"): teammates'
# reported obstacles (the standard message's `others`) as a fourth layer of the fusion.
extends: paper.yaml
providers:
  SharedObstacleLayer: SharedObstacleMapper
parameters:
  ObstacleMapFusion: { layers: [VisionObstacleLayer, StaticObstacleLayer, TeammateObstacleLayer, SharedObstacleLayer] }
