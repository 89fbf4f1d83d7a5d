# A crowded opponent half (docs/mapping.md "map quality"), written after the shadow phantoms were
# mended to check the fix on a scene it was not found on: the robot just behind the halfway line
# facing the yellow goal (+x), five opponents staggered 0.8-3.2 m away so that three stand partly
# behind others, one walking across at 0.2 m/s, and a pole near the far corner.
# Schema: docs/scenarios.md.
description: Crowded opponent half, staggered opponents, one walking
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  - name: self
    team: own
    controller: cognition
    pose: [-0.4, 0.3, 0.0]
    parameters: {SelfLocator: {startPose: [-0.4, 0.3, 0.0]}}
  - {name: opponent1, team: opponent, controller: static, pose: [0.5, 0.1, 3.1416]}
  - {name: opponent2, team: opponent, controller: static, pose: [1.3, -0.1, 3.1416]}
  - {name: opponent3, team: opponent, controller: static, pose: [1.6, 1.2, 2.5]}
  - {name: opponent4, team: opponent, controller: static, pose: [2.6, 0.6, 3.1416]}
  - name: opponent5
    team: opponent
    controller: scripted
    pose: [1.0, -1.4, 1.5708]
    loop: true
    waypoints:
      - {position: [1.9, 0.4], speed: 0.2}
      - {position: [1.0, -1.4], speed: 0.2}
ball:
  position: [0.2, -0.5]
obstacles:
  - {position: [2.5, -1.5], radius: 0.1, height: 0.9}
