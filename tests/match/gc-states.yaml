# Two own robots on the 2011 field and a GameController script through every state, with a penalty
# for player 2 while playing (tests/match/MatchTest.cpp). The robots enter from the touch line.
description: GameController states and a penalty, two own robots
field: ../../configs/fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  - name: striker
    team: own
    controller: cognition
    pose: [-0.8, -1.8, 1.5708]
    parameters:
      TeamCommunication: {playerNumber: 2}
      GameControllerReceiver: {playerNumber: 2}
      SelfLocator: {startPose: [-0.8, -1.8, 1.5708]}
  - name: keeper
    team: own
    controller: cognition
    pose: [-2.2, -1.8, 1.5708]
    parameters:
      TeamCommunication: {playerNumber: 1}
      GameControllerReceiver: {playerNumber: 1}
      RoleProvider: {initialRole: goalie}
      SelfLocator: {startPose: [-2.2, -1.8, 1.5708]}
ball:
  position: [0.6, 0.4]
gameController:
  version: 19
  teams: [1, 2]
  events:
    - {time: 0.0, state: initial}
    - {time: 1.0, state: ready, kickOff: opponent}
    - {time: 13.0, state: set}
    - {time: 15.0, state: playing}
    - {time: 17.0, state: playing, penalties: [{player: 2, penalty: 30}]}
    - {time: 19.0, state: playing}
    - {time: 20.0, state: finished}
