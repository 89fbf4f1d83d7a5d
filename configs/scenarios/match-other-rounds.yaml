# A variant of match.yaml (docs/match.md "Variants"): the same own team, GameController script
# and ball, the opponents on other rounds: one crossing the centre circle's far side faster, one
# walking up and down in front of its goal area, one on a diagonal in the own half near the touch
# line, so that the own robots meet walkers on their way to the ball and back. Schema:
# docs/scenarios.md.
description: Match variant, the opponents on other rounds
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
  - {name: opponentKeeper, role: goalie, team: opponent, controller: static, pose: [2.7, -0.2, 3.1416]}
  - name: opponent1
    role: striker
    team: opponent
    controller: scripted
    pose: [0.6, -1.2, 1.5708]
    loop: true
    waypoints:
      - {position: [0.6, 1.2], speed: 0.2}
      - {position: [0.6, -1.2], speed: 0.2}
  - name: opponent2
    role: defender
    team: opponent
    controller: scripted
    pose: [2.0, 1.0, -1.5708]
    loop: true
    waypoints:
      - {position: [2.0, -1.0], speed: 0.12}
      - {position: [2.0, 1.0], speed: 0.12}
  - name: opponent3
    role: defender
    team: opponent
    controller: scripted
    pose: [-0.6, 1.6, -2.3]
    loop: true
    waypoints:
      - {position: [-1.4, 0.8], speed: 0.1}
      - {position: [-0.6, 1.6], speed: 0.1}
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
