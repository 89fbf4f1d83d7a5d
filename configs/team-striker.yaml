# The striker pipeline (striker.yaml) with roles agreed by the team (docs/team.md): the keeper
# stays goalie, and of the two field players the one with the shorter time to the ball strikes
# and walks to it while the other keeps its place.
extends: striker.yaml
parameters:
  RoleProvider: { mode: team }
