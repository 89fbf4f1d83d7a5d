// The striker's way to the ball: a NavigationTarget behind the ball, facing along the kick, so
// that PathPlanner and PathFollower bring the robot there round the obstacles and it stops lined
// up for the kick (the kick itself is the match's business).
//
// The kick goes from the ball to the centre of the opponent goal (the goal at +x when the field
// file names none). The target stands `standoff` metres behind the ball along that line. The ball
// is the BallModel's estimate while it is valid or was seen within `keepTarget` seconds; after
// that there is no target and the robot stands while the head behaviour searches. Only a robot
// whose RobotRole is striker goes; the others stand (their behaviours belong to the match).

#include <Eigen/Core>
#include <cmath>

#include "fovea/Module.h"
#include "representations/behavior/NavigationTarget.h"
#include "representations/behavior/RobotRole.h"
#include "representations/modeling/BallModel.h"
#include "representations/platform/FieldDimensions.h"

struct StrikerParameters {
  double standoff = 0.25;    ///< m, assumption: the robot's radius, the ball's and a foot's length
  double keepTarget = 10.0;  ///< s, assumption: a ball lying still stays where it was last seen
};

class Striker : public fovea::Module<StrikerParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&Striker::ball_).require(&Striker::field_).require(&Striker::role_);
    d.provide(&Striker::target_);
    d.parameter("standoff", &Params::standoff, "distance of the target behind the ball along the kick")
        .withUnit("m")
        .range(0.0, 2.0);
    d.parameter("keepTarget", &Params::keepTarget, "time after the last ball percept the ball stays the target")
        .withUnit("s")
        .range(0.0, 60.0);
  }

  void update() override {
    const BallModel& ball = *ball_;
    NavigationTarget& out = *target_;
    const bool known = ball.valid || (ball.everSeen && ball.timeSinceLastSeen <= params.keepTarget);
    if (role_->role != RobotRole::Role::striker || !known || !ball.position.allFinite()) {
      out.active = false;
      return;
    }
    Eigen::Vector2d aim(0.5 * field_->length, 0.0);
    for (const FieldGoal& goal : field_->goals) {
      if (goal.opponent) aim = 0.5 * (goal.leftPost + goal.rightPost);
    }
    Eigen::Vector2d kick = aim - ball.position;
    if (kick.norm() < 1e-6) kick = Eigen::Vector2d::UnitX();
    kick.normalize();
    out.active = true;
    out.pose = fovea::Pose2(ball.position - params.standoff * kick, std::atan2(kick.y(), kick.x()));
  }

 private:
  fovea::In<BallModel> ball_;
  fovea::In<FieldDimensions> field_;
  fovea::In<RobotRole> role_;
  fovea::Out<NavigationTarget> target_;
};

FOVEA_MODULE(
    Striker,
    "Striker behaviour: walks to the ball (NavigationTarget behind it, facing the opponent goal) and stops lined up")
