extends: base.yaml
providers:
  Polynomial: Polynomial
parameters:
  Polynomial:
    digits: [Doubled, Raw]
