// GROUND TRUTH as RobotPose: the simulator's true pose of the robot, for experiments that map
// "with known poses" (the paper's Table I) and so must not depend on self-localization. It reads
// GroundTruth, so it is an evaluation module and never runs on a robot; an experiment that uses
// it says so in its header and its results ("pose": "ground truth (GroundTruthPose)").
//
// The covariance is tiny rather than zero: consumers that propagate the pose's uncertainty
// (VisionObstacleMapper's endpoint covariance) stay well-conditioned.

#include <Eigen/Core>

#include "fovea/Module.h"
#include "representations/modeling/RobotPose.h"
#include "representations/platform/GroundTruth.h"

struct GroundTruthPoseParameters {
  double variance = 1e-6;  ///< m^2 and rad^2
};

class GroundTruthPose : public fovea::Module<GroundTruthPoseParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&GroundTruthPose::truth_);
    d.provide(&GroundTruthPose::pose_);
    d.parameter("variance", &Params::variance, "variance reported for x, y and theta").withUnit("m^2").range(0.0, 1.0);
  }

  void update() override {
    RobotPose& p = *pose_;
    p.x = truth_->robotPose.x;
    p.y = truth_->robotPose.y;
    p.theta = truth_->robotPose.theta;
    p.covariance = Eigen::Vector3d::Constant(params.variance).asDiagonal();
    p.positionEigenvalues = Eigen::Vector2d::Constant(params.variance);
    p.positionEigenvectors = Eigen::Matrix2d::Identity();
    p.validity = 1.0;
    p.valid = true;
  }

 private:
  fovea::In<GroundTruth> truth_;
  fovea::Out<RobotPose> pose_;
};

FOVEA_MODULE(GroundTruthPose,
             "GROUND TRUTH: the simulator's true robot pose as RobotPose (evaluation only, never on a robot)")
