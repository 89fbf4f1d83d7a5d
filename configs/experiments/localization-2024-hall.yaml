# Line-based self-localization on the 2024 field under the sports hall's light
# (configs/scenarios/kidsize-2024-hall.yaml: daylight through windows, turning shadows, a colour
# cast, walls, doors and people beyond the carpet): the localization-2024 experiment's six
# variants, the same scenes lit as the hall. Target (issue 15): position RMSE below 0.08 m and
# heading RMSE below 0.05 rad for every policy, flat light and hall lighting. Schema:
# docs/experiments.md.
description: "Line-based localization on the 9 x 6 m field in a sports hall: the localization-2024 variants, hall-lit"
report: gaze-coverage
pipeline: pipelines/localization-2024.yaml
seeds: 5
duration: 120.0
metrics: [localization.positionRmse, localization.headingRmse, localization.lostShare, ballValidity, fieldObserved]
variants:
  - name: ActiveGazeControl-hall
    providers: { HeadMotionRequest: ActiveGazeControl }
    scenario: { lighting: ../scenarios/kidsize-2024-hall.yaml }
  - name: LookAtBall-hall
    providers: { HeadMotionRequest: LookAtBall }
    scenario: { lighting: ../scenarios/kidsize-2024-hall.yaml }
  - name: ScanPattern-hall
    providers: { HeadMotionRequest: ScanPattern }
    scenario: { lighting: ../scenarios/kidsize-2024-hall.yaml }
  - name: ActiveGazeControl-wing-hall
    providers: { HeadMotionRequest: ActiveGazeControl }
    parameters:
      TrajectoryWalker: { x: [-1.0, 2.5, 3.6, 2.5, -1.0, -3.5], y: [2.3, 2.3, 0.0, -2.3, -2.3, 0.0] }
      SelfLocator: { startPose: [-3.5, 0.0, 0.0] }
    scenario: { file: ../scenarios/localization-2024-wing.yaml, lighting: ../scenarios/kidsize-2024-hall.yaml }
  - name: LookAtBall-wing-hall
    providers: { HeadMotionRequest: LookAtBall }
    parameters:
      TrajectoryWalker: { x: [-1.0, 2.5, 3.6, 2.5, -1.0, -3.5], y: [2.3, 2.3, 0.0, -2.3, -2.3, 0.0] }
      SelfLocator: { startPose: [-3.5, 0.0, 0.0] }
    scenario: { file: ../scenarios/localization-2024-wing.yaml, lighting: ../scenarios/kidsize-2024-hall.yaml }
  - name: ScanPattern-wing-hall
    providers: { HeadMotionRequest: ScanPattern }
    parameters:
      TrajectoryWalker: { x: [-1.0, 2.5, 3.6, 2.5, -1.0, -3.5], y: [2.3, 2.3, 0.0, -2.3, -2.3, 0.0] }
      SelfLocator: { startPose: [-3.5, 0.0, 0.0] }
    scenario: { file: ../scenarios/localization-2024-wing.yaml, lighting: ../scenarios/kidsize-2024-hall.yaml }
