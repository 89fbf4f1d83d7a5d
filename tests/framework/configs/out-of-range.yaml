extends: base.yaml
parameters:
  Producer:
    step: 500
