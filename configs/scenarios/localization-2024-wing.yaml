# Variant of configs/scenarios/localization-2024.yaml (docs/localization.md): another start and
# loop. The robot starts in its own penalty area facing the opponent goal, walks up the left wing,
# round the opponent penalty area and back along the right wing, an oval that keeps it 0.7 m
# inside the touch lines and never crosses the centre circle; the ball lies near the halfway line.
description: Line-based localization on the 2024 field - an oval along the wings
field: ../fields/kidsize-2024.yaml
robot: ../../robots/modern-kidsize.yaml
robots:
  - {name: self, role: striker, team: own, controller: cognition, pose: [-3.5, 0.0, 0.0]}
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
  position: [-0.3, -0.8]
