# One robot alone on the paper's field: the ball ahead, nobody else. Schema: docs/scenarios.md.
description: Lone robot at the centre circle
field: ../fields/kidsize-2011.yaml
robot: ../../robots/dd2010.yaml
robots:
  - {name: self, role: striker, team: own, controller: cognition, pose: [-0.5, 0.0, 0.0]}
ball:
  position: [0.5, 0.0]
