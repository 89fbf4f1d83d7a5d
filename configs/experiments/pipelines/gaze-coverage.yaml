# Table II experiment (fovea experiment gaze-coverage, docs/gaze.md): the default pipeline on the
# gaze-coverage scenario, the robot walking a loop 0.8 m inside the field's lines. The experiment
# swaps HeadMotionRequest between ActiveGazeControl, LookAtBall and ScanPattern.
extends: ../../paper.yaml
scenario: ../../scenarios/gaze-coverage.yaml
providers:
  WalkRequest: TrajectoryWalker
parameters:
  # Anticlockwise round the ball, keeping it in view: the body turns towards the ball by up to
  # 60 deg from the direction of travel (docs/experiments.md has the study that chose 60 deg; the
  # paper gives no trajectory).
  TrajectoryWalker:
    x: [2.0, 2.0, -2.0, -2.0]
    y: [-1.2, 1.2, 1.2, -1.2]
    speed: 0.2
    face: [0.0, 0.0]
    maxFaceOffset: 1.0472
  RoleProvider: { initialRole: striker }
  # The robot is placed at the loop's start, as robots are placed on the field before a match:
  # the experiment measures gaze, not global localization (SelfLocator's own tests cover that).
  SelfLocator: { startPose: [-2.0, -1.2, 0.5404], startDeviation: [0.1, 0.1, 0.1] }
