// Scores cognition against the simulator's ground truth (REFERENCE.md "Evaluation metrics",
// docs/evaluation.md). The only module area allowed to require GroundTruth.
//
// Every metric averages over the cycles after the first `warmup` seconds; what happens during
// the warm-up still counts as history (a cell seen at 9 s is "seen within the last 10 s" at 12 s).
// A metric is computed only if the model it scores has a provider (provided() on a USES input).
//  - ballValidity: % of cycles with BallModel.valid and |position - true ball| <= ballTolerance;
//    ballValidityRaw: % of cycles with BallModel.valid.
//  - fieldObserved: per cycle, % of the playing field's coverage cells (cellSize grid over
//    length x width) whose centre lay inside the true camera's ground field of view, unoccluded,
//    within the last fieldWindow seconds; averaged over cycles.
//  - frontObserved: the same with frontWindow seconds over the coverage cells (of the carpet) whose
//    centre lies at a bearing within +-frontBearing and 0.2-1.5 m (frontMinDistance,
//    frontMaxDistance) from the TRUE robot pose of the cycle. frontObservable: the same share,
//    but a front cell counts when it was in the camera's line of sight (not occluded, by the rule
//    below, whatever the head angles) in any cycle of the window; no gaze can observe more, so it
//    is frontObserved's ceiling on the scenario. Line of sight is tested for the front cells only.
//    Field of view: CameraModel(CameraInfo).fieldOfViewPolygon(GroundTruth.cameraPose,
//    maxViewDistance), rasterised per cell row (even-odd rule on the cell centres). Occlusion: a
//    cell is hidden if the 2D segment from the camera's foot point to the cell centre enters the
//    circle of a GroundTruth robot or obstacle where the line of sight (falling linearly from the
//    camera height to 0 at the cell) is still below the cylinder's height, or if the centre lies
//    inside such a circle (the ground there is under the obstacle).
//  - localization: position RMSE, heading RMSE (wrapped difference) and the share (0-1) of cycles
//    with position error > lostThreshold, of RobotPose against GroundTruth.robotPose.
//  - map: per cycle, ObstacleList centroids are matched one-to-one to the true obstacles (other
//    robots, obstacle poles, and the field's goal posts and landmark poles, which the static layer
//    maps) greedily by increasing distance within matchRadius. precision = matches / reported and
//    recall = matches / true, both pooled over cycles; positionError = mean matched distance.
//    The breakdown (MapQuality.h): the same per distance band and obstacle kind, the trail behind
//    moving obstacles in ObstacleMap, and the cause of every false positive and miss.
//  - obstacleErrors (Table I): every sampleInterval seconds, for "grid" (ObstacleList centroids)
//    and "sector" (SectorObstacleModel obstacles: their field positions when the model had a valid
//    RobotPose, else their relative positions through the true robot pose), the distance of every
//    reported position to its true obstacle: the nearest true object (as for the map); with
//    errorTarget naming a GroundTruth object, only positions whose nearest true object is that
//    one are sampled (others belong to other objects). Population std, mean and count.
//  - unseen: recall for the opponents and obstacle poles the own camera has not seen for
//    unseenWindow seconds (UnseenRecall.h).
//  - ghosts: with ghostTarget naming a GroundTruth obstacle, how VisionObstacleLayer forgets it
//    (GhostMetric.h); from the first cycle, not after the warm-up.
//  - navigation: with a Path provider, collisions, time to the ball, path length against the
//    shortest way on the true map (from the first cycle) and pathObserved (after the warm-up)
//    (Navigation.h).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "GhostMetric.h"
#include "MapQuality.h"
#include "Navigation.h"
#include "Scoring.h"
#include "UnseenRecall.h"
#include "fovea/Module.h"
#include "fovea/math/Angle.h"
#include "fovea/math/CameraModel.h"
#include "fovea/math/Grid.h"
#include "fovea/math/PolygonFill.h"
#include "fovea/math/Pose2.h"
#include "representations/behavior/Path.h"
#include "representations/evaluation/EvaluationMetrics.h"
#include "representations/modeling/BallModel.h"
#include "representations/modeling/GameState.h"
#include "representations/modeling/ObstacleList.h"
#include "representations/modeling/ObstacleMap.h"
#include "representations/modeling/OccupancyLayer.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/SectorObstacleModel.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/GroundTruth.h"
#include "representations/platform/RobotDescription.h"

