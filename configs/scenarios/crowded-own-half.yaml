# A crowded own half (docs/mapping.md "map quality"): the robot just inside its own half facing its
# own goal (-x), five opponents and an obstacle pole between it and the goal, 0.6-2.6 m away.
# Schema: docs/scenarios.md.
description: Crowded own half, five opponents and a pole
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  - name: self
    team: own
    controller: cognition
    pose: [-0.3, 0.0, 3.1416]
    parameters: {SelfLocator: {startPose: [-0.3, 0.0, 3.1416]}}
  - {name: opponent1, team: opponent, controller: static, pose: [-1.1, 0.6, 0.0]}
  - {name: opponent2, team: opponent, controller: static, pose: [-1.5, -0.5, 0.0]}
  - {name: opponent3, team: opponent, controller: static, pose: [-2.2, 0.9, 0.0]}
  - {name: opponent4, team: opponent, controller: static, pose: [-2.0, -1.3, 0.3]}
  - {name: opponent5, team: opponent, controller: static, pose: [-0.9, -1.0, 1.0]}
ball:
  position: [-1.0, 0.1]
obstacles:
  - {position: [-1.6, 1.4], radius: 0.1, height: 0.9}
