# Table II scene variant "small-loop" on the calibrated robot: a 3 x 2 m loop round the ball at the centre. The three columns as in
# configs/experiments/gaze-coverage-calibrated.yaml (PaperActiveGaze: fovea's additions off).
# Schema: docs/experiments.md.
description: "Table II on the calibrated robot, scene small-loop: the paper's active gaze, fovea's, look-at-ball"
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
      TrajectoryWalker: { x: [1.5, 1.5, -1.5, -1.5], y: [-1.0, 1.0, 1.0, -1.0] }
      SelfLocator: { startPose: [-1.5, -1.0, 0.588] }
    scenario: { file: ../scenarios/gaze-coverage-calibrated-small-loop.yaml }
  - name: ActiveGazeControl
    providers: { HeadMotionRequest: ActiveGazeControl }
    parameters:
      TrajectoryWalker: { x: [1.5, 1.5, -1.5, -1.5], y: [-1.0, 1.0, 1.0, -1.0] }
      SelfLocator: { startPose: [-1.5, -1.0, 0.588] }
    scenario: { file: ../scenarios/gaze-coverage-calibrated-small-loop.yaml }
  - name: LookAtBall
    providers: { HeadMotionRequest: LookAtBall }
    parameters:
      TrajectoryWalker: { x: [1.5, 1.5, -1.5, -1.5], y: [-1.0, 1.0, 1.0, -1.0] }
      SelfLocator: { startPose: [-1.5, -1.0, 0.588] }
    scenario: { file: ../scenarios/gaze-coverage-calibrated-small-loop.yaml }
