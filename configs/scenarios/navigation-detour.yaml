# The striker's way to the ball blocked: the ball 3.5 m ahead of the own robot, an opponent 0.18 m
# beside the straight line half-way (near enough that the robots' 0.12 m cylinders would touch on
# the straight way, far enough that the ball stays in sight past it) and a pole 0.35 m beside the
# line on the other side. For configs/striker.yaml (docs/navigation.md). Schema: docs/scenarios.md.
description: Striker walks round an opponent and a pole to the ball
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  - name: self
    role: striker
    team: own
    controller: cognition
    pose: [-2.0, 0.0, 0.0]
    parameters: {SelfLocator: {startPose: [-2.0, 0.0, 0.0]}}
  - {name: opponent1, role: defender, team: opponent, controller: static, pose: [-0.3, 0.18, 3.1416]}
ball:
  position: [1.5, 0.0]
obstacles:
  - {position: [0.5, -0.35], radius: 0.1, height: 0.9}
