providers:
  Raw: Doubler
