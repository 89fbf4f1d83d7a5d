extends: base.yaml
parameters:
  Producer:
    stpe: 2
