# Line-based self-localization on the field of the current rules (fovea experiment
# localization-2024, docs/localization.md): 9 x 6 m, white goals alike at both ends, no poles, so
# the robot localizes on the lines, their intersections, the centre circle and the penalty marks.
# The cognition robot walks a figure eight through the centre mark (TrajectoryWalker in
# configs/experiments/pipelines/localization-2024.yaml): from its own half's lower wing diagonally
# through the centre to the opponent's upper wing, down past the opponent penalty area, back
# through the centre and up into its own half, so that it sees corners, T junctions, the centre
# circle and both penalty areas from many angles. The ball lies off the path in the opponent half;
# two robots wait beside the touch lines and one walks along the far goal line, clear of the path.
description: Line-based localization on the 2024 field - a figure eight through the centre
field: ../fields/kidsize-2024.yaml
robot: ../../robots/modern-kidsize.yaml
robots:
  - {name: self, role: striker, team: own, controller: cognition, pose: [-3.0, -2.0, 0.588]}
  - {name: opponent1, role: defender, team: opponent, controller: static, pose: [0.5, 3.3, -1.5708]}
  - {name: opponent2, role: defender, team: opponent, controller: static, pose: [-1.5, -3.3, 1.5708]}
  - name: opponent3
    role: striker
    team: opponent
    controller: scripted
    pose: [4.8, -1.0, 3.1416]
    loop: true
    waypoints:
      - {position: [4.8, 1.0], speed: 0.1}
      - {position: [4.8, -1.0], speed: 0.1}
ball:
  position: [1.2, -0.4]
