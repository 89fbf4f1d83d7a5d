# Perception on the simulator, recording its inputs and outputs for the replay test.
scenario: ../../configs/scenarios/fig2.yaml
providers:
  CameraMatrix: CameraMatrixProvider
  ObstaclePercept: ScanlineVision
  BallPercept: ScanlineVision
  LandmarkPercept: ScanlineVision
log: [FrameInfo, CameraImage, CameraInfo, JointAngles, InertialData, OdometryData, FieldDimensions, RobotDescription,
      CameraMatrix, ObstaclePercept, BallPercept, LandmarkPercept]
