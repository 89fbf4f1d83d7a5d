providers:
  Raw: Producer
  Doubled: Dobler
