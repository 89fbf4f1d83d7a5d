# The navigation experiment's pipeline (configs/experiments/navigation.yaml, docs/navigation.md):
# the full pipeline with the striker walking to the ball on the planner's map, scored from the
# first cycle by the Evaluator's navigation metrics. The robot is placed at its start, as robots
# are placed before a match: the experiment measures walking on the map, not global localization.
extends: ../../striker.yaml
scenario: ../../scenarios/navigation-crowd-centre.yaml
parameters:
  # Ball validity and pathObserved from 2 s on: the walk starts with the run, so the usual 10 s
  # warm-up would leave out most of it (collisions and the time to the ball count from 0 s).
  Evaluator: { warmup: 2.0 }
