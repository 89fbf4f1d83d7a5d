# The ghost experiment (configs/experiments/ghosts.yaml, docs/experiments.md): the Table I scene,
# but the pole crosses the robot's view 1.5 m ahead at 0.2 m/s, from its right (y = -1.6 m) to its
# left (y = 1.7 m), where it stops outside the view. Schema: docs/scenarios.md.
description: A pole crossing the view 1.5 m ahead (ghost lifetime and reset time)
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  - {name: self, role: player, team: own, controller: cognition, pose: [-1.5, 0.0, 0.0]}
ball:
  position: [-2.5, 1.5]
obstacles:
  - position: [0.0, -1.6]
    radius: 0.1
    height: 0.9
    waypoints:
      - {position: [0.0, 1.7], speed: 0.2}
