# A variant of match.yaml (docs/match.md "Variants"): the same own team, GameController script
# and ball, four walking opponents instead of three (two crossing the halfway line, one round the
# penalty mark, one standing beside its goal) and no goalkeeper in the goal, so that the field
# between the own robots and the goal is crowded. Schema: docs/scenarios.md.
description: Match variant, four walking opponents and no goalkeeper
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  # Player 1 keeps goal; players 2 and 3 negotiate striker and supporter (RoleProvider team mode).
  # The first robot is the one `fovea run` scores.
  - name: self
    role: striker
    team: own
    controller: cognition
    pose: [-0.8, -2.0, 1.5708]
    parameters:
      TeamCommunication: {playerNumber: 2}
      GameControllerReceiver: {playerNumber: 2}
      SelfLocator: {startPose: [-0.8, -2.0, 1.5708]}
  - name: keeper
    role: goalie
    team: own
    controller: cognition
    pose: [-2.2, -2.0, 1.5708]
    parameters:
      TeamCommunication: {playerNumber: 1}
      GameControllerReceiver: {playerNumber: 1}
      RoleProvider: {initialRole: goalie}
      SelfLocator: {startPose: [-2.2, -2.0, 1.5708]}
  - name: supporter
    role: defender
    team: own
    controller: cognition
    pose: [-1.5, 2.0, -1.5708]
    parameters:
      TeamCommunication: {playerNumber: 3}
      GameControllerReceiver: {playerNumber: 3}
      RoleProvider: {initialRole: defender}
      SelfLocator: {startPose: [-1.5, 2.0, -1.5708]}
  - {name: opponentStanding, role: defender, team: opponent, controller: static, pose: [2.6, -0.9, 3.1416]}
  - name: opponent1
    role: striker
    team: opponent
    controller: scripted
    pose: [0.2, -1.5, 1.5708]
    loop: true
    waypoints:
      - {position: [0.2, 1.5], speed: 0.15}
      - {position: [0.2, -1.5], speed: 0.15}
  - name: opponent2
    role: defender
    team: opponent
    controller: scripted
    pose: [1.2, 1.5, -1.5708]
    loop: true
    waypoints:
      - {position: [1.2, -1.5], speed: 0.1}
      - {position: [1.2, 1.5], speed: 0.1}
  - name: opponent3
    role: defender
    team: opponent
    controller: scripted
    pose: [1.5, 0.4, 3.1416]
    loop: true
    waypoints:
      - {position: [1.5, -0.4], speed: 0.1}
      - {position: [1.9, 0.0], speed: 0.1}
      - {position: [1.5, 0.4], speed: 0.1}
  - name: opponent4
    role: defender
    team: opponent
    controller: scripted
    pose: [-0.5, -1.6, 2.0]
    loop: true
    waypoints:
      - {position: [-1.2, -0.6], speed: 0.12}
      - {position: [-0.5, -1.6], speed: 0.12}
ball:
  position: [0.0, 0.0]
gameController:
  version: 19
  teams: [1, 2]
  events:
    - {time: 0.0, state: initial}
    - {time: 1.0, state: ready, kickOff: own}
    - {time: 21.0, state: set}
    - {time: 23.0, state: playing}
    - {time: 180.0, state: finished}
