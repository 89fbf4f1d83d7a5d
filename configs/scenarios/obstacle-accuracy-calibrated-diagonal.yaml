# Table I scene variant "diagonal" on the calibrated robot (docs/experiments.md "Table I on the
# calibrated robot"): the robot at (-1.8, -1) facing 23 deg left of +x, towards the yellow goal's far post. The experiment moves the pole 1, 2 and 3 m straight ahead of the robot.
description: Single obstacle pole ahead of the calibrated robot (Table I), variant diagonal
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010-calibrated.yaml
robots:
  - {name: self, role: player, team: own, controller: cognition, pose: [-1.8, -1.0, 0.4]}
ball:
  position: [-2.5, 1.5]
obstacles:
  - {position: [0.5, 0.0], radius: 0.1, height: 0.9}
