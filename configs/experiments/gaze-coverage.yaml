# Table II experiment (fovea experiment gaze-coverage, docs/gaze.md): the default pipeline on the
# gaze-coverage scenario, the robot walking a loop 0.8 m inside the field's lines. The experiment
# swaps HeadMotionRequest between ActiveGazeControl, LookAtBall and ScanPattern.
extends: ../default.yaml
scenario: ../scenarios/gaze-coverage.yaml
providers:
  WalkRequest: TrajectoryWalker
parameters:
  TrajectoryWalker:
    x: [2.0, 2.0, -2.0, -2.0]
    y: [-1.2, 1.2, 1.2, -1.2]
    speed: 0.2
  RoleProvider: { initialRole: striker }
  # The robot is placed at the loop's start, as robots are placed on the field before a match:
  # the experiment measures gaze, not global localization (SelfLocator's own tests cover that).
  SelfLocator: { startPose: [-2.0, -1.2, 0.0], startDeviation: [0.1, 0.1, 0.1] }
