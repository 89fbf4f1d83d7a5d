# The symmetry of a white-goal field resolved by the team (docs/localization.md, "Symmetry"): three
# own robots on the 2024 field, each on its own pipeline (configs/experiments/pipelines/
# localization-2024.yaml), exchange the standard team message; the ball lies in their own half,
# 1.5 m from the centre mark (its mirror image 3 m away), within 1.5-2.7 m of all three robots and
# of where `self` is carried to.
# `self` (the robot scored) walks a small loop in its direction of travel (facing a point would
# steer it by its estimate, away from the true ball once it is mirrored), the keeper stands in its goal,
# the supporter walks along the lower touch line. build/bin/fovea-mirror-report carries `self` onto
# its mirrored pose (odometry unaware) and times how long the estimate takes to follow.
description: Three own robots with team communication on the 2024 field, the ball in the own half
field: ../fields/kidsize-2024.yaml
robot: ../../robots/modern-kidsize.yaml
robots:
  - name: self
    role: striker
    team: own
    controller: cognition
    pose: [-1.0, 1.2, 0.0]
    parameters:
      TeamCommunication: {playerNumber: 2}
      SelfLocator: {startPose: [-1.0, 1.2, 0.0]}
      TrajectoryWalker: {x: [-1.0, -0.3, -0.3, -1.0], y: [1.2, 1.2, 0.4, 0.4], speed: 0.15}
  - name: keeper
    role: goalie
    team: own
    controller: cognition
    pose: [-4.1, 0.0, 0.0]
    parameters:
      TeamCommunication: {playerNumber: 1}
      SelfLocator: {startPose: [-4.1, 0.0, 0.0]}
      TrajectoryWalker: {x: [-4.1], y: [0.0], speed: 0.0, face: [-1.4, -0.6]}
  - name: supporter
    role: defender
    team: own
    controller: cognition
    pose: [-3.0, -2.4, 0.5]
    parameters:
      TeamCommunication: {playerNumber: 3}
      SelfLocator: {startPose: [-3.0, -2.4, 0.5]}
      TrajectoryWalker: {x: [-3.0, -0.8], y: [-2.4, -2.4], speed: 0.15, face: [-1.4, -0.6]}
  - {name: opponent1, role: defender, team: opponent, controller: static, pose: [1.5, 3.3, -1.5708]}
  - {name: opponent2, role: striker, team: opponent, controller: static, pose: [2.5, -1.0, 3.1416]}
ball:
  position: [-1.4, -0.6]
