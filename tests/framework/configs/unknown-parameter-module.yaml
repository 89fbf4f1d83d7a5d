extends: base.yaml
parameters:
  Prodcer:
    step: 2
