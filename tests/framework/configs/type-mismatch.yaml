providers:
  Raw: Producer
  Message: TextReader
