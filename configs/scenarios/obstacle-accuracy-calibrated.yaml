# Table I on the calibrated robot (robots/dd2010-calibrated.yaml: the paper's robot with a real
# robot's error sources); otherwise configs/scenarios/obstacle-accuracy.yaml: one black pole
# ahead of the robot, which faces the yellow goal. Schema: docs/scenarios.md.
description: Single obstacle pole ahead of the calibrated robot (Table I)
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010-calibrated.yaml
robots:
  - {name: self, role: player, team: own, controller: cognition, pose: [-1.5, 0.0, 0.0]}
ball:
  position: [-2.5, 1.5]
obstacles:
  - {position: [0.5, 0.0], radius: 0.1, height: 0.9}
