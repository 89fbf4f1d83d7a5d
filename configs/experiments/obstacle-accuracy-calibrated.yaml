# Table I (paper VII-B) on the calibrated robot (robots/dd2010-calibrated.yaml, docs/experiments.md
# "Table I on the calibrated robot"): the error sources' magnitudes were chosen so that the sector
# model's column lands within 25 % of the paper's; the grid's column is what the simulator then
# predicts. Otherwise as configs/experiments/obstacle-accuracy.yaml. Schema: docs/experiments.md.
description: "Table I on the calibrated robot: grid map against sector model, pole at 1, 2, 3 m"
report: obstacle-accuracy
pipeline: pipelines/obstacle-accuracy.yaml
seeds: 5
duration: 20.0
metrics: [obstacleErrors.grid.std, obstacleErrors.sector.std, localization.positionRmse]
variants:
  # reference: the paper's Table I standard deviations, m (experiments 1-3).
  - name: 1m
    label: { distance: 1.0 }
    scenario: { file: ../scenarios/obstacle-accuracy-calibrated.yaml, obstacles: [{ ahead: [1.0, 0.0] }] }
    parameters: { FixedHead: { distance: 1.0 } }
    reference: { obstacleErrors.sector.std: 0.22792, obstacleErrors.grid.std: 0.0330 }
  - name: 2m
    label: { distance: 2.0 }
    scenario: { file: ../scenarios/obstacle-accuracy-calibrated.yaml, obstacles: [{ ahead: [2.0, 0.0] }] }
    parameters: { FixedHead: { distance: 2.0 } }
    reference: { obstacleErrors.sector.std: 0.2272, obstacleErrors.grid.std: 0.05069 }
  - name: 3m
    label: { distance: 3.0 }
    scenario: { file: ../scenarios/obstacle-accuracy-calibrated.yaml, obstacles: [{ ahead: [3.0, 0.0] }] }
    parameters: { FixedHead: { distance: 3.0 } }
    reference: { obstacleErrors.sector.std: 0.3830, obstacleErrors.grid.std: 0.19255 }
