// What a robot does in a match: the GameController's state decides whether it moves at all, the
// RobotRole what it does while playing (docs/match.md).
//
// - initial, set, finished, and while penalised: no target, no kick: the robot stands (a
//   penalised robot stands where the referee put it).
// - ready: walks to its kick-off position, which follows from the field's lines and the player
//   number (GameState::playerNumber): 1 on the own goal-area line, 2 at the centre circle (inside
//   it when the own team kicks off), 3 and 4 on the penalty-mark line at a quarter of the field's
//   width left and right, higher numbers between them, half-way to the centre line.
// - playing (and without a GameController, so that pipelines without one play as before):
//   striker: lines up `standoff` behind the ball facing the opponent goal's centre, then steps in
//   to `kickStandoff` and asks for a kick at the speed that rolls the ball `kickOvershoot` beyond
//   the goal line at the field's rolling deceleration; goalie: stands on the own goal-area line
//   where the line from the goal centre to the ball crosses it, facing the ball, and clears the
//   ball like a striker when it lies inside the goal area; defender (supporter): holds the point
//   `supportShare` of the way from the own goal centre to the ball, `supportOffset` to the side of
//   that line nearer the field's long axis, out of the striker's way to the ball; without a ball,
//   that point for a ball on the centre mark (so does the goalie).
//
// The striker's line-up is the same rule as the Striker module's (which remains the navigation
// experiments' behaviour without a game): the Striker knows no kick and no game state.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "fovea/Module.h"
#include "fovea/math/Angle.h"
#include "representations/behavior/KickRequest.h"
#include "representations/behavior/NavigationTarget.h"
#include "representations/behavior/RobotRole.h"
#include "representations/modeling/BallModel.h"
#include "representations/modeling/GameState.h"
#include "representations/modeling/RobotPose.h"
#include "representations/platform/FieldDimensions.h"

struct MatchBehaviorParameters {
  double standoff = 0.25;        ///< m, assumption: the robot's radius, the ball's and a foot's length
  double kickStandoff = 0.19;    ///< m: ball to robot centre for the kick, in reach of a foot, off the body
  double lineUpDistance = 0.1;   ///< m: the robot counts as lined up within this of the line-up pose
  double lineUpHeading = 0.25;   ///< rad: and facing the kick within this
  double ballLateral = 0.08;     ///< m: and with the ball at most this far beside its centre line
  double keepTarget = 10.0;      ///< s, assumption: a ball lying still stays where it was last seen
  double maxKickSpeed = 3.0;     ///< m/s, assumption: a KidSize kick's ball speed
  double kickOvershoot = 1.0;    ///< m the ball should roll beyond the goal line's centre
  double kickOffDistance = 0.2;  ///< m outside the centre circle when the opponent kicks off
  double supportShare = 0.5;     ///< share of the way from the own goal centre to the ball
  double supportOffset = 0.6;    ///< m beside the goal-ball line
};

