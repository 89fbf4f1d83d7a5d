# Table II (fovea experiment gaze-coverage, docs/gaze.md): the cognition robot walks a fixed loop
# around the field (TrajectoryWalker in configs/experiments/gaze-coverage.yaml) while the ball lies
# at the centre mark. Obstacles: two standing robots and a pole between the loop and the field's
# lines, and one robot walking to and fro along the loop's lower side, so that the map has
# something to find. The paper gives no trajectory or obstacle positions; these are an assumption
# on its 6 x 4 m field. The obstacles stand outside the loop because the paper's look-at-ball
# kept the ball model valid 97 % of the time, so its ball was rarely hidden: with the obstacles
# inside the loop (1.2 m from the ball), they hid the ball from the loop about 20 % of the time.
description: Table II gaze coverage - a loop around the field, the ball at the centre
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  - {name: self, role: striker, team: own, controller: cognition, pose: [-2.0, -1.2, 0.0]}
  - {name: opponent1, role: defender, team: opponent, controller: static, pose: [2.5, 1.5, 3.1416]}
  - {name: opponent2, role: defender, team: opponent, controller: static, pose: [-2.5, -1.5, 0.0]}
  - name: opponent3
    role: striker
    team: opponent
    controller: scripted
    pose: [-1.0, -1.7, 0.0]
    loop: true
    waypoints:
      - {position: [1.0, -1.7], speed: 0.1}
      - {position: [-1.0, -1.7], speed: 0.1}
ball:
  position: [0.0, 0.0]
obstacles:
  - {position: [-1.2, 1.7], radius: 0.1, height: 0.9}
gameController:
  - {time: 0.0, state: playing}
