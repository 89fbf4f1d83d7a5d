# Table II scene variant "ball-off" on the calibrated robot (docs/experiments.md "Table II on the
# calibrated robot"): the ball off the centre at (0.8, 0.6), the same 4 x 2.4 m loop. Otherwise configs/scenarios/gaze-coverage-calibrated.yaml: the same
# obstacles beyond the lines; the loop is TrajectoryWalker's (configs/experiments/gaze-coverage-calibrated-ball-off.yaml).
description: Table II gaze coverage on the calibrated robot, variant ball-off
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010-calibrated.yaml
robots:
  - {name: self, role: striker, team: own, controller: cognition, pose: [-2.0, -1.2, 0.571]}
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
  position: [0.8, 0.6]
obstacles:
  - {position: [-1.2, 2.25], radius: 0.1, height: 0.9}
