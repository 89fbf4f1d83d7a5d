providers:
  Doubled: Doubler
