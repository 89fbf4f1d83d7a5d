extends: base.yaml
providers:
  Raw: off
