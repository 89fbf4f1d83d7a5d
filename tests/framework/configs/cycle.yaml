providers:
  A: CycleA
  B: CycleB
