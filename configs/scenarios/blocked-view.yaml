# A robot whose view is blocked and a teammate that sees what it cannot (the shared obstacle layer,
# docs/mapping.md "Shared layer"). The evaluated robot (`blocked`, the first cognition robot)
# stands 0.4 m behind a wall of three opponents that covers about 105 degrees ahead of it: its
# camera (0.55 m up) is below their heads (0.6 m), so the ground behind them is hidden whatever
# the gaze. Behind the wall stand two poles and a third opponent walks across; the teammate
# (`mate`) at the left touchline looks on them from the side. Schema: docs/scenarios.md.
description: Blocked view, a teammate sees the obstacles behind the wall
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  - name: blocked
    role: striker
    team: own
    controller: cognition
    pose: [-1.5, 0.0, 0.0]
    parameters: {TeamCommunication: {playerNumber: 2}, SelfLocator: {startPose: [-1.5, 0.0, 0.0]}}
  - name: mate
    role: defender
    team: own
    controller: cognition
    pose: [-0.4, 1.6, -1.5708]
    parameters: {TeamCommunication: {playerNumber: 3}, RoleProvider: {initialRole: defender}, SelfLocator: {startPose: [-0.4, 1.6, -1.5708]}}
  - {name: wallLeft, role: player, team: opponent, controller: static, pose: [-1.168, 0.224, 3.1416]}
  - {name: wallCentre, role: player, team: opponent, controller: static, pose: [-1.1, 0.0, 3.1416]}
  - {name: wallRight, role: player, team: opponent, controller: static, pose: [-1.168, -0.224, 3.1416]}
  - name: walker
    role: striker
    team: opponent
    controller: scripted
    pose: [-0.2, -0.8, 1.5708]
    loop: true
    waypoints:
      - {position: [-0.2, 0.6], speed: 0.15}
      - {position: [-0.2, -0.8], speed: 0.15}
ball:
  position: [0.8, -1.2]
obstacles:
  - {position: [-0.6, 0.3], radius: 0.1, height: 0.9}
  - {position: [0.2, -0.3], radius: 0.1, height: 0.9}
