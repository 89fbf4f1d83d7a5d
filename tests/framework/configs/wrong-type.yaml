extends: base.yaml
parameters:
  Producer:
    step: fast
