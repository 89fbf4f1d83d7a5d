// The robot-centric sector obstacle model, the baseline of the paper's Table I (after B-Human's
// ObstacleWheelProvider of 2013: 6 deg sectors out to 2.7 m, a seen count decremented every 1.2 s).
// The 2.7 m default is B-Human's, for the planner's sector map; the paper's own baseline is not
// B-Human's and reported its pole in all three of Table I's experiments, so Table I's pipeline sets
// maxDistance to cover the field (docs/experiments.md "Table I").
//
// Per cycle:
//  1. Motion: the odometry delta since the last cycle moves every remembered obstacle point into
//     the new robot frame (p' = delta^-1 p); points are then sorted into the sectors again, the
//     nearer one winning where two meet; points beyond maxDistance are dropped.
//  2. Ageing: at every multiple of ageingInterval seconds of FrameInfo time each seen count drops
//     by one; a sector at zero is empty.
//  3. Observation, once per image (a percept no newer than the last is a dropped frame's repeat):
//     each ObstaclePercept scanline that ended on an obstacle within maxDistance votes for the
//     sector of its endpoint's bearing (a foot below the image: the middle of the segment it can
//     lie on, groundNear .. groundEnd); per sector the nearest endpoint of the cycle replaces the
//     stored point, at the sector's centre bearing (the model stores a distance per
//     sector, which is where its quantisation error comes from), and the seen count rises by one
//     up to maxSeenCount. Free scanlines clear nothing: a ray passing beside an obstacle in the
//     same 6 deg sector would otherwise erase it.
//  4. Report: every sector whose seen count reaches reportSeenCount is an obstacle, robot-relative
//     and, when RobotPose has a provider and is valid, in the field frame.
// Non-finite scanlines and odometry are ignored; an odometry jump above maxOdometryStep (a reset
// of the odometry frame) is not applied.

#include "representations/modeling/SectorObstacleModel.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include "fovea/Module.h"
#include "fovea/math/Pose2.h"
#include "representations/modeling/RobotPose.h"
#include "representations/perception/ObstaclePercept.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/OdometryData.h"

struct SectorObstacleModelParameters {
  double sectorWidth = 6.0 * std::numbers::pi / 180.0;  ///< rad
  double maxDistance = 2.7;                             ///< m
  double ageingInterval = 1.2;                          ///< s
  int maxSeenCount = 3;
  int reportSeenCount = 1;
  double maxOdometryStep = 0.5;  ///< m per cycle
};

