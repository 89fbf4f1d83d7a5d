# Doubler provides 'Doubled'; this line asks it for 'Doubeld'.
providers:
  Raw: Producer
  Doubeld: Doubler