struct EvaluatorParameters {
  double warmup = 10.0;                          ///< s
  double ballTolerance = 0.5;                    ///< m
  double cellSize = 0.1;                         ///< m
  double fieldWindow = 10.0;                     ///< s
  double frontWindow = 3.0;                      ///< s
  double frontBearing = std::numbers::pi / 4.0;  ///< rad
  double frontMinDistance = 0.2;                 ///< m
  double frontMaxDistance = 1.5;                 ///< m
  double maxViewDistance = 12.0;                 ///< m
  double lostThreshold = 0.5;                    ///< m
  double matchRadius = 0.3;                      ///< m
  double sampleInterval = 0.5;                   ///< s
  std::string errorTarget;                       ///< GroundTruth object name, or empty: the nearest
  std::string ghostTarget;                       ///< GroundTruth object name, or empty: no ghost metric
  double ghostMargin = 0.15;                     ///< m
  double ghostThreshold = 0.7;                   ///< ObstacleMapFusion's default occupied threshold
  double ghostAwayAt = 22.0;                     ///< s
  double unseenWindow = 3.0;                     ///< s
  bool errorSamples = false;                     ///< list the map's errors at the sample times

  // The navigation metrics' own definitions (Navigation.h).
  double ballReach = NavigationSettings{}.ballReach;             ///< m
  double navigationCellSize = NavigationSettings{}.mapCellSize;  ///< m
  double pathCorridor = NavigationSettings{}.corridorWidth;      ///< m
  double pathAhead = NavigationSettings{}.corridorAhead;         ///< m
  double pathNear = NavigationSettings{}.corridorNear;           ///< m
  double pathWindow = NavigationSettings{}.window;               ///< s
  /// m beyond the robot's cylinder and the ball's radius at which the ball touches a foot (play
  /// metrics' firstBallContact; assumption: a foot's length, where a kick reaches it).
  double playContact = 0.1;
};

