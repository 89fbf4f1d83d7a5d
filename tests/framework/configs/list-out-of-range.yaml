extends: base.yaml
parameters:
  Producer:
    weights: [1, 20]
