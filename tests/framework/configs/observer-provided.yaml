extends: base.yaml
providers:
  Observed: Observer
