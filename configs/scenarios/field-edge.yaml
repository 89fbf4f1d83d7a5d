# Obstacles at the field's edge (docs/mapping.md "map quality"): robots standing on the side lines
# and near a goal line, a pole on a corner of the field, in front of the floor beyond the carpet.
# Schema: docs/scenarios.md.
description: Robots and a pole on the field's edge
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  - name: self
    team: own
    controller: cognition
    pose: [0.0, 0.0, 0.0]
    parameters: {SelfLocator: {startPose: [0.0, 0.0, 0.0]}}
  - {name: opponent1, team: opponent, controller: static, pose: [1.0, 2.0, -1.5708]}
  - {name: opponent2, team: opponent, controller: static, pose: [1.4, -2.0, 1.5708]}
  - {name: opponent3, team: opponent, controller: static, pose: [2.9, 0.9, 3.1416]}
  - {name: opponent4, team: opponent, controller: static, pose: [-1.2, 2.0, -1.5708]}
ball:
  position: [0.6, 0.3]
obstacles:
  - {position: [3.0, -2.0], radius: 0.1, height: 0.9}
