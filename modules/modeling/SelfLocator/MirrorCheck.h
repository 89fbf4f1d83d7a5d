#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "SelfLocatorParameters.h"
#include "fovea/math/Angle.h"
#include "fovea/math/Pose2.h"
#include "representations/modeling/GameState.h"
#include "representations/modeling/TeammateData.h"
#include "representations/perception/BallPercept.h"

namespace self_locator {

/// The half turn about the centre mark: on a field whose halves look alike, the pose that
/// explains every observation exactly as well as `p`.
inline fovea::Pose2 mirrored(const fovea::Pose2& p) {
  return fovea::Pose2(-p.x, -p.y, fovea::normalizeAngle(p.theta + std::numbers::pi));
}

/// Decides, on a field whose halves look alike, whether the estimate is the mirror twin of the
/// true pose, from what the lines cannot see (docs/localization.md, "Symmetry"):
/// - the game state: in `initial` and `set` every robot stands in its own half (x < 0 in the field
///   frame, whose x points to the opponent goal), so an estimate deeper than ownHalfMargin in the
///   opponent half is the twin;
/// - the teammates' ball: the ball seen in this cycle's image (BallPercept, not the ball filter,
///   which after a kidnap keeps the ball where it was on the field), put into the field frame by
///   the estimate, against the ball each teammate sent. A message votes "mirror" when the ball agrees with it only
///   mirrored, and "direct" when it agrees as it is; a direct vote clears the mirror votes, and only mirrorEvidence
///   mirror votes from distinct messages in a row flip the estimate, so that one bad message (or a teammate that is
///   itself mirrored once) cannot.
class MirrorCheck {
 public:
  /// True if the estimate `pose` should be replaced by its mirror image this cycle.
  bool update(const fovea::Pose2& pose, bool poseValid, const BallPercept* ball, const TeammateData* team,
              const GameState* game, const SelfLocatorParameters& params) {
    if (game && params.ownHalfFromGameState && game->connected && !game->penalised &&
        (game->state == GameState::State::initial || game->state == GameState::State::set) &&
        pose.x > params.ownHalfMargin) {
      votes_ = 0;
      return true;
    }
    if (!params.teamBallCheck || !poseValid || !ball || !team || !ball->seen) return false;
    const Eigen::Vector2d own = pose * ball->position;
    const Eigen::Matrix2d rotation = pose.rotation();
    const Eigen::Matrix2d ownCovariance = rotation * ball->covariance * rotation.transpose();
    for (const TeammateData::Teammate& t : team->teammates) {
      if (!t.ballKnown || t.state == TeammateData::State::penalised || t.age > params.teamBallMaxAge ||
          t.ballVelocity.norm() > params.teamBallMaxSpeed)
        continue;
      double& counted = counted_[t.playerNumber];
      if (t.timeOfLastMessage == counted) continue;  // this message has voted already
      counted = t.timeOfLastMessage;
      const Eigen::Matrix2d s = ownCovariance + t.ballCovariance +
                                Eigen::Matrix2d::Identity() * params.teamBallDeviation * params.teamBallDeviation;
      const Eigen::Matrix2d inverse = s.inverse();
      const auto mahalanobis = [&](const Eigen::Vector2d& e) { return std::sqrt(e.dot(inverse * e)); };
      if (!inverse.allFinite()) continue;
      const bool direct = mahalanobis(own - t.ballPosition) < params.teamBallGate;
      const bool mirror = mahalanobis(-own - t.ballPosition) < params.teamBallGate;
      if (direct && mirror) continue;  // the ball near the centre mark tells nothing
      if (direct) votes_ = 0;
      if (mirror) ++votes_;
    }
    if (votes_ < params.mirrorEvidence) return false;
    votes_ = 0;
    return true;
  }

 private:
  int votes_ = 0;                  ///< mirror votes since the last direct one
  std::map<int, double> counted_;  ///< per teammate, the receive time of the last message that voted
};

}  // namespace self_locator
