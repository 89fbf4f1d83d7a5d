# The striker walks to the ball through crowded scenes with walking opponents (docs/navigation.md):
# every gaze policy (active with the path term, active without it, look-at-ball, scan pattern) on
# every map source the planner can be given (the fused grid, the sector model as a map, the ground
# truth as a map: a reference no robot has), on three scenes. The report pools the scenes of a
# policy and map; each figure is the mean over the runs (collisions: the total).
# Schema: docs/experiments.md. Variant names: <policy>.<map>.<scene>.
description: "navigation: collisions, time to the ball, path length per gaze policy and map source"
report: navigation
pipeline: pipelines/navigation.yaml
seeds: 10
duration: 40.0
metrics: [navigation.collisions, navigation.collisionSeconds, navigation.timeToBall, navigation.pathLengthRatio, ballValidity, navigation.pathObserved]
variants:
  - name: ActiveGazeControl.grid.centre
    label: { policy: ActiveGazeControl, map: grid, scene: centre }
    providers: { HeadMotionRequest: ActiveGazeControl }
    scenario: { file: ../scenarios/navigation-crowd-centre.yaml }
  - name: ActiveGazeControl.grid.wing
    label: { policy: ActiveGazeControl, map: grid, scene: wing }
    providers: { HeadMotionRequest: ActiveGazeControl }
    scenario: { file: ../scenarios/navigation-crowd-wing.yaml }
  - name: ActiveGazeControl.grid.goal
    label: { policy: ActiveGazeControl, map: grid, scene: goal }
    providers: { HeadMotionRequest: ActiveGazeControl }
    scenario: { file: ../scenarios/navigation-crowd-goal.yaml }
  - name: ActiveGazeControl.sector.centre
    label: { policy: ActiveGazeControl, map: sector, scene: centre }
    providers: { HeadMotionRequest: ActiveGazeControl, SectorObstacleModel: SectorObstacleModel, SectorObstacleMap: SectorObstacleMapper }
    parameters: { PathPlanner: { maps: [SectorObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-centre.yaml }
  - name: ActiveGazeControl.sector.wing
    label: { policy: ActiveGazeControl, map: sector, scene: wing }
    providers: { HeadMotionRequest: ActiveGazeControl, SectorObstacleModel: SectorObstacleModel, SectorObstacleMap: SectorObstacleMapper }
    parameters: { PathPlanner: { maps: [SectorObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-wing.yaml }
  - name: ActiveGazeControl.sector.goal
    label: { policy: ActiveGazeControl, map: sector, scene: goal }
    providers: { HeadMotionRequest: ActiveGazeControl, SectorObstacleModel: SectorObstacleModel, SectorObstacleMap: SectorObstacleMapper }
    parameters: { PathPlanner: { maps: [SectorObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-goal.yaml }
  - name: ActiveGazeControl.truth.centre
    label: { policy: ActiveGazeControl, map: truth, scene: centre }
    providers: { HeadMotionRequest: ActiveGazeControl, TrueObstacleMap: GroundTruthObstacleMapper }
    parameters: { PathPlanner: { maps: [TrueObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-centre.yaml }
  - name: ActiveGazeControl.truth.wing
    label: { policy: ActiveGazeControl, map: truth, scene: wing }
    providers: { HeadMotionRequest: ActiveGazeControl, TrueObstacleMap: GroundTruthObstacleMapper }
    parameters: { PathPlanner: { maps: [TrueObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-wing.yaml }
  - name: ActiveGazeControl.truth.goal
    label: { policy: ActiveGazeControl, map: truth, scene: goal }
    providers: { HeadMotionRequest: ActiveGazeControl, TrueObstacleMap: GroundTruthObstacleMapper }
    parameters: { PathPlanner: { maps: [TrueObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-goal.yaml }
  - name: ActiveGazeControl-noPath.grid.centre
    label: { policy: ActiveGazeControl-noPath, map: grid, scene: centre }
    providers: { HeadMotionRequest: ActiveGazeControl }
    parameters: { EntropyMapProvider: { pathGain: 0.0 } }
    scenario: { file: ../scenarios/navigation-crowd-centre.yaml }
  - name: ActiveGazeControl-noPath.grid.wing
    label: { policy: ActiveGazeControl-noPath, map: grid, scene: wing }
    providers: { HeadMotionRequest: ActiveGazeControl }
    parameters: { EntropyMapProvider: { pathGain: 0.0 } }
    scenario: { file: ../scenarios/navigation-crowd-wing.yaml }
  - name: ActiveGazeControl-noPath.grid.goal
    label: { policy: ActiveGazeControl-noPath, map: grid, scene: goal }
    providers: { HeadMotionRequest: ActiveGazeControl }
    parameters: { EntropyMapProvider: { pathGain: 0.0 } }
    scenario: { file: ../scenarios/navigation-crowd-goal.yaml }
  - name: ActiveGazeControl-noPath.sector.centre
    label: { policy: ActiveGazeControl-noPath, map: sector, scene: centre }
    providers: { HeadMotionRequest: ActiveGazeControl, SectorObstacleModel: SectorObstacleModel, SectorObstacleMap: SectorObstacleMapper }
    parameters: { EntropyMapProvider: { pathGain: 0.0 }, PathPlanner: { maps: [SectorObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-centre.yaml }
  - name: ActiveGazeControl-noPath.sector.wing
    label: { policy: ActiveGazeControl-noPath, map: sector, scene: wing }
    providers: { HeadMotionRequest: ActiveGazeControl, SectorObstacleModel: SectorObstacleModel, SectorObstacleMap: SectorObstacleMapper }
    parameters: { EntropyMapProvider: { pathGain: 0.0 }, PathPlanner: { maps: [SectorObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-wing.yaml }
  - name: ActiveGazeControl-noPath.sector.goal
    label: { policy: ActiveGazeControl-noPath, map: sector, scene: goal }
    providers: { HeadMotionRequest: ActiveGazeControl, SectorObstacleModel: SectorObstacleModel, SectorObstacleMap: SectorObstacleMapper }
    parameters: { EntropyMapProvider: { pathGain: 0.0 }, PathPlanner: { maps: [SectorObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-goal.yaml }
  - name: ActiveGazeControl-noPath.truth.centre
    label: { policy: ActiveGazeControl-noPath, map: truth, scene: centre }
    providers: { HeadMotionRequest: ActiveGazeControl, TrueObstacleMap: GroundTruthObstacleMapper }
    parameters: { EntropyMapProvider: { pathGain: 0.0 }, PathPlanner: { maps: [TrueObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-centre.yaml }
  - name: ActiveGazeControl-noPath.truth.wing
    label: { policy: ActiveGazeControl-noPath, map: truth, scene: wing }
    providers: { HeadMotionRequest: ActiveGazeControl, TrueObstacleMap: GroundTruthObstacleMapper }
    parameters: { EntropyMapProvider: { pathGain: 0.0 }, PathPlanner: { maps: [TrueObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-wing.yaml }
  - name: ActiveGazeControl-noPath.truth.goal
    label: { policy: ActiveGazeControl-noPath, map: truth, scene: goal }
    providers: { HeadMotionRequest: ActiveGazeControl, TrueObstacleMap: GroundTruthObstacleMapper }
    parameters: { EntropyMapProvider: { pathGain: 0.0 }, PathPlanner: { maps: [TrueObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-goal.yaml }
  - name: LookAtBall.grid.centre
    label: { policy: LookAtBall, map: grid, scene: centre }
    providers: { HeadMotionRequest: LookAtBall }
    scenario: { file: ../scenarios/navigation-crowd-centre.yaml }
  - name: LookAtBall.grid.wing
    label: { policy: LookAtBall, map: grid, scene: wing }
    providers: { HeadMotionRequest: LookAtBall }
    scenario: { file: ../scenarios/navigation-crowd-wing.yaml }
  - name: LookAtBall.grid.goal
    label: { policy: LookAtBall, map: grid, scene: goal }
    providers: { HeadMotionRequest: LookAtBall }
    scenario: { file: ../scenarios/navigation-crowd-goal.yaml }
  - name: LookAtBall.sector.centre
    label: { policy: LookAtBall, map: sector, scene: centre }
    providers: { HeadMotionRequest: LookAtBall, SectorObstacleModel: SectorObstacleModel, SectorObstacleMap: SectorObstacleMapper }
    parameters: { PathPlanner: { maps: [SectorObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-centre.yaml }
  - name: LookAtBall.sector.wing
    label: { policy: LookAtBall, map: sector, scene: wing }
    providers: { HeadMotionRequest: LookAtBall, SectorObstacleModel: SectorObstacleModel, SectorObstacleMap: SectorObstacleMapper }
    parameters: { PathPlanner: { maps: [SectorObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-wing.yaml }
  - name: LookAtBall.sector.goal
    label: { policy: LookAtBall, map: sector, scene: goal }
    providers: { HeadMotionRequest: LookAtBall, SectorObstacleModel: SectorObstacleModel, SectorObstacleMap: SectorObstacleMapper }
    parameters: { PathPlanner: { maps: [SectorObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-goal.yaml }
  - name: LookAtBall.truth.centre
    label: { policy: LookAtBall, map: truth, scene: centre }
    providers: { HeadMotionRequest: LookAtBall, TrueObstacleMap: GroundTruthObstacleMapper }
    parameters: { PathPlanner: { maps: [TrueObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-centre.yaml }
  - name: LookAtBall.truth.wing
    label: { policy: LookAtBall, map: truth, scene: wing }
    providers: { HeadMotionRequest: LookAtBall, TrueObstacleMap: GroundTruthObstacleMapper }
    parameters: { PathPlanner: { maps: [TrueObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-wing.yaml }
  - name: LookAtBall.truth.goal
    label: { policy: LookAtBall, map: truth, scene: goal }
    providers: { HeadMotionRequest: LookAtBall, TrueObstacleMap: GroundTruthObstacleMapper }
    parameters: { PathPlanner: { maps: [TrueObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-goal.yaml }
  - name: ScanPattern.grid.centre
    label: { policy: ScanPattern, map: grid, scene: centre }
    providers: { HeadMotionRequest: ScanPattern }
    scenario: { file: ../scenarios/navigation-crowd-centre.yaml }
  - name: ScanPattern.grid.wing
    label: { policy: ScanPattern, map: grid, scene: wing }
    providers: { HeadMotionRequest: ScanPattern }
    scenario: { file: ../scenarios/navigation-crowd-wing.yaml }
  - name: ScanPattern.grid.goal
    label: { policy: ScanPattern, map: grid, scene: goal }
    providers: { HeadMotionRequest: ScanPattern }
    scenario: { file: ../scenarios/navigation-crowd-goal.yaml }
  - name: ScanPattern.sector.centre
    label: { policy: ScanPattern, map: sector, scene: centre }
    providers: { HeadMotionRequest: ScanPattern, SectorObstacleModel: SectorObstacleModel, SectorObstacleMap: SectorObstacleMapper }
    parameters: { PathPlanner: { maps: [SectorObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-centre.yaml }
  - name: ScanPattern.sector.wing
    label: { policy: ScanPattern, map: sector, scene: wing }
    providers: { HeadMotionRequest: ScanPattern, SectorObstacleModel: SectorObstacleModel, SectorObstacleMap: SectorObstacleMapper }
    parameters: { PathPlanner: { maps: [SectorObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-wing.yaml }
  - name: ScanPattern.sector.goal
    label: { policy: ScanPattern, map: sector, scene: goal }
    providers: { HeadMotionRequest: ScanPattern, SectorObstacleModel: SectorObstacleModel, SectorObstacleMap: SectorObstacleMapper }
    parameters: { PathPlanner: { maps: [SectorObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-goal.yaml }
  - name: ScanPattern.truth.centre
    label: { policy: ScanPattern, map: truth, scene: centre }
    providers: { HeadMotionRequest: ScanPattern, TrueObstacleMap: GroundTruthObstacleMapper }
    parameters: { PathPlanner: { maps: [TrueObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-centre.yaml }
  - name: ScanPattern.truth.wing
    label: { policy: ScanPattern, map: truth, scene: wing }
    providers: { HeadMotionRequest: ScanPattern, TrueObstacleMap: GroundTruthObstacleMapper }
    parameters: { PathPlanner: { maps: [TrueObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-wing.yaml }
  - name: ScanPattern.truth.goal
    label: { policy: ScanPattern, map: truth, scene: goal }
    providers: { HeadMotionRequest: ScanPattern, TrueObstacleMap: GroundTruthObstacleMapper }
    parameters: { PathPlanner: { maps: [TrueObstacleMap] } }
    scenario: { file: ../scenarios/navigation-crowd-goal.yaml }
