# The SDK example in a pipeline: the static layer plus the out-of-tree keep-out layer, fused.
scenario: ../../configs/scenarios/fig2.yaml
providers:
  StaticObstacleLayer: StaticObstacleMapper
  KeepOutLayer: KeepOutZoneSource
  ObstacleMap: ObstacleMapFusion
  ObstacleList: ObstacleMapFusion
parameters:
  ObstacleMapFusion:
    layers: [StaticObstacleLayer, KeepOutLayer]
  KeepOutZoneSource:
    zones:
      handler: [1.0, -1.0, 0.3]
