# Table I experiment (fovea experiment obstacle-accuracy; docs/evaluation.md): the real pipeline on
# rendered images, the grid map (vision + static layers, fused) beside the sector baseline, scored
# by the Evaluator every 500 ms. The experiment moves the pole per distance and, when SelfLocator
# is not installed, replaces the RobotPose provider by the true pose ("known pose" mode).
scenario: ../scenarios/obstacle-accuracy.yaml
providers:
  CameraMatrix: CameraMatrixProvider
  ColorTable: ColorTableProvider
  ColorScanlines: ColorScanlineProvider
  ObstaclePercept: ObstaclePerceptor
  BallPercept: BallPerceptor
  LandmarkPercept: LandmarkPerceptor
  RobotPose: SelfLocator
  VisionObstacleLayer: VisionObstacleMapper
  StaticObstacleLayer: StaticObstacleMapper
  ObstacleMap: ObstacleMapFusion
  SectorObstacleModel: SectorObstacleModel
  EvaluationMetrics: Evaluator
parameters:
  # The maps need a few seconds to converge and the localization to settle.
  Evaluator: { warmup: 5.0, sampleInterval: 0.5 }
  # The robot is placed at its start position, as before a kick-off: localization tracks from
  # there (the paper maps "with known poses", taking the localization's estimate for granted).
  SelfLocator: { startPose: [-1.5, 0.0, 0.0] }
