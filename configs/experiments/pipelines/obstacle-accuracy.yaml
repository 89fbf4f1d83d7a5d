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
  # The paper's baseline ("a simple robot centric obstacle model", "sector-based") reports the pole
  # in all three of Table I's experiments, so its range reached the farthest; B-Human's 2.7 m (the
  # module's default, an SPL model of 2013) is not the paper's and ends before the 3 m pole. Here
  # the model covers the field as the grid does: no two points of the paper's 6 x 4 m field lie
  # farther apart than its diagonal, 7.2 m (docs/experiments.md "Table I").
  SectorObstacleModel: { maxDistance: 7.2 }
