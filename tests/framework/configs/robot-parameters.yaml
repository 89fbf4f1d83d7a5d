# A scenario robot's own parameters are checked like the pipeline file's.
scenario: robot-parameters-scenario.txt
providers:
  Raw: Producer
