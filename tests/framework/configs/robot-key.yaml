# The scenario names the robots' descriptions; a pipeline-level `robot:` was never read.
robot: ../../../robots/dd2010.yaml
providers: {}
