#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <vector>

#include "Renderer.h"
#include "RobotErrors.h"
#include "Scenario.h"
#include "fovea/Blackboard.h"
#include "fovea/math/CameraModel.h"
#include "fovea/math/Pose2.h"
#include "fovea/math/Pose3.h"
#include "representations/behavior/KickRequest.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/GroundTruth.h"
#include "representations/platform/HeadJointRequest.h"
#include "representations/platform/RobotDescription.h"
#include "representations/platform/WalkRequest.h"

namespace fovea {

/// The embedded simulator's world: robots walking on the field with swaying torsos and
/// speed/acceleration-limited heads, a rolling ball, static and moving obstacles, noisy
/// sensors, and a rendered camera image for every robot that runs cognition. All randomness
/// comes from one std::mt19937_64 seeded at construction, so a seed and the same sequence of
/// calls give bit-identical runs.
///
/// A platform loop does, per cycle: fillInputs(i, blackboard_i) for every cognition robot, run
/// the pipelines, applyRequests(i, ...) with what they wrote, then step(cycleTime).
class SimulatedWorld {
 public:
  /// `robots` holds one description per scenario robot, in scenario order; `errors` the error
  /// sources of each (empty: none for any robot). The error sources draw from a random stream of
  /// their own (seeded from `seed`), so switching one on leaves the pixel and sensor noise as it was.
  SimulatedWorld(const Scenario& scenario, const FieldDimensions& field, const std::vector<RobotDescription>& robots,
                 std::uint64_t seed, const std::vector<RobotErrors>& errors = {});
  /// Loads the scenario and the field and robot files (descriptions and error sources) it names (fieldOverride, if not
  /// empty, replaces the scenario's field). Throws ConfigError.
  static std::unique_ptr<SimulatedWorld> fromFiles(const std::filesystem::path& scenario, std::uint64_t seed,
                                                   const std::filesystem::path& fieldOverride = {});

  /// Advances the world by dt seconds (robots, heads, sway, ball, obstacles, odometry).
  void step(double dt);

  /// Writes FrameInfo, CameraImage (rendered now), CameraInfo, JointAngles, InertialData,
  /// OdometryData, FieldDimensions, RobotDescription and GroundTruth for robot i. Only robots
  /// with the cognition controller have a camera; others throw std::logic_error.
  void fillInputs(std::size_t robot, Blackboard& blackboard);
  /// The head and walk commands that robot i's pipeline produced; they act from the next step.
  void applyRequests(std::size_t robot, const HeadJointRequest& head, const WalkRequest& walk);

  /// Robot i's kick request: while it is active, the ball at one of its feet (within kickReach of
  /// the body, in front) leaves at the requested speed and direction with the robot file's kick
  /// noise, at most once per kickDuration (the kick's motion). Returns whether it kicked.
  bool applyKick(std::size_t robot, const KickRequest& kick);
  static constexpr double kickReach = 0.1;     ///< m beyond the body's radius and the ball's (a foot's length)
  static constexpr double kickDuration = 1.0;  ///< s of one kick motion
  /// The ball crossing a goal line between the posts, wholly, in the order it happened.
  struct Goal {
    double time = 0.0;          ///< s
    bool opponentGoal = false;  ///< the goal at +x, which the own team attacks
  };
  const std::vector<Goal>& goals() const { return goals_; }
  /// Kicks so far, all robots.
  std::uint64_t kicks() const { return kicks_; }

  double time() const { return time_; }           ///< s since the start
  std::uint64_t cycle() const { return cycle_; }  ///< steps so far
  const Scenario& scenario() const { return scenario_; }
  const FieldDimensions& field() const { return field_; }
  std::size_t robotCount() const { return robots_.size(); }
  /// Indices of the robots whose controller is cognition, in scenario order.
  std::vector<std::size_t> cognitionRobots() const;
  const ScenarioRobot& robotSetup(std::size_t robot) const { return robots_.at(robot).setup; }
  const RobotDescription& description(std::size_t robot) const { return robots_.at(robot).description; }
  const CameraModel& camera(std::size_t robot) const;

  Pose2 robotPose(std::size_t robot) const { return robots_.at(robot).pose; }
  /// Robot-frame velocity (vx m/s, vy m/s, vtheta rad/s).
  Eigen::Vector3d robotVelocity(std::size_t robot) const { return robots_.at(robot).velocity; }
  double headPan(std::size_t robot) const { return robots_.at(robot).pan.angle; }    ///< rad, true
  double headTilt(std::size_t robot) const { return robots_.at(robot).tilt.angle; }  ///< rad, true
  Eigen::Vector2d headVelocity(std::size_t robot) const;                             ///< rad/s, pan and tilt
  double torsoRoll(std::size_t robot) const { return robots_.at(robot).roll; }       ///< rad
  double torsoPitch(std::size_t robot) const { return robots_.at(robot).pitch; }     ///< rad
  bool walking(std::size_t robot) const { return robots_.at(robot).walking; }
  /// The camera in the field frame now, as it really is: the true torso sway and head angles and
  /// the error sources (the head joints' play, the calibration error, the walking shock).
  Pose3 cameraPose(std::size_t robot) const;
  /// The same at an earlier time (s) of the last half second, interpolated between steps.
  Pose3 cameraPoseAt(std::size_t robot, double time) const;
  const RobotErrors& errors(std::size_t robot) const { return robots_.at(robot).errors; }
  /// rad: roll, tilt, pan of this run's calibration error (the file's offset plus the draw).
  Eigen::Vector3d calibrationError(std::size_t robot) const { return robots_.at(robot).calibration; }
  /// rad: the camera's pan and tilt, which lag the servos' by up to half the joints' play.
  Eigen::Vector2d cameraHeadAngles(std::size_t robot) const {
    return {robots_.at(robot).panCamera, robots_.at(robot).tiltCamera};
  }
  /// Frames robot i's camera delivered and dropped so far.
  std::uint64_t framesDropped(std::size_t robot) const { return robots_.at(robot).framesDropped; }
  /// The same chain for given head angles and sway, for modules' and tests' reference.
  static Pose3 cameraPose(const RobotDescription& robot, const Pose2& pose, double roll, double pitch, double pan,
                          double tilt);
  Pose2 odometry(std::size_t robot) const { return robots_.at(robot).odometry; }
  Eigen::Vector2d ballPosition() const { return ball_.position; }  ///< m
  Eigen::Vector2d ballVelocity() const { return ball_.velocity; }  ///< m/s
  GroundTruth groundTruth(std::size_t robot) const;

