# One own robot 0.5 m behind the ball (in view from the start), the ball 0.8 m before the opponent
# goal, and the GameController playing from the start (tests/match/MatchTest.cpp: a goal and the
# referee after it; kick.yaml has the robot lined up at the ball).
description: A kick into the opponent goal
field: ../../configs/fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  - name: striker
    team: own
    controller: cognition
    pose: [1.7, 0.1, 0.0]
    parameters:
      TeamCommunication: {playerNumber: 2}
      GameControllerReceiver: {playerNumber: 2}
      SelfLocator: {startPose: [1.7, 0.1, 0.0]}
ball:
  position: [2.2, 0.1]
gameController:
  version: 19
  readyAfterGoal: 4
  setDuration: 1
  events:
    - {time: 0.0, state: playing, kickOff: own}
