# Line-based self-localization on the 2024 field (docs/localization.md): position and heading
# RMSE of active gaze, look-at-ball and the scan pattern on two scenes, the figure eight through
# the centre and the oval along the wings. A run is 120 s (the 10 s the Evaluator skips, then
# about one loop). Target (issue 15): position RMSE below 0.08 m and heading RMSE below 0.05 rad
# for every policy. Schema: docs/experiments.md.
description: "Line-based localization on the 9 x 6 m field: active gaze, look-at-ball, scan pattern on two loops"
report: gaze-coverage
pipeline: pipelines/localization-2024.yaml
seeds: 5
duration: 120.0
metrics: [localization.positionRmse, localization.headingRmse, localization.lostShare, ballValidity, fieldObserved]
variants:
  - name: ActiveGazeControl
    providers: { HeadMotionRequest: ActiveGazeControl }
  - name: LookAtBall
    providers: { HeadMotionRequest: LookAtBall }
  - name: ScanPattern
    providers: { HeadMotionRequest: ScanPattern }
  - name: ActiveGazeControl-wing
    providers: { HeadMotionRequest: ActiveGazeControl }
    parameters:
      TrajectoryWalker: { x: [-1.0, 2.5, 3.6, 2.5, -1.0, -3.5], y: [2.3, 2.3, 0.0, -2.3, -2.3, 0.0] }
      SelfLocator: { startPose: [-3.5, 0.0, 0.0] }
    scenario: { file: ../scenarios/localization-2024-wing.yaml }
  - name: LookAtBall-wing
    providers: { HeadMotionRequest: LookAtBall }
    parameters:
      TrajectoryWalker: { x: [-1.0, 2.5, 3.6, 2.5, -1.0, -3.5], y: [2.3, 2.3, 0.0, -2.3, -2.3, 0.0] }
      SelfLocator: { startPose: [-3.5, 0.0, 0.0] }
    scenario: { file: ../scenarios/localization-2024-wing.yaml }
  - name: ScanPattern-wing
    providers: { HeadMotionRequest: ScanPattern }
    parameters:
      TrajectoryWalker: { x: [-1.0, 2.5, 3.6, 2.5, -1.0, -3.5], y: [2.3, 2.3, 0.0, -2.3, -2.3, 0.0] }
      SelfLocator: { startPose: [-3.5, 0.0, 0.0] }
    scenario: { file: ../scenarios/localization-2024-wing.yaml }
