# A match (docs/match.md): the striker pipeline with roles agreed by the team (team-striker.yaml),
# the GameController in the loop and the match behaviour: robots stand in initial and set, walk
# to their kick-off positions in ready, play their role in playing (the striker kicks towards the
# opponent goal, the goalie keeps the goal-area line, the supporter holds between ball and own
# goal) and stop when finished or penalised.
extends: team-striker.yaml
scenario: scenarios/match.yaml
providers:
  GameState: GameControllerReceiver
  NavigationTarget: MatchBehavior
  KickRequest: MatchBehavior
  # Teammates share what they see (docs/mapping.md "Shared layer"): the robots they detected,
  # from the standard message's `others`, as a fourth layer of the fusion.
  SharedObstacleLayer: SharedObstacleMapper
parameters:
  ObstacleMapFusion: { layers: [VisionObstacleLayer, StaticObstacleLayer, TeammateObstacleLayer, SharedObstacleLayer] }
  # The simulated GameController broadcasts on loopback; without a `port` here each simulation
  # gives its GameController and robots free ports of their own, as team messages get.
  GameControllerReceiver: { bindAddress: 127.255.255.255, teamNumber: 1 }
