# The striker from the left wing to a ball on the right, 3.9 m: a static opponent and a pole on the
# straight way, one opponent walking along the field and one across it, both through the way. For
# the navigation experiment (configs/experiments/navigation.yaml, docs/navigation.md).
# Schema: docs/scenarios.md.
description: Striker from the wing to the ball, two opponents walking through the way
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  - name: self
    role: striker
    team: own
    controller: cognition
    pose: [-2.4, 1.4, -0.67]
    parameters: {SelfLocator: {startPose: [-2.4, 1.4, -0.67]}}
  - {name: opponent1, team: opponent, controller: static, pose: [-1.27, 0.73, 3.1416]}
  - name: walker1
    team: opponent
    controller: scripted
    pose: [-1.8, -0.45, 0.0]
    loop: true
    waypoints:
      - {position: [0.4, -0.45], speed: 0.2}
      - {position: [-1.8, -0.45], speed: 0.2}
  - name: walker2
    team: opponent
    controller: scripted
    pose: [-0.3, -1.8, 1.5708]
    loop: true
    waypoints:
      - {position: [-0.3, 0.6], speed: 0.15}
      - {position: [-0.3, -1.8], speed: 0.15}
ball:
  position: [0.6, -1.0]
obstacles:
  - {position: [-0.96, -0.01], radius: 0.1, height: 0.9}
