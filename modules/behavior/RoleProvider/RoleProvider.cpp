// The robot's role. `mode: fixed` takes it from configuration: `initialRole` from the start,
// `laterRole` from `switchTime` on (the paper's timing run: goalie, then striker at 160 s; a
// negative switchTime keeps the initial role for the whole run). `mode: team` agrees on it with the
// teammates over team communication: the goalie stays goalie; of the others, the robot with the
// shortest time to the ball strikes and the rest defend.
//
// The time to the ball (TimeToBall) is estimated in both modes: the walk to the ball (along the
// planned path when the path leads to the ball, else straight) at the walk's forward speed, plus
// the turn towards the ball at the walk's turn speed, plus the ball's 1-sigma position
// uncertainty walked at forward speed (the ball may be that much farther). The robots compare
// `negotiated` times, which are the estimate less `strikerBonus` while the robot strikes (not below
// 0): every
// robot sends its negotiated time (TeamCommunication, extension field 104) and decides on the same
// numbers, so the striker keeps the role until another robot is `strikerBonus` closer, and two
// robots never swap roles back and forth on noise. Equal times go to the lower player number.
// A robot that hears no teammate with a time strikes; so do all robots while none sees the ball
// (everyone searches it). Penalised robots (GameState, own or teammates' message state) take no
// part. The decision uses the teammates' last messages, so for up to one send interval after a
// change two robots may both strike.

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "fovea/Module.h"
#include "representations/behavior/Path.h"
#include "representations/behavior/RobotRole.h"
#include "representations/behavior/TimeToBall.h"
#include "representations/modeling/BallModel.h"
#include "representations/modeling/GameState.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/TeammateData.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/RobotDescription.h"

struct RoleProviderParameters {
  std::string mode = "fixed";
  std::string initialRole = "striker";
  double switchTime = -1.0;  ///< s, negative: never
  std::string laterRole = "striker";
  double strikerBonus = 1.0;  ///< s
  double pathToBall = 0.5;    ///< m
};

