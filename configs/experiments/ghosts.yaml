# How the vision layer forgets: ghost lifetime and reset time of the counting model beside
# OctoMap's clamped log-odds rule, with and without decay. The paper gives no figures to compare.
# Schema: docs/experiments.md.
description: "a pole crossing the view 1.5 m ahead at 0.2 m/s, then the head turned away for 10 s"
report: ghosts
pipeline: pipelines/ghosts.yaml
seeds: 1
duration: 32.0
metrics: [ghosts]
variants:
  - name: counting
    label: { updateRule: counting, reliabilityTimeout: 4.0 }
    parameters: { VisionObstacleMapper: { updateRule: counting, reliabilityTimeout: 4.0 } }
  - name: octomap
    label: { updateRule: octomap, reliabilityTimeout: 0.0 }
    parameters: { VisionObstacleMapper: { updateRule: octomap, reliabilityTimeout: 0.0 } }
  - name: octomap+decay
    label: { updateRule: octomap, reliabilityTimeout: 4.0 }
    parameters: { VisionObstacleMapper: { updateRule: octomap, reliabilityTimeout: 4.0 } }
