# The symmetry of a white-goal field resolved by the team (docs/localization.md, "Symmetry"): three
# own robots on the 2024 field, each on its own pipeline (configs/experiments/pipelines/
# localization-2024.yaml), exchange the standard team message; the ball lies in their own half,
# 2.3 m from the centre mark, in view of all three, so that its mirror image lies 4.6 m away.
# `self` (the robot scored) walks a small loop facing the ball, the keeper stands in its goal,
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
    pose: [-2.8, 1.6, -0.8]
    parameters:
      TeamCommunication: {playerNumber: 2}
      SelfLocator: {startPose: [-2.8, 1.6, -0.8]}
      TrajectoryWalker: {x: [-2.8, -1.2, -1.2, -2.8], y: [1.6, 1.6, 0.6, 0.6], speed: 0.15, face: [-2.0, -0.8]}
  - name: keeper
    role: goalie
    team: own
    controller: cognition
    pose: [-4.1, 0.0, 0.0]
    parameters:
      TeamCommunication: {playerNumber: 1}
      SelfLocator: {startPose: [-4.1, 0.0, 0.0]}
      TrajectoryWalker: {x: [-4.1], y: [0.0], speed: 0.0, face: [-2.0, -0.8]}
  - name: supporter
    role: defender
    team: own
    controller: cognition
    pose: [-3.0, -2.4, 0.5]
    parameters:
      TeamCommunication: {playerNumber: 3}
      SelfLocator: {startPose: [-3.0, -2.4, 0.5]}
      TrajectoryWalker: {x: [-3.0, -0.8], y: [-2.4, -2.4], speed: 0.15, face: [-2.0, -0.8]}
  - {name: opponent1, role: defender, team: opponent, controller: static, pose: [1.5, 3.3, -1.5708]}
  - {name: opponent2, role: striker, team: opponent, controller: static, pose: [2.5, -1.0, 3.1416]}
ball:
  position: [-2.0, -0.8]
