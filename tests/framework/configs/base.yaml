# A valid pipeline of test plugins: Producer -> Doubler, and Echo reading Doubled a cycle late.
providers:
  Raw: Producer
  Doubled: Doubler
  Echo: Echo
parameters:
  Producer: { step: 1.5 }
