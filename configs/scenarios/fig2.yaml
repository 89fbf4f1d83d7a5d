# The paper's example scene (Fig. 2): the own robot near the centre circle facing the yellow goal,
# opponents (black) around it, a teammate near the blue goal, the ball to its left front.
# Positions are read off the figure approximately (assumption). Schema: docs/scenarios.md.
description: Paper Fig. 2 example scene
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  # The own team's three robots each run their own pipeline and talk over team communication;
  # `parameters` are this robot's own module parameters over the pipeline file's. Each SelfLocator
  # starts from the robot's placement, as robots are placed before a kick-off (global
  # localization from an unknown start is SelfLocator's own test).
  - name: self
    role: striker
    team: own
    controller: cognition
    pose: [-0.5, 0.0, 0.0]
    parameters: {TeamCommunication: {playerNumber: 2}, SelfLocator: {startPose: [-0.5, 0.0, 0.0]}}
  - name: keeper
    role: goalie
    team: own
    controller: cognition
    pose: [-2.6, 0.2, 0.0]
    parameters: {TeamCommunication: {playerNumber: 1}, RoleProvider: {initialRole: goalie}, SelfLocator: {startPose: [-2.6, 0.2, 0.0]}}
  - name: defender
    role: defender
    team: own
    controller: cognition
    pose: [-1.6, -1.2, 0.5]
    parameters: {TeamCommunication: {playerNumber: 3}, RoleProvider: {initialRole: defender}, SelfLocator: {startPose: [-1.6, -1.2, 0.5]}}
  - {name: opponent1, role: striker, team: opponent, controller: static, pose: [0.6, 0.5, 3.1416]}
  - {name: opponent2, role: defender, team: opponent, controller: static, pose: [0.9, -0.7, 3.1416]}
  - {name: opponent3, role: defender, team: opponent, controller: static, pose: [-0.4, -1.1, 1.5708]}
  - name: opponent4
    role: striker
    team: opponent
    controller: scripted
    pose: [-1.3, 0.9, 0.0]
    loop: true
    waypoints:
      - {position: [-0.9, 1.4], speed: 0.1}
      - {position: [-1.3, 0.9], speed: 0.1}
ball:
  position: [0.1, 0.55]
obstacles: []
