# The striker 3.4 m from the ball through the middle of the field: a static opponent on the straight
# way, an opponent walking across it at 0.2 m/s, a pole beside it and a second static opponent 0.3 m
# beside the last part of the way. For the navigation experiment (configs/experiments/navigation.yaml,
# docs/navigation.md). Schema: docs/scenarios.md.
description: Striker to the ball through the centre, one opponent walking across the way
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  - name: self
    role: striker
    team: own
    controller: cognition
    pose: [-2.3, -0.8, 0.37]
    parameters: {SelfLocator: {startPose: [-2.3, -0.8, 0.37]}}
  - {name: opponent1, team: opponent, controller: static, pose: [-1.33, -0.255, 3.1416]}
  - {name: opponent2, team: opponent, controller: static, pose: [0.35, -0.05, 3.1416]}
  - name: walker1
    team: opponent
    controller: scripted
    pose: [-0.2, -1.4, 1.5708]
    loop: true
    waypoints:
      - {position: [-0.2, 1.4], speed: 0.2}
      - {position: [-0.2, -1.4], speed: 0.2}
ball:
  position: [1.0, 0.4]
obstacles:
  - {position: [-0.62, 0.13], radius: 0.1, height: 0.9}
