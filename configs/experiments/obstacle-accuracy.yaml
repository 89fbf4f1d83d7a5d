# Table I (paper VII-B): the obstacle position error of the grid map and the sector model, a single
# pole 1, 2 and 3 m ahead of the robot, which walks in place with its head tilted towards the pole.
# Schema: docs/experiments.md.
description: "Table I: obstacle position error, grid map against sector model, pole at 1, 2, 3 m"
report: obstacle-accuracy
pipeline: pipelines/obstacle-accuracy.yaml
seeds: 5
duration: 20.0
metrics: [obstacleErrors.grid.std, obstacleErrors.sector.std, localization.positionRmse]
variants:
  # reference: the paper's Table I standard deviations, m (experiments 1-3).
  - name: 1m
    label: { distance: 1.0 }
    scenario: { obstacles: [{ ahead: [1.0, 0.0] }] }
    parameters: { FixedHead: { distance: 1.0 } }
    reference: { obstacleErrors.sector.std: 0.22792, obstacleErrors.grid.std: 0.0330 }
  - name: 2m
    label: { distance: 2.0 }
    scenario: { obstacles: [{ ahead: [2.0, 0.0] }] }
    parameters: { FixedHead: { distance: 2.0 } }
    reference: { obstacleErrors.sector.std: 0.2272, obstacleErrors.grid.std: 0.05069 }
  - name: 3m
    label: { distance: 3.0 }
    scenario: { obstacles: [{ ahead: [3.0, 0.0] }] }
    parameters: { FixedHead: { distance: 3.0 } }
    reference: { obstacleErrors.sector.std: 0.3830, obstacleErrors.grid.std: 0.19255 }
