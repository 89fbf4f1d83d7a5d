# A short evaluated run for the report tests: the ball chain with look-at-ball on the Fig. 2 scene,
# RobotPose from the true pose (GroundTruthPose) to keep it cheap, and the Evaluator scoring from
# 0.5 s on, so that a 45-cycle run has metrics.
scenario: ../../configs/scenarios/fig2.yaml
providers:
  CameraMatrix: CameraMatrixProvider
  ColorTable: ColorTableProvider
  ColorScanlines: ColorScanlineProvider
  FieldBoundary: FieldBoundaryProvider
  BallPercept: BallPerceptor
  RobotPose: GroundTruthPose
  BallModel: BallLocator
  HeadMotionRequest: LookAtBall
  HeadJointRequest: HeadMotionController
  EvaluationMetrics: Evaluator
parameters:
  Evaluator: { warmup: 0.5 }