class RoleProvider : public fovea::Module<RoleProviderParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&RoleProvider::frame_)
        .use(&RoleProvider::pose_)
        .use(&RoleProvider::ball_)
        .use(&RoleProvider::path_)
        .use(&RoleProvider::teammates_)
        .use(&RoleProvider::gameState_)
        .use(&RoleProvider::robot_);
    d.provide(&RoleProvider::role_).provide(&RoleProvider::timeToBall_);
    d.parameter("mode", &Params::mode,
                "fixed: the role from configuration; team: agreed with the teammates by time to the ball");
    d.parameter("initialRole", &Params::initialRole,
                "role from the start: goalie, striker or defender (mode team: a goalie stays goalie, any other "
                "role is negotiated)");
    d.parameter("switchTime", &Params::switchTime, "mode fixed: time from which laterRole applies; negative: never")
        .withUnit("s")
        .range(-1.0, 1e6);
    d.parameter("laterRole", &Params::laterRole, "mode fixed: role from switchTime on: goalie, striker or defender");
    d.parameter("strikerBonus", &Params::strikerBonus,
                "mode team: time taken off the striker's time to the ball, so that another robot must be this much "
                "closer to take over")
        .withUnit("s")
        .range(0.0, 30.0);
    d.parameter("pathToBall", &Params::pathToBall,
                "the planned path counts as leading to the ball if it ends within this distance of it")
        .withUnit("m")
        .range(0.0, 5.0);
  }

  void initialize() override {
    if (params.mode != "fixed" && params.mode != "team")
      throw std::invalid_argument("mode: unknown mode '" + params.mode + "' (expected fixed or team)");
    initial_ = parse("initialRole", params.initialRole);
    later_ = parse("laterRole", params.laterRole);
  }

  void update() override {
    const double now = frame_->time;
    const RobotRole::Role current = started_ ? role_->role : initial_;
    TimeToBall& time = *timeToBall_;
    time = estimate(current);
    const RobotRole::Role role = params.mode == "team" ? negotiate(time) : configured(now);
    RobotRole& out = *role_;
    if (!started_ || out.role != role) {
      out.role = role;
      out.since = started_ ? now : 0.0;
      started_ = true;
    }
  }

 private:
  static RobotRole::Role parse(const std::string& parameter, const std::string& name) {
    const auto role = roleFromName(name);
    if (!role)
      throw std::invalid_argument(parameter + ": unknown role '" + name + "' (expected goalie, striker or defender)");
    return *role;
  }

  RobotRole::Role configured(double now) const {
    const bool switched = params.switchTime >= 0.0 && now >= params.switchTime;
    return switched ? later_ : initial_;
  }

  bool penalised() const { return gameState_.provided() && gameState_->penalised; }

  /// The time to the ball, valid when pose and ball are; `current` decides the striker's bonus.
  TimeToBall estimate(RobotRole::Role current) const {
    TimeToBall t;
    const bool goalie = params.mode == "team" && initial_ == RobotRole::Role::goalie;
    if (!pose_.provided() || !ball_.provided() || !pose_->valid || !ball_->valid || penalised() || goalie) return t;
    const RobotDescription::Walk walk = robot_.provided() ? robot_->walk : RobotDescription::Walk();
    const Eigen::Vector2d self(pose_->x, pose_->y);
    const Eigen::Vector2d toBall = ball_->position - self;
    double distance = toBall.norm();
    if (path_.provided() && path_->valid && !path_->waypoints.empty() &&
        (path_->target.translation() - ball_->position).norm() <= params.pathToBall) {
      distance = path_->length;
    }
    const double turn = std::abs(std::remainder(std::atan2(toBall.y(), toBall.x()) - pose_->theta, 2.0 * M_PI));
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> spread(ball_->covariance.topLeftCorner<2, 2>());
    const double sigma = std::sqrt(std::max(0.0, spread.eigenvalues().maxCoeff()));
    t.valid = true;
    t.seconds = (distance + sigma) / walk.maxForwardSpeed + turn / walk.maxTurnSpeed;
    // Not below 0: a time on the wire is never negative (another robot's decoder rejects it).
    t.negotiated = std::max(0.0, t.seconds - (current == RobotRole::Role::striker ? params.strikerBonus : 0.0));
    return t;
  }

  RobotRole::Role negotiate(const TimeToBall& own) const {
    if (initial_ == RobotRole::Role::goalie) return RobotRole::Role::goalie;
    if (penalised()) return RobotRole::Role::defender;
    // The best teammate: the shortest negotiated time, the lower player number on a tie.
    double best = std::numeric_limits<double>::infinity();
    int bestNumber = std::numeric_limits<int>::max();
    if (teammates_.provided()) {
      for (const TeammateData::Teammate& mate : teammates_->teammates) {
        if (mate.state == TeammateData::State::penalised || mate.timeToBall < 0.0) continue;
        if (mate.timeToBall < best || (mate.timeToBall == best && mate.playerNumber < bestNumber)) {
          best = mate.timeToBall;
          bestNumber = mate.playerNumber;
        }
      }
    }
    if (!std::isfinite(best)) return RobotRole::Role::striker;  // nobody else is in the running
    if (!own.valid) return RobotRole::Role::defender;
    const int ownNumber = teammates_->ownPlayerNumber;
    const bool first = own.negotiated < best || (own.negotiated == best && ownNumber < bestNumber);
    return first ? RobotRole::Role::striker : RobotRole::Role::defender;
  }

  fovea::In<FrameInfo> frame_;
  fovea::In<RobotPose> pose_;
  fovea::In<BallModel> ball_;
  fovea::In<Path> path_;
  fovea::In<TeammateData> teammates_;
  fovea::In<GameState> gameState_;
  fovea::In<RobotDescription> robot_;
  fovea::Out<RobotRole> role_;
  fovea::Out<TimeToBall> timeToBall_;
  RobotRole::Role initial_ = RobotRole::Role::striker;
  RobotRole::Role later_ = RobotRole::Role::striker;
  bool started_ = false;
};

FOVEA_MODULE(RoleProvider,
             "The robot's role (goalie, striker, defender): from configuration, optionally switching at a given time, "
             "or agreed with the teammates by time to the ball; provides that time too")
