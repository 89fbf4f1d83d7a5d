# Line-based localization experiment on the 2024 field (fovea experiment localization-2024,
# docs/localization.md): the default pipeline on configs/scenarios/localization-2024.yaml, the robot
# walking a figure eight in the direction of travel. The experiment swaps HeadMotionRequest between
# ActiveGazeControl, LookAtBall and ScanPattern, and the scene.
extends: ../../paper.yaml
scenario: ../../scenarios/localization-2024.yaml
providers:
  WalkRequest: TrajectoryWalker
parameters:
  TrajectoryWalker:
    x: [0.0, 3.0, 3.0, 0.0, -3.0, -3.0]
    y: [0.0, 2.0, -2.0, 0.0, 2.0, -2.0]
    speed: 0.2
  RoleProvider: { initialRole: striker }
  # The robot is placed at its start as robots are placed before a match: the known start
  # placement is what tells the two halves of a white-goal field apart (docs/localization.md).
  SelfLocator: { startPose: [-3.0, -2.0, 0.588], startDeviation: [0.1, 0.1, 0.1] }
