# Table I on the calibrated robot in three scene variants of its own (docs/experiments.md "Table I
# on the calibrated robot"): other start poses, so other landmarks in view and other carpet
# behind the pole. The pole is 1, 2 and 3 m straight ahead in each. Schema: docs/experiments.md.
description: "Table I on the calibrated robot, three scene variants x pole at 1, 2, 3 m"
report: obstacle-accuracy
pipeline: pipelines/obstacle-accuracy.yaml
seeds: 5
duration: 20.0
metrics: [obstacleErrors.grid.std, obstacleErrors.sector.std, localization.positionRmse]
variants:
  - name: facing-own-1m
    label: { distance: 1.0, scene: facing-own }
    scenario: { file: ../scenarios/obstacle-accuracy-calibrated-facing-own.yaml, obstacles: [{ ahead: [1.0, 0.0] }] }
    parameters: { FixedHead: { distance: 1.0 }, SelfLocator: { startPose: [1.5, 0.0, 3.1416] } }
    reference: { obstacleErrors.sector.std: 0.22792, obstacleErrors.grid.std: 0.0330 }
  - name: facing-own-2m
    label: { distance: 2.0, scene: facing-own }
    scenario: { file: ../scenarios/obstacle-accuracy-calibrated-facing-own.yaml, obstacles: [{ ahead: [2.0, 0.0] }] }
    parameters: { FixedHead: { distance: 2.0 }, SelfLocator: { startPose: [1.5, 0.0, 3.1416] } }
    reference: { obstacleErrors.sector.std: 0.2272, obstacleErrors.grid.std: 0.05069 }
  - name: facing-own-3m
    label: { distance: 3.0, scene: facing-own }
    scenario: { file: ../scenarios/obstacle-accuracy-calibrated-facing-own.yaml, obstacles: [{ ahead: [3.0, 0.0] }] }
    parameters: { FixedHead: { distance: 3.0 }, SelfLocator: { startPose: [1.5, 0.0, 3.1416] } }
    reference: { obstacleErrors.sector.std: 0.3830, obstacleErrors.grid.std: 0.19255 }
  - name: off-centre-1m
    label: { distance: 1.0, scene: off-centre }
    scenario: { file: ../scenarios/obstacle-accuracy-calibrated-off-centre.yaml, obstacles: [{ ahead: [1.0, 0.0] }] }
    parameters: { FixedHead: { distance: 1.0 }, SelfLocator: { startPose: [-1.5, 1.0, 0.0] } }
    reference: { obstacleErrors.sector.std: 0.22792, obstacleErrors.grid.std: 0.0330 }
  - name: off-centre-2m
    label: { distance: 2.0, scene: off-centre }
    scenario: { file: ../scenarios/obstacle-accuracy-calibrated-off-centre.yaml, obstacles: [{ ahead: [2.0, 0.0] }] }
    parameters: { FixedHead: { distance: 2.0 }, SelfLocator: { startPose: [-1.5, 1.0, 0.0] } }
    reference: { obstacleErrors.sector.std: 0.2272, obstacleErrors.grid.std: 0.05069 }
  - name: off-centre-3m
    label: { distance: 3.0, scene: off-centre }
    scenario: { file: ../scenarios/obstacle-accuracy-calibrated-off-centre.yaml, obstacles: [{ ahead: [3.0, 0.0] }] }
    parameters: { FixedHead: { distance: 3.0 }, SelfLocator: { startPose: [-1.5, 1.0, 0.0] } }
    reference: { obstacleErrors.sector.std: 0.3830, obstacleErrors.grid.std: 0.19255 }
  - name: diagonal-1m
    label: { distance: 1.0, scene: diagonal }
    scenario: { file: ../scenarios/obstacle-accuracy-calibrated-diagonal.yaml, obstacles: [{ ahead: [1.0, 0.0] }] }
    parameters: { FixedHead: { distance: 1.0 }, SelfLocator: { startPose: [-1.8, -1.0, 0.4] } }
    reference: { obstacleErrors.sector.std: 0.22792, obstacleErrors.grid.std: 0.0330 }
  - name: diagonal-2m
    label: { distance: 2.0, scene: diagonal }
    scenario: { file: ../scenarios/obstacle-accuracy-calibrated-diagonal.yaml, obstacles: [{ ahead: [2.0, 0.0] }] }
    parameters: { FixedHead: { distance: 2.0 }, SelfLocator: { startPose: [-1.8, -1.0, 0.4] } }
    reference: { obstacleErrors.sector.std: 0.2272, obstacleErrors.grid.std: 0.05069 }
  - name: diagonal-3m
    label: { distance: 3.0, scene: diagonal }
    scenario: { file: ../scenarios/obstacle-accuracy-calibrated-diagonal.yaml, obstacles: [{ ahead: [3.0, 0.0] }] }
    parameters: { FixedHead: { distance: 3.0 }, SelfLocator: { startPose: [-1.8, -1.0, 0.4] } }
    reference: { obstacleErrors.sector.std: 0.3830, obstacleErrors.grid.std: 0.19255 }
