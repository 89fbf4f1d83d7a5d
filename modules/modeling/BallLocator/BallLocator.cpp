// Kalman filter over the ball's field-frame position and velocity.
//
// Motion: the carpet slows a rolling ball; the filter models it as exponential decay of the
// velocity, v(t + dt) = v e^(-friction dt), so p(t + dt) = p + v (1 - e^(-friction dt)) / friction,
// which keeps the model linear (the simulator's constant deceleration is close to it at the
// speeds of a kicked ball). Process noise is white acceleration of accelerationNoise m/s^2.
//
// Measurement: the BallPercept's robot-relative position, rotated and shifted into the field
// frame with RobotPose. Its covariance is the percept's rotated into the field frame plus the
// pose's: the position block directly, the heading through the ball's lever arm. A measurement
// whose Mahalanobis distance from the prediction exceeds gate is rejected as an outlier; after
// maxRejections rejections in a row the ball is taken to have moved (kicked, or the robot's pose
// jumped) and the filter restarts at the measurement. Non-finite percepts or poses are skipped.
//
// Validity: the ball was seen within validTimeout seconds and the position's larger standard
// deviation is at most maxPositionDeviation (0.5 m, the distance within which the Evaluator counts a
// valid ball as correct). The process noise (0.3 m/s^2) is that of a ball lying or rolling out; a
// kick is not noise but a jump, which the gate and restart handle, so the noise need not cover it:
// with it, a lying ball 2 m away stays valid for the whole validTimeout after its last percept
// instead of turning invalid after about 0.6 s.

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <optional>

#include "fovea/Module.h"
#include "fovea/math/Pose2.h"
#include "representations/modeling/BallModel.h"
#include "representations/modeling/RobotPose.h"
#include "representations/perception/BallPercept.h"
#include "representations/platform/FrameInfo.h"

struct BallLocatorParameters {
  double friction = 0.6;                  ///< 1/s
  double accelerationNoise = 0.3;         ///< m/s^2
  double initialVelocityDeviation = 1.0;  ///< m/s
  double minMeasurementDeviation = 0.02;  ///< m
  double gate = 3.5;                      ///< Mahalanobis distance
  int maxRejections = 4;
  double validTimeout = 2.0;          ///< s
  double maxPositionDeviation = 0.5;  ///< m
};

class BallLocator : public fovea::Module<BallLocatorParameters> {
 public:
  using Vector4 = Eigen::Vector4d;
  using Matrix4 = Eigen::Matrix4d;

  static void declare(fovea::Declaration& d) {
    d.require(&BallLocator::percept_).require(&BallLocator::pose_).require(&BallLocator::frame_);
    d.provide(&BallLocator::ball_);
    d.parameter("friction", &Params::friction, "rate of the exponential velocity decay")
        .withUnit("1/s")
        .range(0.0, 20.0);
    d.parameter("accelerationNoise", &Params::accelerationNoise, "white acceleration process noise")
        .withUnit("m/s^2")
        .range(0.0, 50.0);
    d.parameter("initialVelocityDeviation", &Params::initialVelocityDeviation,
                "velocity deviation of a newly seen ball")
        .withUnit("m/s")
        .range(0.01, 20.0);
    d.parameter("minMeasurementDeviation", &Params::minMeasurementDeviation,
                "smallest position deviation assumed for a percept")
        .withUnit("m")
        .range(0.0, 1.0);
    d.parameter("gate", &Params::gate, "Mahalanobis distance beyond which a percept is an outlier").range(1.0, 20.0);
    d.parameter("maxRejections", &Params::maxRejections,
                "outliers in a row after which the filter restarts at the percept")
        .range(1, 1000);
    d.parameter("validTimeout", &Params::validTimeout, "time since the last percept within which the ball may be valid")
        .withUnit("s")
        .range(0.0, 60.0);
    d.parameter("maxPositionDeviation", &Params::maxPositionDeviation, "largest position deviation of a valid ball")
        .withUnit("m")
        .range(0.01, 10.0);
  }

