# A robot walking across the view (docs/mapping.md "moving obstacles"): 1.5 m ahead of the robot,
# an opponent walks at 0.2 m/s from y = -1.5 m to y = 1.5 m and back, again and again.
# Schema: docs/scenarios.md.
description: A robot walking across the view at 0.2 m/s, 1.5 m ahead
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  - name: self
    team: own
    controller: cognition
    pose: [-1.5, 0.0, 0.0]
    parameters: {SelfLocator: {startPose: [-1.5, 0.0, 0.0]}}
  - name: walker
    team: opponent
    controller: scripted
    pose: [0.0, -1.5, 1.5708]
    loop: true
    waypoints:
      - {position: [0.0, 1.5], speed: 0.2}
      - {position: [0.0, -1.5], speed: 0.2}
ball:
  position: [-2.0, -1.2]
obstacles: []
