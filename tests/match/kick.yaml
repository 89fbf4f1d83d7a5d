# One own robot lined up 0.2 m behind the ball, 0.8 m before the opponent goal, and the
# GameController playing from the start (tests/match/MatchTest.cpp: kicks, goals, the referee).
description: A kick into the opponent goal
field: ../../configs/fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  - name: striker
    team: own
    controller: cognition
    pose: [2.0, 0.1, 0.0]
    parameters:
      TeamCommunication: {playerNumber: 2}
      GameControllerReceiver: {playerNumber: 2}
      SelfLocator: {startPose: [2.0, 0.1, 0.0]}
ball:
  position: [2.2, 0.1]
gameController:
  version: 19
  readyAfterGoal: 4
  setDuration: 1
  events:
    - {time: 0.0, state: playing, kickOff: own}
