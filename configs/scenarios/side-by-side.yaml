# Two robots side by side (docs/mapping.md "map quality"): 1.5 m ahead of the robot, their centres
# 0.3 m apart, so 0.06 m of carpet between their 0.12 m bodies. Schema: docs/scenarios.md.
description: Two robots side by side, 0.3 m apart, 1.5 m ahead
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  - name: self
    team: own
    controller: cognition
    pose: [-1.5, 0.0, 0.0]
    parameters: {SelfLocator: {startPose: [-1.5, 0.0, 0.0]}}
  - {name: opponent1, team: opponent, controller: static, pose: [0.0, 0.15, 3.1416]}
  - {name: opponent2, team: opponent, controller: static, pose: [0.0, -0.15, 3.1416]}
ball:
  position: [-0.6, 0.8]
obstacles: []
