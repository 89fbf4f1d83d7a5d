# Table I scene variant "off-centre" on the calibrated robot (docs/experiments.md "Table I on the
# calibrated robot"): the robot at (-1.5, 1) facing +x, 1 m left of the centre line. The experiment moves the pole 1, 2 and 3 m straight ahead of the robot.
description: Single obstacle pole ahead of the calibrated robot (Table I), variant off-centre
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010-calibrated.yaml
robots:
  - {name: self, role: player, team: own, controller: cognition, pose: [-1.5, 1.0, 0.0]}
ball:
  position: [-2.5, 1.5]
obstacles:
  - {position: [0.5, 0.0], radius: 0.1, height: 0.9}
