# The striker 2.4 m from a ball near the opponent goal: a static opponent on the straight way, one
# walking across it at 0.2 m/s, a goalkeeper, another opponent beside the line-up pose and a pole.
# For the navigation experiment (configs/experiments/navigation.yaml, docs/navigation.md).
# Schema: docs/scenarios.md.
description: Striker to a ball before the opponent goal, one opponent walking across the way
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  - name: self
    role: striker
    team: own
    controller: cognition
    pose: [-0.5, 0.0, 0.2]
    parameters: {SelfLocator: {startPose: [-0.5, 0.0, 0.2]}}
  - {name: opponent1, team: opponent, controller: static, pose: [0.545, 0.38, 3.1416]}
  - {name: opponent2, team: opponent, controller: static, pose: [1.6, 1.1, 3.1416]}
  - {name: goalkeeper, team: opponent, controller: static, pose: [2.6, 0.0, 3.1416]}
  - name: walker1
    team: opponent
    controller: scripted
    pose: [1.2, -1.2, 1.5708]
    loop: true
    waypoints:
      - {position: [1.2, 1.5], speed: 0.2}
      - {position: [1.2, -1.2], speed: 0.2}
ball:
  position: [2.0, 0.5]
obstacles:
  - {position: [0.1, -0.5], radius: 0.1, height: 0.9}
