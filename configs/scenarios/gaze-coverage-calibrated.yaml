# Table II on the calibrated robot (robots/dd2010-calibrated.yaml); otherwise exactly
# configs/scenarios/gaze-coverage.yaml, whose notes follow.
# Table II (fovea experiment gaze-coverage, docs/gaze.md): the cognition robot walks a fixed loop
# around the field, turned towards the ball (TrajectoryWalker in configs/experiments/pipelines/gaze-coverage.yaml;
# it starts facing the ball, 31 deg left of the first leg) while the ball lies at the centre mark.
# Obstacles: two standing robots and a pole, and one robot walking to and fro along the lower side,
# all 0.25 m beyond the field's lines (where robots wait when taken out of play), so that the map
# has something to find. The paper gives no trajectory or obstacle
# positions; these are an assumption on its 6 x 4 m field, chosen so that nothing hides the ball
# or the robot's front from the loop:
#  - the paper's look-at-ball kept the ball model valid 97 % of the time, so its ball was rarely
#    hidden; obstacles inside the loop (1.2 m from the ball) hid it about 20 % of the time.
#  - its active gaze observed the robot's front 100 % of the time, so nothing stood there; with
#    the obstacles between the loop and the lines (0.5 m from the path, inside the front's 1.06 m
#    half-width) 1.2 % of the front was hidden from every head angle (the Evaluator's
#    frontObservable: 98.8 %), below the 99 % target for any gaze.
description: Table II gaze coverage on the calibrated robot - a loop around the field, the ball at the centre
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010-calibrated.yaml
robots:
  - {name: self, role: striker, team: own, controller: cognition, pose: [-2.0, -1.2, 0.5404]}
  - {name: opponent1, role: defender, team: opponent, controller: static, pose: [2.6, 2.25, 3.1416]}
  - {name: opponent2, role: defender, team: opponent, controller: static, pose: [-2.6, -2.25, 0.0]}
  - name: opponent3
    role: striker
    team: opponent
    controller: scripted
    pose: [-1.0, -2.25, 0.0]
    loop: true
    waypoints:
      - {position: [1.0, -2.25], speed: 0.1}
      - {position: [-1.0, -2.25], speed: 0.1}
ball:
  position: [0.0, 0.0]
obstacles:
  - {position: [-1.2, 2.25], radius: 0.1, height: 0.9}
