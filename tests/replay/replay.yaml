# Perception on the simulator, recording its inputs and outputs for the replay test.
scenario: ../../configs/scenarios/fig2.yaml
providers:
  CameraMatrix: CameraMatrixProvider
  ColorTable: ColorTableProvider
  ColorScanlines: ColorScanlineProvider
  FieldBoundary: FieldBoundaryProvider
  ObstaclePercept: ObstaclePerceptor
  BallPercept: BallPerceptor
  LandmarkPercept: LandmarkPerceptor
log: [FrameInfo, CameraImage, CameraInfo, JointAngles, InertialData, OdometryData, FieldDimensions, RobotDescription,
      CameraMatrix, ObstaclePercept, BallPercept, LandmarkPercept]
