# Table II (paper VII-C, docs/gaze.md): ball model validity, field and front coverage of active
# gaze, look-at-ball and the scan pattern, the robot walking a loop round the ball. A run is 120 s:
# the 10 s the Evaluator skips, then about one loop. Schema: docs/experiments.md.
description: "Table II: observation coverage of active gaze, look-at-ball and scan pattern"
report: gaze-coverage
pipeline: pipelines/gaze-coverage.yaml
seeds: 3
duration: 120.0
metrics: [ballValidity, ballValidityRaw, fieldObserved, frontObserved, frontObservable, localization.positionRmse]
variants:
  # reference: the paper's Table II, %.
  - name: ActiveGazeControl
    providers: { HeadMotionRequest: ActiveGazeControl }
    reference: { ballValidity: 79.96, fieldObserved: 75.31, frontObserved: 100.00 }
  - name: LookAtBall
    providers: { HeadMotionRequest: LookAtBall }
    reference: { ballValidity: 97.01, fieldObserved: 53.33, frontObserved: 45.02 }
  - name: ScanPattern
    providers: { HeadMotionRequest: ScanPattern }