  /// Renders robot i's camera image with noise and blur, as fillInputs does: exposed
  /// imageLatency (plus jitter) ago, row by row with a rolling shutter, with the vision false
  /// positives of this frame.
  void renderImage(std::size_t robot, cv::Mat& image);
  /// The scene every camera sees besides the field's static objects, leaving out robot i's own body.
  RenderScene dynamicScene(std::size_t exceptRobot) const;
  const Renderer& renderer(std::size_t robot) const;

  /// Places things directly (tests, tools that set up a situation).
  void setRobotPose(std::size_t robot, const Pose2& pose);
  void setHeadAngles(std::size_t robot, double pan, double tilt);
  void setBall(const Eigen::Vector2d& position, const Eigen::Vector2d& velocity);

 private:
  struct Joint {
    double angle = 0.0;     ///< rad
    double velocity = 0.0;  ///< rad/s
    double target = 0.0;    ///< rad
  };
  /// What the camera's pose and the IMU depend on, at one time (for the latencies).
  struct Snapshot {
    double time = 0.0;
    Pose2 pose;
    double roll = 0.0, pitch = 0.0;                   ///< rad, torso
    double rollRate = 0.0, pitchRate = 0.0;           ///< rad/s
    double yawRate = 0.0;                             ///< rad/s
    double pan = 0.0, tilt = 0.0;                     ///< rad, the camera side of the head joints
    Eigen::Vector2d shock = Eigen::Vector2d::Zero();  ///< rad, roll and pitch knock of the camera
  };
  /// A false positive drawn into this robot's images until `until` (s).
  struct FalseObject {
    RenderCylinder cylinder;
    double until = 0.0;
  };
  struct Robot {
    ScenarioRobot setup;
    RobotDescription description;
    Pose2 pose;
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< vx, vy, vtheta in the robot frame
    WalkRequest walk;
    Pose2 walkTarget;           ///< field frame, for WalkRequest::Mode::target
    double headMaxSpeed = 0.0;  ///< rad/s from the last request, 0 = the robot's limit
    Joint pan;
    Joint tilt;
    double gaitPhase = 0.0;   ///< rad
    double swayWeight = 0.0;  ///< 0 standing .. 1 walking at full step
    double roll = 0.0;
    double pitch = 0.0;
    double rollRate = 0.0;
    double pitchRate = 0.0;
    bool walking = false;
    std::size_t waypoint = 0;
    Pose2 odometry;
    std::unique_ptr<Renderer> renderer;
    RobotErrors errors;
    Eigen::Vector3d calibration = Eigen::Vector3d::Zero();     ///< rad: roll, tilt, pan
    double panCamera = 0.0;                                    ///< rad, the camera side of the pan joint's play
    double tiltCamera = 0.0;                                   ///< rad
    Eigen::Vector2d shockAmplitude = Eigen::Vector2d::Zero();  ///< rad, of the last foot contact
    double lastContact = -1e9;                                 ///< s
    Eigen::Vector2d imuBias = Eigen::Vector2d::Zero();         ///< rad, roll and pitch
    std::deque<Snapshot> history;                              ///< oldest first, the last half second
    std::vector<FalseObject> falseObjects;
    cv::Mat lastImage;  ///< the last delivered frame, for dropped frames
    double lastImageTime = 0.0;
    std::uint64_t framesDropped = 0;
    double lastKick = -1e9;  ///< s
  };
  struct Obstacle {
    ScenarioObstacle setup;
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    std::size_t waypoint = 0;
  };
  struct Ball {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  };

  Eigen::Vector3d commandedVelocity(Robot& robot) const;
  void stepRobot(Robot& robot, double dt);
  void stepHead(Robot& robot, double dt);
  void stepBall(double dt);
  double gauss(double sigma);
  double errorGauss(double sigma);
  double errorUniform(double low, double high);
  Snapshot snapshot(const Robot& robot) const;
  void record(Robot& robot);
  Snapshot stateAt(const Robot& robot, double time) const;
  Pose3 cameraFrom(const Robot& robot, const Snapshot& state) const;
  void spawnFalsePositives(Robot& robot, const Pose3& camera);

  Scenario scenario_;
  FieldDimensions field_;
  std::vector<Robot> robots_;
  std::vector<Obstacle> obstacles_;
  Ball ball_;
  std::mt19937_64 rng_;
  std::mt19937_64 errorRng_;  ///< the error sources' own stream
  std::vector<Goal> goals_;
  std::uint64_t kicks_ = 0;
  double time_ = 0.0;
  double lastDt_ = 0.033;
  std::uint64_t cycle_ = 0;
};

}  // namespace fovea
