# Fig. 6 experiment (fovea experiment timing, docs/gaze.md): the default pipeline in a match
# situation; the experiment sets RoleProvider to goalie, then striker from --switch seconds.
extends: ../../paper.yaml
scenario: ../../scenarios/timing.yaml
providers:
  WalkRequest: TrajectoryWalker
parameters:
  TrajectoryWalker:
    x: [-2.4, -1.0, -1.0, -2.4]
    y: [0.0, 0.8, -0.8, 0.0]
    speed: 0.15
