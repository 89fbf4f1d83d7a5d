# The figures of `fovea run --snapshots` on the Fig. 2 scene: perception with its debug image,
# localization, the ball filter and the vision and static layers fused (no teammate layer, so
# that panel (c) shows its "no provider" state).
scenario: ../../configs/scenarios/fig2.yaml
providers:
  CameraMatrix: CameraMatrixProvider
  ColorTable: ColorTableProvider
  ColorScanlines: ColorScanlineProvider
  FieldBoundary: FieldBoundaryProvider
  ObstaclePercept: ObstaclePerceptor
  BallPercept: BallPerceptor
  LandmarkPercept: LandmarkPerceptor
  LinePercept: LinePerceptor
  VisionDebugImage: VisionDebugImageProvider
  RobotPose: SelfLocator
  BallModel: BallLocator
  VisionObstacleLayer: VisionObstacleMapper
  StaticObstacleLayer: StaticObstacleMapper
  ObstacleMap: ObstacleMapFusion
parameters:
  VisionDebugImageProvider: { debugImage: true }
  ObstacleMapFusion: { layers: [VisionObstacleLayer, StaticObstacleLayer] }