class MatchBehavior : public fovea::Module<MatchBehaviorParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&MatchBehavior::ball_).require(&MatchBehavior::field_).require(&MatchBehavior::role_);
    d.require(&MatchBehavior::pose_).use(&MatchBehavior::game_);
    d.provide(&MatchBehavior::target_).provide(&MatchBehavior::kick_);
    d.parameter("standoff", &Params::standoff, "distance of the line-up pose behind the ball")
        .withUnit("m")
        .range(0.0, 2.0);
    d.parameter("kickStandoff", &Params::kickStandoff, "distance from the ball of the robot's centre when it kicks")
        .withUnit("m")
        .range(0.0, 1.0);
    d.parameter("lineUpDistance", &Params::lineUpDistance,
                "distance from the line-up pose within which the robot kicks")
        .withUnit("m")
        .range(0.0, 1.0);
    d.parameter("lineUpHeading", &Params::lineUpHeading, "heading error to the kick within which the robot kicks")
        .withUnit("rad")
        .range(0.0, 3.2);
    d.parameter("ballLateral", &Params::ballLateral, "ball's distance beside the robot's centre line for a kick")
        .withUnit("m")
        .range(0.0, 1.0);
    d.parameter("keepTarget", &Params::keepTarget, "time after the last ball percept the ball stays the target")
        .withUnit("s")
        .range(0.0, 60.0);
    d.parameter("maxKickSpeed", &Params::maxKickSpeed, "fastest ball speed a kick asks for")
        .withUnit("m/s")
        .range(0.1, 20.0);
    d.parameter("kickOvershoot", &Params::kickOvershoot, "distance the kicked ball should roll beyond the goal line")
        .withUnit("m")
        .range(0.0, 10.0);
    d.parameter("kickOffDistance", &Params::kickOffDistance,
                "distance outside the centre circle at the opponent's kick-off")
        .withUnit("m")
        .range(0.0, 3.0);
    d.parameter("supportShare", &Params::supportShare, "supporter's share of the way from the own goal to the ball")
        .range(0.0, 1.0);
    d.parameter("supportOffset", &Params::supportOffset, "supporter's distance beside the goal-ball line")
        .withUnit("m")
        .range(0.0, 5.0);
  }

  void update() override {
    NavigationTarget& target = *target_;
    KickRequest& kick = *kick_;
    target.active = false;
    kick = KickRequest{};
    const bool refereed = game_.provided() && game_->connected;
    if (refereed && game_->penalised) return;
    const auto state = refereed ? game_->state : GameState::State::playing;
    if (state == GameState::State::ready) {
      target.active = true;
      target.pose = kickOffPose(game_->playerNumber, game_->ownTeamKicking);
      return;
    }
    if (state != GameState::State::playing) return;
    const BallModel& ball = *ball_;
    const bool known =
        (ball.valid || (ball.everSeen && ball.timeSinceLastSeen <= params.keepTarget)) && ball.position.allFinite();
    switch (role_->role) {
      case RobotRole::Role::striker:
        if (known) strike(ball.position, target, kick);
        break;
      case RobotRole::Role::goalie:
        if (known && inOwnGoalArea(ball.position)) {
          strike(ball.position, target, kick);
        } else {
          target.active = true;
          target.pose = goaliePose(known ? ball.position : Eigen::Vector2d(0.0, 0.0));
        }
        break;
      case RobotRole::Role::defender:
        // Without a ball the defender holds its place for a ball on the centre mark, where the
        // rules put it, rather than stand wherever it is: after a kick-off that may be the
        // striker's line-up pose, where a ball at its feet is below its camera.
        target.active = true;
        target.pose = supportPose(known ? ball.position : Eigen::Vector2d(0.0, 0.0));
        break;
    }
  }

 private:
  fovea::In<BallModel> ball_;
  fovea::In<FieldDimensions> field_;
  fovea::In<RobotRole> role_;
  fovea::In<RobotPose> pose_;
  fovea::In<GameState> game_;
  fovea::Out<NavigationTarget> target_;
  fovea::Out<KickRequest> kick_;

  Eigen::Vector2d goalCentre(bool opponent) const {
    const double x = 0.5 * field_->length;
    Eigen::Vector2d centre(opponent ? x : -x, 0.0);
    for (const FieldGoal& goal : field_->goals) {
      if (goal.opponent == opponent) centre = 0.5 * (goal.leftPost + goal.rightPost);
    }
    return centre;
  }

  static double headingTo(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
    const Eigen::Vector2d d = to - from;
    return d.norm() < 1e-9 ? 0.0 : std::atan2(d.y(), d.x());
  }

  // Lines up behind the ball towards the opponent goal; once lined up, steps in and kicks.
  void strike(const Eigen::Vector2d& ball, NavigationTarget& target, KickRequest& kick) const {
    const Eigen::Vector2d aim = goalCentre(true);
    const double kickHeading = headingTo(ball, aim);
    const Eigen::Vector2d along(std::cos(kickHeading), std::sin(kickHeading));
    const fovea::Pose2 lineUp(ball - params.standoff * along, kickHeading);
    const RobotPose& me = *pose_;
    const Eigen::Vector2d position(me.x, me.y);
    // The ball in the robot's frame: in front and on its centre line.
    const double c = std::cos(me.theta);
    const double s = std::sin(me.theta);
    const Eigen::Vector2d d = ball - position;
    const Eigen::Vector2d relative(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    const bool behind = (position - ball).dot(along) < 0.0;
    const double beside = std::abs((position - ball).dot(Eigen::Vector2d(-along.y(), along.x())));
    const bool lined = behind && beside <= params.lineUpDistance &&
                       relative.norm() <= params.standoff + params.lineUpDistance &&
                       std::abs(fovea::angleDifference(kickHeading, me.theta)) <= params.lineUpHeading &&
                       relative.x() > 0.0 && std::abs(relative.y()) <= params.ballLateral;
    target.active = true;
    target.pose = lined ? fovea::Pose2(ball - params.kickStandoff * along, kickHeading) : lineUp;
    if (!lined) return;
    // v^2 = 2 a s: the speed at which the ball stops `kickOvershoot` behind the goal line.
    const double distance = (aim - ball).norm() + params.kickOvershoot;
    kick.active = true;
    kick.direction = fovea::angleDifference(kickHeading, me.theta);
    kick.speed = std::min(params.maxKickSpeed, std::sqrt(2.0 * field_->ballRollingDeceleration * distance));
  }

  bool inOwnGoalArea(const Eigen::Vector2d& ball) const {
    return ball.x() < -0.5 * field_->length + field_->goalAreaLength &&
           std::abs(ball.y()) < 0.5 * field_->goalAreaWidth;
  }

  fovea::Pose2 goaliePose(const Eigen::Vector2d& ball) const {
    const Eigen::Vector2d goal = goalCentre(false);
    const double lineX = goal.x() + std::max(field_->goalAreaLength, 0.0);
    double y = 0.0;
    if (ball.x() > lineX + 1e-6)
      y = goal.y() + (ball.y() - goal.y()) * (lineX - goal.x()) / (ball.x() - goal.x());
    else
      y = ball.y();
    const double half = 0.5 * (field_->goalAreaLength > 0.0 ? field_->goalAreaWidth : 1.0);
    y = std::clamp(y, -half, half);
    const Eigen::Vector2d at(lineX, y);
    return {at, headingTo(at, ball)};
  }

  fovea::Pose2 supportPose(const Eigen::Vector2d& ball) const {
    const Eigen::Vector2d goal = goalCentre(false);
    const Eigen::Vector2d towards = ball - goal;
    Eigen::Vector2d at = goal + params.supportShare * towards;
    if (towards.norm() > 1e-6) {
      Eigen::Vector2d side(-towards.y(), towards.x());
      side.normalize();
      // To the side of the goal-ball line nearer the field's long axis: the wing has less room.
      if (side.dot(-at) < 0.0) side = -side;
      at += params.supportOffset * side;
    }
    at.x() = std::clamp(at.x(), -0.5 * field_->length, 0.5 * field_->length);
    at.y() = std::clamp(at.y(), -0.5 * field_->width, 0.5 * field_->width);
    return {at, headingTo(at, ball)};
  }

  fovea::Pose2 kickOffPose(int player, bool ownKickOff) const {
    const double half = 0.5 * field_->length;
    const double circle = 0.5 * field_->centreCircleDiameter;
    const double penaltyLine = -half + field_->penaltyMarkDistance;
    const double quarter = 0.25 * field_->width;
    switch (player) {
      case 1:
        return {-half + std::max(field_->goalAreaLength, 0.0), 0.0, 0.0};
      case 2:
        return {ownKickOff ? -params.standoff : -(circle + params.kickOffDistance), 0.0, 0.0};
      case 3:
        return {penaltyLine, quarter, 0.0};
      case 4:
        return {penaltyLine, -quarter, 0.0};
      default: {
        // Further players share the line half-way between the penalty marks and the centre line.
        const double y = (player % 2 == 0 ? -1.0 : 1.0) * 0.5 * quarter * static_cast<double>((player - 3) / 2);
        return {0.5 * penaltyLine, y, 0.0};
      }
    }
  }
};

FOVEA_MODULE(MatchBehavior,
             "Match behaviour: stands, walks to the kick-off position or plays its role (striker kicks, goalie, "
             "supporter) as the GameController's state says")