class Evaluator : public fovea::Module<EvaluatorParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&Evaluator::truth_).require(&Evaluator::frame_).require(&Evaluator::field_).require(&Evaluator::camera_);
    d.use(&Evaluator::pose_).use(&Evaluator::ball_).use(&Evaluator::obstacles_).use(&Evaluator::sectors_);
    d.use(&Evaluator::visionLayer_, "VisionObstacleLayer");
    d.use(&Evaluator::map_);
    d.use(&Evaluator::path_).use(&Evaluator::robot_).use(&Evaluator::game_);
    d.provide(&Evaluator::metrics_);
    d.parameter("warmup", &Params::warmup, "time at the start of a run that is not scored")
        .withUnit("s")
        .range(0.0, 3600.0);
    d.parameter("ballTolerance", &Params::ballTolerance, "largest ball model error that counts as valid")
        .withUnit("m")
        .range(0.0, 10.0);
    d.parameter("cellSize", &Params::cellSize, "coverage grid resolution").withUnit("m").range(0.01, 1.0);
    d.parameter("fieldWindow", &Params::fieldWindow, "a field cell counts as observed this long")
        .withUnit("s")
        .range(0.0, 3600.0);
    d.parameter("frontWindow", &Params::frontWindow, "a front cell counts as observed this long")
        .withUnit("s")
        .range(0.0, 3600.0);
    d.parameter("frontBearing", &Params::frontBearing, "half-angle of the robot's front")
        .withUnit("rad")
        .range(0.0, 3.15);
    d.parameter("frontMinDistance", &Params::frontMinDistance, "inner radius of the robot's front")
        .withUnit("m")
        .range(0.0, 10.0);
    d.parameter("frontMaxDistance", &Params::frontMaxDistance, "outer radius of the robot's front")
        .withUnit("m")
        .range(0.0, 10.0);
    d.parameter("maxViewDistance", &Params::maxViewDistance,
                "the field of view is clipped to this distance from the camera")
        .withUnit("m")
        .range(0.1, 100.0);
    d.parameter("lostThreshold", &Params::lostThreshold, "position error above which the robot counts as lost")
        .withUnit("m")
        .range(0.0, 100.0);
    d.parameter("matchRadius", &Params::matchRadius, "largest distance of a reported to a true obstacle that matches")
        .withUnit("m")
        .range(0.0, 10.0);
    d.parameter("sampleInterval", &Params::sampleInterval, "time between obstacle position error samples")
        .withUnit("s")
        .range(0.001, 3600.0);
    d.parameter("errorTarget", &Params::errorTarget,
                "GroundTruth robot or obstacle the position errors are measured to; empty: each position's nearest "
                "true object");
    d.parameter("ghostTarget", &Params::ghostTarget,
                "GroundTruth obstacle whose ghosts in VisionObstacleLayer are measured; empty: no ghost metric");
    d.parameter("ghostMargin", &Params::ghostMargin, "distance beyond the target's radius that is still the target")
        .withUnit("m")
        .range(0.0, 10.0);
    d.parameter("ghostThreshold", &Params::ghostThreshold, "occupancy probability above which a cell is occupied")
        .range(0.0, 1.0);
    d.parameter("ghostAwayAt", &Params::ghostAwayAt, "time the head turns away from the ghost target")
        .withUnit("s")
        .range(0.0, 3600.0);
    d.parameter("unseenWindow", &Params::unseenWindow, "an obstacle not seen this long counts as outside the own view")
        .withUnit("s")
        .range(0.0, 3600.0);
    d.parameter("errorSamples", &Params::errorSamples,
                "list every false positive and miss of ObstacleList with its cause at the sample times (map.errors)");
    d.parameter("ballReach", &Params::ballReach,
                "distance beyond the robot's cylinder at which the ball counts as reached")
        .withUnit("m")
        .range(0.0, 2.0);
    d.parameter("navigationCellSize", &Params::navigationCellSize, "cell size of the true map's shortest path")
        .withUnit("m")
        .range(0.01, 0.5);
    d.parameter("pathCorridor", &Params::pathCorridor, "half-width of the planned path's corridor")
        .withUnit("m")
        .range(0.0, 5.0);
    d.parameter("pathAhead", &Params::pathAhead, "length of the corridor along the planned path")
        .withUnit("m")
        .range(0.0, 20.0);
    d.parameter("pathNear", &Params::pathNear, "corridor cells nearer the robot than this are under it and left out")
        .withUnit("m")
        .range(0.0, 5.0);
    d.parameter("pathWindow", &Params::pathWindow, "a corridor cell counts as observed this long")
        .withUnit("s")
        .range(0.0, 3600.0);
    d.parameter("playContact", &Params::playContact,
                "distance beyond the robot's cylinder and the ball's radius at which the ball touches a foot (play)")
        .withUnit("m")
        .range(0.0, 1.0);
  }

  void initialize() override {
    if (params.frontMinDistance > params.frontMaxDistance) {
      throw std::invalid_argument("frontMinDistance exceeds frontMaxDistance: the robot's front would be empty");
    }
  }

  void update() override {
    const GroundTruth& truth = *truth_;
    const FieldDimensions& field = *field_;
    const double now = frame_->time;
    prepare(field);
    observe(truth, *camera_, now);
    const std::vector<TrueObject> objects = trueObjects(truth, field);
    quality_.observe(objects, truth, view_, now);
    unseen_.observe(truth, view_, now);
    // From the start, not after the warm-up: a ghost's life begins when the target first passes.
    if (!params.ghostTarget.empty() && visionLayer_.provided()) {
      ghosts_.update(*visionLayer_, truth, params.ghostTarget, now,
                     {params.ghostMargin, params.ghostThreshold, params.ghostAwayAt}, metrics_->ghosts);
      metrics_->hasGhosts = true;
    }
    // From the start, not after the warm-up: the walk to the ball begins with the run.
    const bool navigation = path_.provided() && robot_.provided();
    const NavigationSettings settings{params.ballReach, params.navigationCellSize, params.pathCorridor,
                                      params.pathAhead, params.pathNear,           params.pathWindow};
    if (navigation) {
      if (carpet_.cellCount() == 0) {
        const Eigen::Vector2d half(field.carpetHalfLength(), field.carpetHalfWidth());
        carpet_ = fovea::GridGeometry::covering(-half, half, params.navigationCellSize);
      }
      navigation_.observe(objects, truth, robot_->body.radius, now, carpet_, settings, metrics_->navigation, &*path_);
      metrics_->hasNavigation = true;
    }
    if (navigation && game_.provided()) scorePlay(truth, now, metrics_->navigation, metrics_->play);
    if (now < params.warmup) return;

    EvaluationMetrics& m = *metrics_;
    ++cycles_;
    m.cycles = cycles_;
    scoreCoverage(now, m);
    if (navigation) navigation_.scorePath(*path_, truth, grid_, lastSeen_, now, settings, m.navigation);
    if (m.hasPlay) m.play.pathObserved = m.navigation.pathObserved;
    if ((m.hasBall = ball_.provided())) scoreBall(truth, m);
    if ((m.hasLocalization = pose_.provided())) scoreLocalization(truth, m);
    const bool sample = now >= nextSample_;
    if ((m.hasMap = obstacles_.provided())) {
      scoreMap(objects, truth, field, now, sample, m);
      unseen_.score(truth, usedTrue_, now, params.unseenWindow, m.unseen);
    }
    if (sample) {
      // Fixed 500 ms steps from the first scored cycle; a gap in time restarts the steps.
      nextSample_ = std::isfinite(nextSample_) && nextSample_ + params.sampleInterval > now
                        ? nextSample_ + params.sampleInterval
                        : now + params.sampleInterval;
      sampleErrors(truth, objects, m);
    }
  }

 private:
  // The coverage grid covers the carpet; `inField_` marks the playing field's cells.
  void prepare(const FieldDimensions& field) {
    const Eigen::Vector2d half(field.carpetHalfLength(), field.carpetHalfWidth());
    const fovea::GridGeometry grid = fovea::GridGeometry::covering(-half, half, params.cellSize);
    if (grid == grid_) return;
    grid_ = grid;
    lastSeen_.assign(grid.cellCount(), -std::numeric_limits<double>::infinity());
    lastVisible_ = lastSeen_;
    inField_.assign(grid.cellCount(), 0);
    fieldCells_ = 0;
    for (std::size_t i = 0; i < grid.cellCount(); ++i) {
      const Eigen::Vector2d c = grid.centreOf(grid.cellAt(i));
      if (std::abs(c.x()) <= 0.5 * field.length && std::abs(c.y()) <= 0.5 * field.width) {
        inField_[i] = 1;
        ++fieldCells_;
      }
    }
  }

  // Marks the cells whose centres the true camera sees now.
  void observe(const GroundTruth& truth, const CameraInfo& info, double now) {
    const fovea::CameraModel camera(info.width, info.height, info.horizontalFov);
    const Eigen::Vector2d eye = truth.cameraPose.translation.head<2>();
    const double eyeHeight = truth.cameraPose.translation.z();
    occluders_.clear();
    for (const auto* list : {&truth.robots, &truth.obstacles})
      for (const GroundTruthObject& o : *list) occluders_.push_back(o);
    findFrontCells(truth.robotPose);
    for (const std::size_t i : frontCells_) {
      if (!occluded(occluders_, eye, eyeHeight, grid_.centreOf(grid_.cellAt(i)))) lastVisible_[i] = now;
    }

    view_ = camera.fieldOfViewPolygon(truth.cameraPose, params.maxViewDistance);
    fovea::fillPolygon(grid_, view_, {0, 0}, {grid_.columns() - 1, grid_.rows() - 1}, spans_);
    for (const fovea::CellSpan& span : spans_) {
      for (int column = span.first; column <= span.last; ++column) {
        const Eigen::Vector2d centre = grid_.centreOf({column, span.row});
        if (!occluded(occluders_, eye, eyeHeight, centre)) lastSeen_[grid_.index(column, span.row)] = now;
      }
    }
  }

  /// frontCells_: the coverage cells in front of the robot (frontBearing, frontMinDistance -
  /// frontMaxDistance), found once per cycle for the line of sight and the scores.
  void findFrontCells(const fovea::Pose2& robot) {
    frontCells_.clear();
    const fovea::Pose2 toRobot = robot.inverse();
    const Eigen::Vector2d reach = Eigen::Vector2d::Constant(params.frontMaxDistance);
    const fovea::CellIndex low = grid_.clamp(grid_.cellOf(robot.translation() - reach));
    const fovea::CellIndex high = grid_.clamp(grid_.cellOf(robot.translation() + reach));
    for (int row = low.y(); row <= high.y(); ++row) {
      for (int column = low.x(); column <= high.x(); ++column) {
        const Eigen::Vector2d local = toRobot * grid_.centreOf({column, row});
        const double distance = local.norm();
        if (distance < params.frontMinDistance || distance > params.frontMaxDistance) continue;
        if (std::abs(std::atan2(local.y(), local.x())) > params.frontBearing) continue;
        frontCells_.push_back(grid_.index(column, row));
      }
    }
  }

  void scoreCoverage(double now, EvaluationMetrics& m) {
    std::uint64_t fieldSeen = 0;
    for (std::size_t i = 0; i < lastSeen_.size(); ++i) {
      if (inField_[i] && now - lastSeen_[i] <= params.fieldWindow) ++fieldSeen;
    }
    fieldShareSum_ += percent(fieldSeen, fieldCells_);

    std::uint64_t frontSeen = 0;
    std::uint64_t frontVisible = 0;
    for (const std::size_t i : frontCells_) {
      if (now - lastSeen_[i] <= params.frontWindow) ++frontSeen;
      if (now - lastVisible_[i] <= params.frontWindow) ++frontVisible;
    }
    frontShareSum_ += percent(frontSeen, frontCells_.size());
    frontVisibleSum_ += percent(frontVisible, frontCells_.size());
    m.fieldObserved = fieldShareSum_ / static_cast<double>(cycles_);
    m.frontObserved = frontShareSum_ / static_cast<double>(cycles_);
    m.frontObservable = frontVisibleSum_ / static_cast<double>(cycles_);
  }

  void scoreBall(const GroundTruth& truth, EvaluationMetrics& m) {
    const BallModel& ball = *ball_;
    if (ball.valid) {
      ++ballValid_;
      if ((ball.position - truth.ballPosition).norm() <= params.ballTolerance) ++ballCorrect_;
    }
    m.ballValidity = percent(ballCorrect_, cycles_);
    m.ballValidityRaw = percent(ballValid_, cycles_);
  }

  void scoreLocalization(const GroundTruth& truth, EvaluationMetrics& m) {
    const RobotPose& pose = *pose_;
    const double position = std::hypot(pose.x - truth.robotPose.x, pose.y - truth.robotPose.y);
    const double heading = fovea::angleDifference(pose.theta, truth.robotPose.theta);
    positionSquares_ += position * position;
    headingSquares_ += heading * heading;
    if (!(position <= params.lostThreshold)) ++lost_;
    const auto n = static_cast<double>(cycles_);
    m.localization.positionRmse = std::sqrt(positionSquares_ / n);
    m.localization.headingRmse = std::sqrt(headingSquares_ / n);
    m.localization.lostShare = static_cast<double>(lost_) / n;
  }

  void scoreMap(const std::vector<TrueObject>& objects, const GroundTruth& truth, const FieldDimensions& field,
                double now, bool sample, EvaluationMetrics& m) {
    const std::vector<Obstacle>& reported = obstacles_->obstacles;
    pairs_.clear();
    for (std::size_t r = 0; r < reported.size(); ++r) {
      for (std::size_t t = 0; t < objects.size(); ++t) {
        const double d = (reported[r].centroid - objects[t].position).norm();
        if (d <= params.matchRadius) pairs_.push_back({d, r, t});
      }
    }
    std::sort(pairs_.begin(), pairs_.end(), [](const Pair& a, const Pair& b) {
      return a.distance != b.distance ? a.distance < b.distance
                                      : (a.reported != b.reported ? a.reported < b.reported : a.truth < b.truth);
    });
    matching_.reportedTo.assign(reported.size(), Matching::kUnmatched);
    matching_.trueTo.assign(objects.size(), Matching::kUnmatched);
    usedTrue_.assign(objects.size(), 0);
    for (const Pair& p : pairs_) {
      if (matching_.reportedTo[p.reported] != Matching::kUnmatched || matching_.trueTo[p.truth] != Matching::kUnmatched)
        continue;
      matching_.reportedTo[p.reported] = p.truth;
      matching_.trueTo[p.truth] = p.reported;
      usedTrue_[p.truth] = 1;
      ++matches_;
      matchedDistance_ += p.distance;
    }
    reportedTotal_ += reported.size();
    trueTotal_ += objects.size();
    m.map.precision = reportedTotal_ ? static_cast<double>(matches_) / static_cast<double>(reportedTotal_) : 1.0;
    m.map.recall = trueTotal_ ? static_cast<double>(matches_) / static_cast<double>(trueTotal_) : 1.0;
    m.map.positionError = matches_ ? matchedDistance_ / static_cast<double>(matches_) : 0.0;
    quality_.score(reported, objects, matching_, truth, field, map_.provided() ? &*map_ : nullptr, now,
                   sample && params.errorSamples, m.map);
  }

  void sampleErrors(const GroundTruth& truth, const std::vector<TrueObject>& objects, EvaluationMetrics& m) {
    auto sample = [&](Accumulator& errors, const Eigen::Vector2d& position) {
      if (objects.empty()) return;
      std::size_t nearest = 0;
      for (std::size_t t = 1; t < objects.size(); ++t) {
        if ((objects[t].position - position).squaredNorm() < (objects[nearest].position - position).squaredNorm())
          nearest = t;
      }
      if (!params.errorTarget.empty() && objects[nearest].name != params.errorTarget) return;
      errors.add((objects[nearest].position - position).norm());
    };
    if (obstacles_.provided()) {
      for (const Obstacle& o : obstacles_->obstacles) sample(gridErrors_, o.centroid);
      m.obstacleErrors.models["grid"] = gridErrors_.statistics();
    }
    if (sectors_.provided()) {
      const SectorObstacleModel& sectors = *sectors_;
      for (const SectorObstacle& o : sectors.obstacles)
        sample(sectorErrors_, sectors.fieldValid ? o.field : truth.robotPose * o.relative);
      m.obstacleErrors.models["sector"] = sectorErrors_.statistics();
    }
  }

  struct Pair {
    double distance;
    std::size_t reported;
    std::size_t truth;
  };

  fovea::In<GroundTruth> truth_;
  fovea::In<FrameInfo> frame_;
  fovea::In<FieldDimensions> field_;
  fovea::In<CameraInfo> camera_;
  fovea::In<RobotPose> pose_;
  fovea::In<BallModel> ball_;
  fovea::In<ObstacleList> obstacles_;
  fovea::In<SectorObstacleModel> sectors_;
  fovea::In<OccupancyLayer> visionLayer_;
  fovea::In<ObstacleMap> map_;
  fovea::In<Path> path_;
  fovea::In<RobotDescription> robot_;
  fovea::Out<EvaluationMetrics> metrics_;

  fovea::GridGeometry grid_;
  std::vector<double> lastSeen_;         ///< s, per coverage cell; -inf: never
  std::vector<std::size_t> frontCells_;  ///< this cycle's front cells (findFrontCells)
  std::vector<double> lastVisible_;      ///< s, per coverage cell: last in the line of sight (front cells only)
  std::vector<std::uint8_t> inField_;
  std::uint64_t fieldCells_ = 0;
  std::vector<GroundTruthObject> occluders_;
  std::vector<fovea::CellSpan> spans_;
  std::vector<Eigen::Vector2d> view_;  ///< this cycle's true ground field of view
  MapQuality quality_;
  std::uint64_t cycles_ = 0;
  double fieldShareSum_ = 0.0;
  double frontShareSum_ = 0.0;
  double frontVisibleSum_ = 0.0;
  std::uint64_t ballValid_ = 0;
  std::uint64_t ballCorrect_ = 0;
  double positionSquares_ = 0.0;
  double headingSquares_ = 0.0;
  std::uint64_t lost_ = 0;
  std::vector<Pair> pairs_;
  Matching matching_;
  std::vector<std::uint8_t> usedTrue_;  ///< per true object, matched this cycle (for UnseenRecall)
  std::uint64_t matches_ = 0;
  double matchedDistance_ = 0.0;
  std::uint64_t reportedTotal_ = 0;
  std::uint64_t trueTotal_ = 0;
  double nextSample_ = -std::numeric_limits<double>::infinity();
  Accumulator gridErrors_;
  Accumulator sectorErrors_;
  GhostMetric ghosts_;
  UnseenRecall unseen_;
  Navigation navigation_;
  fovea::GridGeometry carpet_;  ///< the true map's grid (navigation)
  fovea::In<GameState> game_;
  double playingSince_ = -1.0;  ///< s, the first playing cycle
  double lastTime_ = -1.0;      ///< s, the previous cycle (playingSeconds)

  // From the start, not after the warm-up: the kick-off's ball contact may come early.
  void scorePlay(const GroundTruth& truth, double now, const NavigationMetrics& navigation, PlayMetrics& play) {
    const GameState& game = *game_;
    const bool playing = game.connected && game.state == GameState::State::playing;
    if (playing && lastTime_ >= 0.0) play.playingSeconds += now - lastTime_;
    lastTime_ = now;
    if (playing && playingSince_ < 0.0) playingSince_ = now;
    const double touch = robot_->body.radius + truth.ballRadius + params.playContact;
    if (playing && play.firstBallContact < 0.0 && (truth.ballPosition - truth.robotPose.translation()).norm() <= touch)
      play.firstBallContact = now - playingSince_;
    play.collisions = navigation.collisions;
    play.collisionSeconds = navigation.collisionSeconds;
    if (game.connected) {
      play.goals = game.ownScore;
      play.goalsAgainst = game.opponentScore;
    }
    metrics_->hasPlay = true;
  }
};

FOVEA_MODULE(Evaluator, "Scores ball, coverage, localization and obstacle models against the simulator's ground truth")
