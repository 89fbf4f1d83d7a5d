# Table II scene variant "ball-off" on the calibrated robot: the ball off the centre at (0.8, 0.6), the same 4 x 2.4 m loop. The three columns as in
# configs/experiments/gaze-coverage-calibrated.yaml (PaperActiveGaze: fovea's additions off).
# Schema: docs/experiments.md.
description: "Table II on the calibrated robot, scene ball-off: the paper's active gaze, fovea's, look-at-ball"
report: gaze-coverage
pipeline: pipelines/gaze-coverage.yaml
seeds: 3
duration: 120.0
metrics: [ballValidity, ballValidityRaw, fieldObserved, frontObserved, frontObservable, localization.positionRmse]
variants:
  - name: PaperActiveGaze
    providers: { HeadMotionRequest: ActiveGazeControl }
    parameters:
      EntropyMapProvider: { pathGain: 0.0, ballAgeFull: 0.0, ballMinWeight: 0.0, weightFloor: 0.0, panSectorWidth: 0.0, lineFeatureGain: 0.0 }
      ActiveGazeControl: { maxViewDistance: 5.0, minHoldTime: 0.0, switchMargin: 0.0, maxHoldTime: 0.0 }
      TrajectoryWalker: { x: [2.0, 2.0, -2.0, -2.0], y: [-1.2, 1.2, 1.2, -1.2], face: [0.8, 0.6] }
      SelfLocator: { startPose: [-2.0, -1.2, 0.571] }
    scenario: { file: ../scenarios/gaze-coverage-calibrated-ball-off.yaml }
  - name: ActiveGazeControl
    providers: { HeadMotionRequest: ActiveGazeControl }
    parameters:
      TrajectoryWalker: { x: [2.0, 2.0, -2.0, -2.0], y: [-1.2, 1.2, 1.2, -1.2], face: [0.8, 0.6] }
      SelfLocator: { startPose: [-2.0, -1.2, 0.571] }
    scenario: { file: ../scenarios/gaze-coverage-calibrated-ball-off.yaml }
  - name: LookAtBall
    providers: { HeadMotionRequest: LookAtBall }
    parameters:
      TrajectoryWalker: { x: [2.0, 2.0, -2.0, -2.0], y: [-1.2, 1.2, 1.2, -1.2], face: [0.8, 0.6] }
      SelfLocator: { startPose: [-2.0, -1.2, 0.571] }
    scenario: { file: ../scenarios/gaze-coverage-calibrated-ball-off.yaml }
