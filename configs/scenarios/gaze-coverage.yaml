# Table II (fovea experiment gaze-coverage, docs/gaze.md): the cognition robot walks a fixed loop
# around the field (TrajectoryWalker in configs/experiments/gaze-coverage.yaml) while the ball lies
# at the centre mark. Obstacles: two standing robots and a pole inside the loop, one robot walking
# across the field, so that the map has something to find. The paper gives no trajectory or
# obstacle positions; these are an assumption on its 6 x 4 m field.
description: Table II gaze coverage - a loop around the field, the ball at the centre
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  - {name: self, role: striker, team: own, controller: cognition, pose: [-2.0, -1.2, 0.0]}
  - {name: opponent1, role: defender, team: opponent, controller: static, pose: [1.0, 0.6, 3.1416]}
  - {name: opponent2, role: defender, team: opponent, controller: static, pose: [-1.0, 0.5, 0.0]}
  - name: opponent3
    role: striker
    team: opponent
    controller: scripted
    pose: [0.6, -0.6, 1.5708]
    loop: true
    waypoints:
      - {position: [0.6, 0.6], speed: 0.1}
      - {position: [0.6, -0.6], speed: 0.1}
ball:
  position: [0.0, 0.0]
obstacles:
  - {position: [-0.8, -0.6], radius: 0.1, height: 0.9}
gameController:
  - {time: 0.0, state: playing}
