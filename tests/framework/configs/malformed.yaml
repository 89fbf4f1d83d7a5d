providers:
  Raw: Producer
  Doubled: [Doubler
