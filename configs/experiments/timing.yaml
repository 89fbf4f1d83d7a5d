# Fig. 6 (paper VII-D, docs/gaze.md): per-cycle time of obstacle mapping and entropy map
# estimation in a simulated match, goalie until 160 s, then striker (--switch moves it).
# Schema: docs/experiments.md.
description: "Fig. 6: per-cycle time of obstacle mapping and entropy map estimation in a match"
report: timing
pipeline: pipelines/timing.yaml
seeds: 1
duration: 240.0
metrics: [moduleTimes]
variants:
  - name: match
    parameters: { RoleProvider: { initialRole: goalie, laterRole: striker, switchTime: 160.0 } }