  void update() override {
    const double now = frame_->time;
    const RobotPose& pose = *pose_;
    BallModel& ball = *ball_;
    if (!std::isfinite(now)) return;
    if (lastTime_ && initialized_) predict(std::clamp(now - *lastTime_, 0.0, 1.0));
    lastTime_ = now;
    // A dropped frame hands the cycle the previous image again; its percept carries that image's
    // time and was corrected with already.
    const bool fresh = !lastPerceptTime_ || percept_->time > *lastPerceptTime_;
    if (fresh) lastPerceptTime_ = percept_->time;
    if (const auto z = measurement(*percept_, pose); z && fresh) correct(z->first, z->second, now);

    if (initialized_) {
      ball.position = x_.head<2>();
      ball.velocity = x_.tail<2>();
      ball.covariance = P_;
    }
    ball.everSeen = lastSeen_.has_value();
    ball.timeSinceLastSeen = lastSeen_ ? std::max(0.0, now - *lastSeen_) : 0.0;
    const double largestVariance =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(P_.topLeftCorner<2, 2>()).eigenvalues().maxCoeff();
    ball.valid = ball.everSeen && ball.timeSinceLastSeen <= params.validTimeout &&
                 std::sqrt(std::max(0.0, largestVariance)) <= params.maxPositionDeviation;
    if (std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.theta)) {
      const fovea::Pose2 robot(pose.x, pose.y, pose.theta);
      ball.relativePosition = robot.inverse() * ball.position;
      ball.relativeVelocity = robot.rotation().transpose() * ball.velocity;
    }
  }

 private:
  fovea::In<BallPercept> percept_;
  fovea::In<RobotPose> pose_;
  fovea::In<FrameInfo> frame_;
  fovea::Out<BallModel> ball_;

  void predict(double dt) {
    const double decay = std::exp(-params.friction * dt);
    const double travel = params.friction > 0.0 ? (1.0 - decay) / params.friction : dt;
    Matrix4 F = Matrix4::Identity();
    F(0, 2) = F(1, 3) = travel;
    F(2, 2) = F(3, 3) = decay;
    const double q = params.accelerationNoise * params.accelerationNoise;
    Matrix4 Q = Matrix4::Zero();
    for (int k = 0; k < 2; ++k) {
      Q(k, k) = q * dt * dt * dt / 3.0;
      Q(k, k + 2) = Q(k + 2, k) = q * dt * dt / 2.0;
      Q(k + 2, k + 2) = q * dt;
    }
    x_ = F * x_;
    P_ = F * P_ * F.transpose() + Q;
  }

  std::optional<std::pair<Eigen::Vector2d, Eigen::Matrix2d>> measurement(const BallPercept& percept,
                                                                         const RobotPose& pose) const {
    if (!percept.seen || !percept.position.allFinite() || !percept.covariance.allFinite()) return std::nullopt;
    if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.theta) || !pose.covariance.allFinite())
      return std::nullopt;
    const fovea::Pose2 robot(pose.x, pose.y, pose.theta);
    const Eigen::Matrix2d rotation = robot.rotation();
    const Eigen::Vector2d z = robot * percept.position;
    // d(R p)/d theta = R [-p_y, p_x]: the heading's uncertainty swings the ball on its lever arm.
    const Eigen::Vector2d lever = rotation * Eigen::Vector2d(-percept.position.y(), percept.position.x());
    const Eigen::Matrix<double, 2, 3> J =
        (Eigen::Matrix<double, 2, 3>() << 1.0, 0.0, lever.x(), 0.0, 1.0, lever.y()).finished();
    const Eigen::Matrix2d symmetric = 0.5 * (percept.covariance + percept.covariance.transpose());
    Eigen::Matrix2d R = rotation * symmetric * rotation.transpose() + J * pose.covariance * J.transpose();
    R += Eigen::Matrix2d::Identity() * (params.minMeasurementDeviation * params.minMeasurementDeviation);
    if (!R.allFinite() || R.determinant() <= 0.0) return std::nullopt;
    return std::pair{z, R};
  }

  void correct(const Eigen::Vector2d& z, const Eigen::Matrix2d& R, double now) {
    if (!initialized_) {
      restart(z, R, now);
      return;
    }
    const Eigen::Vector2d innovation = z - x_.head<2>();
    const Eigen::Matrix2d S = P_.topLeftCorner<2, 2>() + R;
    const Eigen::Matrix2d SInverse = S.inverse();
    if (innovation.dot(SInverse * innovation) > params.gate * params.gate) {
      if (++rejections_ >= params.maxRejections) restart(z, R, now);
      return;
    }
    rejections_ = 0;
    const Eigen::Matrix<double, 4, 2> K = P_.leftCols<2>() * SInverse;
    x_ += K * innovation;
    Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
    H(0, 0) = H(1, 1) = 1.0;
    const Matrix4 A = Matrix4::Identity() - K * H;
    P_ = A * P_ * A.transpose() + K * R * K.transpose();  // Joseph form: stays symmetric positive definite
    lastSeen_ = now;
  }

  void restart(const Eigen::Vector2d& z, const Eigen::Matrix2d& R, double now) {
    x_ << z, 0.0, 0.0;
    P_ = Matrix4::Zero();
    P_.topLeftCorner<2, 2>() = R;
    P_.bottomRightCorner<2, 2>() =
        Eigen::Matrix2d::Identity() * (params.initialVelocityDeviation * params.initialVelocityDeviation);
    initialized_ = true;
    rejections_ = 0;
    lastSeen_ = now;
  }

  Vector4 x_ = Vector4::Zero();
  Matrix4 P_ = BallModel{}.covariance;
  bool initialized_ = false;
  int rejections_ = 0;
  std::optional<double> lastTime_;         ///< s
  std::optional<double> lastPerceptTime_;  ///< s, image time of the last percept corrected with
  std::optional<double> lastSeen_;         ///< s
};

FOVEA_MODULE(BallLocator,
             "Kalman filter over ball position and velocity with friction, Mahalanobis gating and validity")
