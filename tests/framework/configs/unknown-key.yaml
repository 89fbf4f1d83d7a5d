provders:
  Raw: Producer
