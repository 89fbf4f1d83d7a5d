# Fig. 6 (fovea experiment timing, docs/gaze.md): a simulated match situation. The cognition robot
# starts as goalie in front of its goal and walks (configs/experiments/pipelines/timing.yaml) between
# the goal and the centre circle; opponents and a teammate move, the ball starts rolling.
description: Fig. 6 timing - a match situation, goalie then striker
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  - {name: self, role: goalie, team: own, controller: cognition, pose: [-2.6, 0.0, 0.0]}
  - name: mate
    role: striker
    team: own
    controller: scripted
    pose: [-0.5, 1.0, 0.0]
    loop: true
    waypoints:
      - {position: [1.5, 1.0], speed: 0.2}
      - {position: [-0.5, -1.0], speed: 0.2}
  - name: opponent1
    role: striker
    team: opponent
    controller: scripted
    pose: [1.0, -0.5, 3.1416]
    loop: true
    waypoints:
      - {position: [-1.5, -0.5], speed: 0.15}
      - {position: [1.0, 0.8], speed: 0.15}
  - {name: opponent2, role: defender, team: opponent, controller: static, pose: [1.8, 0.3, 3.1416]}
  - {name: opponent3, role: goalie, team: opponent, controller: static, pose: [2.7, 0.0, 3.1416]}
ball:
  position: [0.5, 0.3]
  velocity: [-0.6, -0.2]
obstacles:
  - {position: [-1.2, 1.2], radius: 0.1, height: 0.9}
