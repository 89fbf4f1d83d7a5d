# Table I (paper VII-B): a single black obstacle pole in the robot's field of view. The robot
# faces the yellow goal, whose posts give the self-locator landmarks; `fovea experiment
# obstacle-accuracy` moves the pole to 1, 2 and 3 m straight ahead of it (the position below is
# the 2 m case). Schema: docs/scenarios.md.
description: Single obstacle pole ahead of the robot (Table I)
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  - {name: self, role: player, team: own, controller: cognition, pose: [-1.5, 0.0, 0.0]}
ball:
  position: [-2.5, 1.5]
obstacles:
  - {position: [0.5, 0.0], radius: 0.1, height: 0.9}
