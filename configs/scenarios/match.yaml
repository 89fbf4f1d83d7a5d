# A match on the paper's field (Fig. 2's 6 x 4 m KidSize field of 2011): the own team's three
# robots, each on its own pipeline, enter from the touch line; the scenario's GameController
# (broadcast by the simulator over UDP on loopback) calls them to their kick-off positions (ready),
# holds them (set) and starts the game (playing) with the own kick-off; three opponents walk
# scripted rounds in their half and one stands in goal. After a goal the simulator's referee calls
# ready again (docs/match.md). Schema: docs/scenarios.md.
description: Match, three own robots against scripted walking opponents, GameController in the loop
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
  - {name: opponentKeeper, role: goalie, team: opponent, controller: static, pose: [2.7, 0.3, 3.1416]}
  - name: opponent1
    role: striker
    team: opponent
    controller: scripted
    pose: [0.9, 0.8, 3.1416]
    loop: true
    waypoints:
      - {position: [0.9, -0.8], speed: 0.15}
      - {position: [0.9, 0.8], speed: 0.15}
  - name: opponent2
    role: defender
    team: opponent
    controller: scripted
    pose: [1.8, -1.2, 1.5708]
    loop: true
    waypoints:
      - {position: [1.8, -0.2], speed: 0.1}
      - {position: [2.2, -1.2], speed: 0.1}
  - name: opponent3
    role: defender
    team: opponent
    controller: scripted
    pose: [1.6, 1.4, 3.1416]
    loop: true
    waypoints:
      - {position: [1.2, 1.4], speed: 0.1}
      - {position: [1.9, 0.6], speed: 0.1}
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
