extends: base.yaml
providers:
  Sum: Summer
parameters:
  Summer:
    inputs: [Raw, Doubled]