// The module shares its name with the representation it provides; inside this namespace the name
// means the module, and ::SectorObstacleModel the representation.
namespace sector {

class SectorObstacleModel : public fovea::Module<SectorObstacleModelParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&SectorObstacleModel::percept_)
        .require(&SectorObstacleModel::frame_)
        .require(&SectorObstacleModel::odometry_);
    d.use(&SectorObstacleModel::pose_);
    d.provide(&SectorObstacleModel::model_);
    d.parameter("sectorWidth", &Params::sectorWidth, "angular width of a sector").withUnit("rad").range(0.005, 1.6);
    d.parameter("maxDistance", &Params::maxDistance, "radius of the model").withUnit("m").range(0.1, 20.0);
    d.parameter("ageingInterval", &Params::ageingInterval, "time between decrements of every seen count")
        .withUnit("s")
        .range(0.01, 60.0);
    d.parameter("maxSeenCount", &Params::maxSeenCount, "cap of a sector's seen count").range(1, 1000);
    d.parameter("reportSeenCount", &Params::reportSeenCount,
                "seen count from which a sector is reported as an obstacle")
        .range(1, 1000);
    d.parameter("maxOdometryStep", &Params::maxOdometryStep,
                "odometry steps longer than this per cycle are not applied")
        .withUnit("m")
        .range(0.0, 10.0);
  }

  void initialize() override {
    if (params.reportSeenCount > params.maxSeenCount) {
      throw std::invalid_argument("reportSeenCount (" + std::to_string(params.reportSeenCount) +
                                  ") exceeds maxSeenCount (" + std::to_string(params.maxSeenCount) +
                                  "); no sector could ever be reported");
    }
    count_ = static_cast<std::size_t>(std::ceil(2.0 * std::numbers::pi / params.sectorWidth - 1e-9));
  }

  void update() override {
    ::SectorObstacleModel& model = *model_;
    const double now = frame_->time;
    if (model.sectors.size() != count_) model.sectors.assign(count_, ObstacleSector{});
    model.sectorWidth = params.sectorWidth;
    model.maxDistance = params.maxDistance;
    model.time = now;

    move(model, odometry_->pose);
    age(model, now);
    // A dropped frame hands the cycle the previous image again; its scanlines carry that image's
    // time and voted already (a second vote would count one view as two).
    if (!lastPerceptTime_ || percept_->time > *lastPerceptTime_) {
      lastPerceptTime_ = percept_->time;
      observe(model, now);
    }
    report(model);
  }

 private:
  fovea::In<ObstaclePercept> percept_;
  fovea::In<FrameInfo> frame_;
  fovea::In<OdometryData> odometry_;
  fovea::In<RobotPose> pose_;
  fovea::Out<::SectorObstacleModel> model_;

  std::size_t sectorOf(const Eigen::Vector2d& p) const {
    const double bearing = std::atan2(p.y(), p.x());
    const auto k = static_cast<std::size_t>(std::floor((bearing + std::numbers::pi) / params.sectorWidth));
    return std::min(k, count_ - 1);
  }
  double centreOf(std::size_t k) const {
    return -std::numbers::pi + (static_cast<double>(k) + 0.5) * params.sectorWidth;
  }

  void move(::SectorObstacleModel& model, const fovea::Pose2& odometry) {
    if (!std::isfinite(odometry.x) || !std::isfinite(odometry.y) || !std::isfinite(odometry.theta)) return;
    const std::optional<fovea::Pose2> last = lastOdometry_;
    lastOdometry_ = odometry;
    if (!last) return;
    const fovea::Pose2 delta = last->inverse() * odometry;
    if (delta.translation().norm() > params.maxOdometryStep) return;
    const fovea::Pose2 toNew = delta.inverse();
    moved_.assign(count_, ObstacleSector{});
    for (const ObstacleSector& s : model.sectors) {
      if (s.seenCount <= 0) continue;
      ObstacleSector m = s;
      m.position = toNew * s.position;
      if (m.position.norm() > params.maxDistance) continue;
      ObstacleSector& target = moved_[sectorOf(m.position)];
      if (target.seenCount <= 0 || m.position.norm() < target.position.norm()) target = m;
    }
    model.sectors.swap(moved_);
  }

  void age(::SectorObstacleModel& model, double now) {
    const auto tick = static_cast<long long>(std::floor(now / params.ageingInterval));
    if (!lastTick_) lastTick_ = tick;
    const long long ticks = tick - *lastTick_;
    lastTick_ = tick;
    if (ticks <= 0) return;
    for (ObstacleSector& s : model.sectors) {
      s.seenCount = static_cast<int>(std::max<long long>(0, s.seenCount - ticks));
    }
  }

  void observe(::SectorObstacleModel& model, double now) {
    nearest_.assign(count_, params.maxDistance + 1.0);
    for (const ObstacleScanline& s : percept_->scanlines) {
      if (!s.endsOnObstacle || !s.groundEnd.allFinite()) continue;
      // A foot below the image lies anywhere between groundNear and groundEnd: the middle is at
      // most half that segment off wherever it is, the bottom row's point (groundEnd) up to all
      // of it, beyond the obstacle's front (the grid's VisionObstacleMapper uses the same middle).
      const bool below = s.footBelowImage && s.groundNear.allFinite();
      const Eigen::Vector2d foot = below ? Eigen::Vector2d(0.5 * (s.groundNear + s.groundEnd)) : s.groundEnd;
      const double d = foot.norm();
      if (!(d > 0.0) || d > params.maxDistance) continue;
      double& best = nearest_[sectorOf(foot)];
      best = std::min(best, d);
    }
    for (std::size_t k = 0; k < count_; ++k) {
      if (nearest_[k] > params.maxDistance) continue;
      ObstacleSector& s = model.sectors[k];
      s.position = nearest_[k] * Eigen::Vector2d(std::cos(centreOf(k)), std::sin(centreOf(k)));
      s.seenCount = std::min(std::max(s.seenCount, 0) + 1, params.maxSeenCount);
      s.lastSeen = now;
    }
  }

  void report(::SectorObstacleModel& model) const {
    const RobotPose& pose = *pose_;
    model.fieldValid =
        pose_.provided() && pose.valid && std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.theta);
    const fovea::Pose2 robot(pose.x, pose.y, pose.theta);
    model.obstacles.clear();
    for (const ObstacleSector& s : model.sectors) {
      if (s.seenCount < params.reportSeenCount) continue;
      SectorObstacle o;
      o.relative = s.position;
      o.field = model.fieldValid ? robot * s.position : Eigen::Vector2d::Zero();
      o.seenCount = s.seenCount;
      model.obstacles.push_back(o);
    }
  }

  std::size_t count_ = 1;
  std::optional<fovea::Pose2> lastOdometry_;
  std::optional<long long> lastTick_;
  std::optional<double> lastPerceptTime_;  ///< s, image time of the last percept observed
  std::vector<ObstacleSector> moved_;
  std::vector<double> nearest_;
};

FOVEA_MODULE(SectorObstacleModel,
             "Robot-centric sector obstacle model (the Table I baseline), aged and moved with odometry")

}  // namespace sector
