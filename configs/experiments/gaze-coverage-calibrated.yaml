# Table II (paper VII-C) on the calibrated robot (robots/dd2010-calibrated.yaml), with two active
# gaze columns (docs/experiments.md "Table II on the calibrated robot"):
#  - PaperActiveGaze: equations (2)-(7) only - occupancy entropy, landmarks, ball and role factors,
#    the candidate weights and FOVE - with each of fovea's additions switched off:
#      path term (EntropyMapProvider.pathGain 0), ball-age term and its floor (ballAgeFull 0,
#      ballMinWeight 0: the ball weighs by its covariance only), the floor of the
#      triangular weights (weightFloor 0), the FOVE footprint clip at 2.5 m (maxViewDistance 5 m,
#      the footprint fovea used before the clip: some limit is needed, as the footprint of a camera
#      looking near the horizon has none, and 50 m cost 20-35 ms a cycle), the target hysteresis (minHoldTime 0, switchMargin 0: the best FOVE each cycle) and
#      the target timeout (maxHoldTime 0: never), the pan sectors' candidates (panSectorWidth 0:
#      the best-K list of equation (6) only), the field line features as targets (lineFeatureGain 0:
#      the paper's static knowledge is the posts and poles). Kept: the ball blob's widening and cap
#      (ballMinSigma, ballMaxSigma), as its shape is not given by the paper.
#  - ActiveGazeControl: fovea's method, every addition on (the defaults).
#  - LookAtBall.
# The trajectory (TrajectoryWalker, with its 60 deg body turn towards the ball) is the same for
# every column: it is the experiment's, not a gaze method's. Schema: docs/experiments.md.
description: "Table II on the calibrated robot: the paper's active gaze, fovea's, look-at-ball"
report: gaze-coverage
pipeline: pipelines/gaze-coverage.yaml
seeds: 3
duration: 120.0
metrics: [ballValidity, ballValidityRaw, fieldObserved, frontObserved, frontObservable, localization.positionRmse]
variants:
  # reference: the paper's Table II, %.
  - name: PaperActiveGaze
    providers: { HeadMotionRequest: ActiveGazeControl }
    parameters:
      EntropyMapProvider: { pathGain: 0.0, ballAgeFull: 0.0, ballMinWeight: 0.0, weightFloor: 0.0, panSectorWidth: 0.0, lineFeatureGain: 0.0 }
      ActiveGazeControl: { maxViewDistance: 5.0, minHoldTime: 0.0, switchMargin: 0.0, maxHoldTime: 0.0 }
    scenario: { file: ../scenarios/gaze-coverage-calibrated.yaml }
    reference: { ballValidity: 79.96, fieldObserved: 75.31, frontObserved: 100.00 }
  - name: ActiveGazeControl
    providers: { HeadMotionRequest: ActiveGazeControl }
    scenario: { file: ../scenarios/gaze-coverage-calibrated.yaml }
    reference: { ballValidity: 79.96, fieldObserved: 75.31, frontObserved: 100.00 }
  - name: LookAtBall
    providers: { HeadMotionRequest: LookAtBall }
    scenario: { file: ../scenarios/gaze-coverage-calibrated.yaml }
    reference: { ballValidity: 97.01, fieldObserved: 53.33, frontObserved: 45.02 }
