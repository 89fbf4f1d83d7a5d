# The paper's full pipeline (docs/gaze.md, shared/DESIGN.md "Data flow"): perception, localization,
# ball filter, team communication, the layered occupancy grid, the entropy map and active gaze
# control, on the Fig. 2 scene. Overlays swap the head behaviour: look-at-ball.yaml, scan-pattern.yaml.
scenario: scenarios/fig2.yaml
cycleTime: 0.033
providers:
  CameraMatrix: CameraMatrixProvider
  ColorTable: ColorTableProvider
  ColorScanlines: ColorScanlineProvider
  ObstaclePercept: ObstaclePerceptor
  BallPercept: BallPerceptor
  LandmarkPercept: LandmarkPerceptor
  VisionDebugImage: VisionDebugImageProvider
  RobotPose: SelfLocator
  BallModel: BallLocator
  TeammateData: TeamCommunication
  VisionObstacleLayer: VisionObstacleMapper
  StaticObstacleLayer: StaticObstacleMapper
  TeammateObstacleLayer: TeammateObstacleMapper
  ObstacleMap: ObstacleMapFusion
  RobotRole: RoleProvider
  EntropyMap: EntropyMapProvider
  HeadMotionRequest: ActiveGazeControl
  HeadJointRequest: HeadMotionController
  EvaluationMetrics: Evaluator
parameters:
  ObstacleMapFusion: { layers: [VisionObstacleLayer, StaticObstacleLayer, TeammateObstacleLayer] }
  RoleProvider: { initialRole: striker }
  # The Fig. 3 (b) debug image (scan grid, free samples, obstacle points in red) for --snapshots;
  # it costs about 0.3 ms per cycle, switch it off on a robot.
  VisionDebugImageProvider: { debugImage: true }
  # The simulated robots share this host: team messages go to the loopback broadcast address,
  # never onto a real network. On a robot, use its interface's broadcast address.
  # Without a `port` here, each simulation gives its robots a free port of their own, so that
  # runs side by side on one host never hear each other.
  TeamCommunication: { bindAddress: 127.255.255.255, destinationAddress: 127.255.255.255, teamNumber: 1 }
