# The Table I pipeline (configs/experiments/obstacle-accuracy.yaml; docs/evaluation.md): the real
# pipeline on rendered images, the grid map (vision + static layers, fused) beside the sector
# baseline, scored by the Evaluator every 500 ms, the robot walking in place with its head still
# (each variant sets FixedHead.distance to the pole's). `--pose known` makes GroundTruthPose the
# RobotPose provider: the paper's "known poses", labelled ground truth in the results.
scenario: ../../scenarios/obstacle-accuracy.yaml
providers:
  CameraMatrix: CameraMatrixProvider
  ColorTable: ColorTableProvider
  ColorScanlines: ColorScanlineProvider
  FieldBoundary: FieldBoundaryProvider
  ObstaclePercept: ObstaclePerceptor
  BallPercept: BallPerceptor
  LandmarkPercept: LandmarkPerceptor
  LinePercept: LinePerceptor
  RobotPose: SelfLocator
  VisionObstacleLayer: VisionObstacleMapper
  StaticObstacleLayer: StaticObstacleMapper
  ObstacleMap: ObstacleMapFusion
  SectorObstacleModel: SectorObstacleModel
  EvaluationMetrics: Evaluator
  HeadJointRequest: FixedHead
  WalkRequest: WalkInPlace
parameters:
  # The maps need a few seconds to converge and the localization to settle.
  # The pole is the scenario's only obstacle: GroundTruth names it obstacle0.
  Evaluator: { warmup: 5.0, sampleInterval: 0.5, errorTarget: obstacle0 }
  # The robot is placed at its start position, as before a kick-off: localization tracks from
  # there (the paper maps "with known poses", taking the localization's estimate for granted).
  SelfLocator: { startPose: [-1.5, 0.0, 0.0] }
