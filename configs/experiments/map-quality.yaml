# ObstacleList precision and recall per scene, distance band and obstacle kind, the trail behind a
# walking robot and the causes of false positives and misses (docs/evaluation.md "map quality"),
# on the Fig. 2 scene and four crowded or awkward scenes of its own. Schema: docs/experiments.md.
description: "map quality: precision/recall per scene, band and kind, trail, error causes"
report: map-quality
pipeline: ../paper.yaml
seeds: 5
duration: 60.0
metrics: [map.precision, map.recall, map.trail.mean]
variants:
  - name: fig2
    parameters: { Evaluator: { errorSamples: true } }
  - name: crowded-own-half
    scenario: { file: ../scenarios/crowded-own-half.yaml }
    parameters: { Evaluator: { errorSamples: true } }
  - name: walking-robot
    scenario: { file: ../scenarios/walking-robot.yaml }
    parameters: { Evaluator: { errorSamples: true } }
  - name: field-edge
    scenario: { file: ../scenarios/field-edge.yaml }
    parameters: { Evaluator: { errorSamples: true } }
  - name: side-by-side
    scenario: { file: ../scenarios/side-by-side.yaml }
    parameters: { Evaluator: { errorSamples: true } }
  - name: crowded-far-half
    scenario: { file: ../scenarios/crowded-far-half.yaml }
    parameters: { Evaluator: { errorSamples: true } }
