extends: base.yaml
providers:
  Doubled: Negator
parameters:
  Producer:
    repeat: 2
