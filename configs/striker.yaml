# The full pipeline with the striker walking: to the ball round the obstacles on the fused map
# (Striker -> NavigationTarget, ObstacleTracker -> TrackedObstacles, PathPlanner -> Path,
# PathFollower -> WalkRequest), stopping lined up
# behind the ball for a kick towards the opponent goal. The other robots of the scene keep their
# own behaviours (docs/navigation.md).
extends: paper.yaml
providers:
  NavigationTarget: Striker
  TrackedObstacles: ObstacleTracker
  Path: PathPlanner
  WalkRequest: PathFollower
