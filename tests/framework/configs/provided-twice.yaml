providers:
  Raw: Producer
  Twin: Twin
