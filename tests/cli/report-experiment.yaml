# Two one-second runs of tests/cli/report.yaml: enough for `fovea experiment run` to have runs to
# count, short enough for a test.
description: "report tests: the progress line stays off without a terminal"
report: gaze-coverage
pipeline: report.yaml
seeds: 2
duration: 1.0
metrics: [ballValidity, fieldObserved]
variants:
  - name: LookAtBall
