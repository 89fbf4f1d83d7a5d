# Observer USES Doubled, which nothing provides here: its handle keeps the default value.
providers:
  Raw: Producer
  Observed: Observer
