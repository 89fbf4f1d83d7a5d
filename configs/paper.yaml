# The paper's full pipeline (docs/gaze.md, shared/DESIGN.md "Data flow"): perception, localization,
# ball filter, team communication, the layered occupancy grid, the entropy map and active gaze
# control, on the Fig. 2 scene. Overlays swap the head behaviour: look-at-ball.yaml, scan-pattern.yaml.
scenario: scenarios/fig2.yaml
cycleTime: 0.033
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
  # separateLayers: a post's cells never join the vision evidence of a robot beside it; coreDepth:
  # a region is split by its occupancy maxima, so that two robots whose stamps touch are listed
  # apart (docs/mapping.md "Neighbours listed apart"). coreDepth fitted on seed 1 of the map-quality
  # scenes (docs/experiments.md).
  ObstacleMapFusion: { layers: [VisionObstacleLayer, StaticObstacleLayer, TeammateObstacleLayer], separateLayers: [StaticObstacleLayer], coreDepth: 0.08 }
  # Per-cell forgetting (docs/mapping.md "Map quality"): with unlimited evidence a cell seen free
  # for seconds cannot turn occupied while a robot walks over it (the walking-robot scene's walker
  # was mapped in 0 % of cycles). Fitted on walking-robot and fig2, seed 1, looking at the map
  # precision/recall and trail: 10 maps the walker (robot recall 0.00 -> 0.85), 5 clears no faster
  # and 30 maps it in 20 % of cycles. Pipelines that extend this one inherit it (Table II's active gaze
  # column moved by at most 0.6 points: docs/experiments.md).
  VisionObstacleMapper: { evidenceLimit: 10 }
  RoleProvider: { initialRole: striker }
  # The Fig. 3 (b) debug image (scan grid, free samples, obstacle points in red) for --snapshots;
  # it costs about 0.3 ms per cycle, switch it off on a robot.
  VisionDebugImageProvider: { debugImage: true }
  # The simulated robots share this host: team messages go to the loopback broadcast address,
  # never onto a real network. On a robot, use its interface's broadcast address.
  # Without a `port` here, each simulation gives its robots a free port of their own, so that
  # runs side by side on one host never hear each other.
  TeamCommunication: { bindAddress: 127.255.255.255, destinationAddress: 127.255.255.255, teamNumber: 1 }
