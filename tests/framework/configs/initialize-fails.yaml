providers:
  Thrown: Thrower
parameters:
  Thrower: { failAtCycle: 0 }
