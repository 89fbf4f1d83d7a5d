#include "SimulatedWorld.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include "FieldLoader.h"
#include "RobotLoader.h"
#include "fovea/math/Angle.h"
#include "fovea/math/HeadKinematics.h"
#include "fovea/math/Rotation.h"
#include "representations/platform/CameraImage.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/InertialData.h"
#include "representations/platform/JointAngles.h"
#include "representations/platform/OdometryData.h"

namespace fovea {

namespace {

constexpr double kGravity = 9.81;          // m/s^2
constexpr double kStartTilt = 0.3;         // rad: heads start looking a little down, at the near field
constexpr double kSwayRampRate = 4.0;      // 1/s: sway fades in and out over about a step
constexpr double kTargetGain = 1.5;        // 1/s: walk-to-target and heading control gain
constexpr double kWaypointReached = 0.05;  // m
constexpr double kStandingSpeed = 1e-3;    // m/s, rad/s: below this the walking engine stands
constexpr double kHistory = 0.5;           // s of camera and IMU states kept for the latencies
constexpr double kBlobHeight = 0.01;       // m: a dark patch on the carpet, flat
constexpr int kPlacementTries = 20;        // random pixels tried per false positive

/// The error sources' random stream: seeded from the world's seed, apart from the noise stream.
std::mt19937_64 errorStream(std::uint64_t seed) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), 0x45525253u};
  return std::mt19937_64(seq);
}

bool finite(double v) { return std::isfinite(v); }

Eigen::Vector3d limitVelocity(const RobotDescription::Walk& w, const Eigen::Vector3d& v) {
  return {std::clamp(v.x(), -w.maxBackwardSpeed, w.maxForwardSpeed),
          std::clamp(v.y(), -w.maxSidewaysSpeed, w.maxSidewaysSpeed),
          std::clamp(v.z(), -w.maxTurnSpeed, w.maxTurnSpeed)};
}

/// Velocity towards a waypoint (field frame), slowing down over the last metre/2 so that it
/// stops on the point instead of circling it; advances `index` when the point is reached.
Eigen::Vector2d towardsWaypoint(const std::vector<Waypoint>& points, bool loop, std::size_t& index,
                                const Eigen::Vector2d& position) {
  if (index >= points.size()) return Eigen::Vector2d::Zero();
  Eigen::Vector2d delta = points[index].position - position;
  if (delta.norm() < kWaypointReached) {
    ++index;
    if (index >= points.size()) {
      if (!loop) return Eigen::Vector2d::Zero();
      index = 0;
    }
    delta = points[index].position - position;
  }
  const double distance = delta.norm();
  if (distance < 1e-9) return Eigen::Vector2d::Zero();
  return delta / distance * std::min(points[index].speed, 2.0 * distance);
}

}  // namespace

SimulatedWorld::SimulatedWorld(const Scenario& scenario, const FieldDimensions& field,
                               const std::vector<RobotDescription>& robots, std::uint64_t seed,
                               const std::vector<RobotErrors>& errors)
    : scenario_(scenario), field_(field), rng_(seed), errorRng_(errorStream(seed)) {
  if (robots.size() != scenario.robots.size()) {
    throw std::invalid_argument("SimulatedWorld needs one robot description per scenario robot");
  }
  if (!errors.empty() && errors.size() != robots.size()) {
    throw std::invalid_argument("SimulatedWorld needs no error sources or one set per scenario robot");
  }
  for (std::size_t i = 0; i < robots.size(); ++i) {
    Robot r;
    r.setup = scenario.robots[i];
    r.description = robots[i];
    r.pose = r.setup.start;
    r.walkTarget = r.pose;
    const auto& head = r.description.head;
    r.tilt.angle = r.tilt.target = std::clamp(kStartTilt, head.tiltMin, head.tiltMax);
    r.pan.angle = r.pan.target = std::clamp(0.0, head.panMin, head.panMax);
    if (r.setup.controller == Controller::cognition) {
      const auto& c = r.description.camera;
      const double whiteBalance = errors.empty() ? 0.0 : errors[i].whiteBalance;
      r.renderer = std::make_unique<Renderer>(field_, CameraModel(c.width, c.height, c.horizontalFov),
                                              RenderSettings{c.pixelNoise, c.exposureTime, 0.01, scenario.lighting, whiteBalance},
                                              rng_);
    }
    if (!errors.empty()) r.errors = errors[i];
    const RobotErrors& e = r.errors;
    for (int k = 0; k < 3; ++k) r.calibration[k] = e.calibration[k] + errorGauss(e.calibrationSigma[k]);
    // Where in its play the camera side of each joint starts is unknown: anywhere.
    r.panCamera = r.pan.angle + errorUniform(-0.5 * e.headBacklash.x(), 0.5 * e.headBacklash.x());
    r.tiltCamera = r.tilt.angle + errorUniform(-0.5 * e.headBacklash.y(), 0.5 * e.headBacklash.y());
    record(r);
    robots_.push_back(std::move(r));
  }
  for (const auto& o : scenario.obstacles) obstacles_.push_back({o, o.position, 0});
  ball_.position = scenario.ball.position;
  ball_.velocity = scenario.ball.velocity;
}

std::unique_ptr<SimulatedWorld> SimulatedWorld::fromFiles(const std::filesystem::path& scenarioFile, std::uint64_t seed,
                                                          const std::filesystem::path& fieldOverride) {
  Scenario scenario = loadScenario(scenarioFile);
  const std::filesystem::path fieldFile = fieldOverride.empty() ? scenario.fieldFile : fieldOverride;
  const FieldDimensions field = loadField(fieldFile);
  if (!scenario.lighting) scenario.lighting = loadFieldLighting(fieldFile.string());
  std::map<std::filesystem::path, RobotDescription> loaded;
  std::map<std::filesystem::path, RobotErrors> loadedErrors;
  std::vector<RobotDescription> robots;
  std::vector<RobotErrors> errors;
  for (const auto& r : scenario.robots) {
    auto it = loaded.find(r.robotFile);
    if (it == loaded.end()) {
      it = loaded.emplace(r.robotFile, loadRobot(r.robotFile)).first;
      loadedErrors.emplace(r.robotFile, loadRobotErrors(r.robotFile));
    }
    robots.push_back(it->second);
    errors.push_back(loadedErrors.at(r.robotFile));
  }
  return std::make_unique<SimulatedWorld>(scenario, field, robots, seed, errors);
}

double SimulatedWorld::gauss(double sigma) {
  if (!(sigma > 0.0)) return 0.0;
  return std::normal_distribution<double>(0.0, sigma)(rng_);
}

double SimulatedWorld::errorGauss(double sigma) {
  if (!(sigma > 0.0)) return 0.0;
  return std::normal_distribution<double>(0.0, sigma)(errorRng_);
}

double SimulatedWorld::errorUniform(double low, double high) {
  if (!(high > low)) return low;
  return std::uniform_real_distribution<double>(low, high)(errorRng_);
}

SimulatedWorld::Snapshot SimulatedWorld::snapshot(const Robot& r) const {
  Snapshot s;
  s.time = time_;
  s.pose = r.pose;
  s.roll = r.roll;
  s.pitch = r.pitch;
  s.rollRate = r.rollRate;
  s.pitchRate = r.pitchRate;
  s.yawRate = r.velocity.z();
  s.pan = r.panCamera;
  s.tilt = r.tiltCamera;
  if (time_ >= r.lastContact) s.shock = r.shockAmplitude * std::exp(-(time_ - r.lastContact) / r.errors.shockDecay);
  return s;
}

void SimulatedWorld::record(Robot& r) {
  r.history.push_back(snapshot(r));
  while (r.history.size() > 2 && r.history[1].time < time_ - kHistory) r.history.pop_front();
}

SimulatedWorld::Snapshot SimulatedWorld::stateAt(const Robot& r, double time) const {
  // The newest state is the robot's own (a test may have placed it since the last step).
  if (r.history.empty() || time >= r.history.back().time) return snapshot(r);
  if (time <= r.history.front().time) return r.history.front();
  std::size_t k = r.history.size() - 1;
  while (r.history[k - 1].time > time) --k;
  const Snapshot& a = r.history[k - 1];
  const Snapshot& b = r.history[k];
  const double w = (time - a.time) / (b.time - a.time);
  auto mix = [w](double x, double y) { return x + w * (y - x); };
  Snapshot s;
  s.time = time;
  s.pose = Pose2(mix(a.pose.x, b.pose.x), mix(a.pose.y, b.pose.y),
                 a.pose.theta + w * angleDifference(b.pose.theta, a.pose.theta));
  s.roll = mix(a.roll, b.roll);
  s.pitch = mix(a.pitch, b.pitch);
  s.rollRate = mix(a.rollRate, b.rollRate);
  s.pitchRate = mix(a.pitchRate, b.pitchRate);
  s.yawRate = mix(a.yawRate, b.yawRate);
  s.pan = mix(a.pan, b.pan);
  s.tilt = mix(a.tilt, b.tilt);
  s.shock = a.shock + w * (b.shock - a.shock);
  return s;
}

Pose3 SimulatedWorld::cameraFrom(const Robot& r, const Snapshot& state) const {
  Pose3 c = cameraPose(r.description, state.pose, state.roll, state.pitch, state.pan, state.tilt);
  const Eigen::Vector3d k = r.calibration + Eigen::Vector3d(state.shock.x(), state.shock.y(), 0.0);
  if (k.x() != 0.0 || k.y() != 0.0 || k.z() != 0.0)
    c.rotation = c.rotation * (rotationZ(k.z()) * rotationY(k.y()) * rotationX(k.x()));
  return c;
}

Pose3 SimulatedWorld::cameraPoseAt(std::size_t robot, double time) const {
  const Robot& r = robots_.at(robot);
  return cameraFrom(r, stateAt(r, time));
}

std::vector<std::size_t> SimulatedWorld::cognitionRobots() const {
  std::vector<std::size_t> ids;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (robots_[i].setup.controller == Controller::cognition) ids.push_back(i);
  }
  return ids;
}

const Renderer& SimulatedWorld::renderer(std::size_t robot) const {
  const auto& r = robots_.at(robot);
  if (!r.renderer) throw std::logic_error("robot '" + r.setup.name + "' has no camera: only cognition robots render");
  return *r.renderer;
}

const CameraModel& SimulatedWorld::camera(std::size_t robot) const { return renderer(robot).camera(); }

Eigen::Vector2d SimulatedWorld::headVelocity(std::size_t robot) const {
  return {robots_.at(robot).pan.velocity, robots_.at(robot).tilt.velocity};
}

Pose3 SimulatedWorld::cameraPose(const RobotDescription& d, const Pose2& pose, double roll, double pitch, double pan,
                                 double tilt) {
  // Rz(theta) * (Ry(pitch) Rx(roll)) is the torso's attitude in the field frame.
  return Pose3(rotationZ(pose.theta), Eigen::Vector3d(pose.x, pose.y, 0.0)) *
         cameraInRobot(d.head.chain(), roll, pitch, pan, tilt);
}

Pose3 SimulatedWorld::cameraPose(std::size_t robot) const {
  const auto& r = robots_.at(robot);
  return cameraFrom(r, snapshot(r));
}

Eigen::Vector3d SimulatedWorld::commandedVelocity(Robot& r) const {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  switch (r.setup.controller) {
    case Controller::cognition:
      if (r.walk.mode == WalkRequest::Mode::velocity) {
        v = {r.walk.vx, r.walk.vy, r.walk.vtheta};
      } else if (r.walk.mode == WalkRequest::Mode::target) {
        const Pose2 rel = r.pose.inverse() * r.walkTarget;
        v = kTargetGain * Eigen::Vector3d(rel.x, rel.y, rel.theta);
      }
      break;
    case Controller::scripted: {
      const Eigen::Vector2d field = towardsWaypoint(r.setup.waypoints, r.setup.loop, r.waypoint, r.pose.translation());
      v.head<2>() = r.pose.rotation().transpose() * field;
      if (r.waypoint < r.setup.waypoints.size() && r.setup.waypoints[r.waypoint].theta) {
        v.z() = kTargetGain * angleDifference(*r.setup.waypoints[r.waypoint].theta, r.pose.theta);
      }
      break;
    }
    case Controller::still:
      break;
  }
  return limitVelocity(r.description.walk, v);
}

void SimulatedWorld::stepHead(Robot& r, double dt) {
  const auto& h = r.description.head;
  const double maxSpeed = r.headMaxSpeed > 0.0 ? std::min(r.headMaxSpeed, h.maxSpeed) : h.maxSpeed;
  const double dv = h.maxAcceleration * dt;
  for (Joint* j : {&r.pan, &r.tilt}) {
    const double error = j->target - j->angle;
    // Fastest speed from which the joint still stops on the target, braking by dv per step:
    // k steps of braking from k * dv cover dv * dt * k (k + 1) / 2.
    const double k = 0.5 * (std::sqrt(1.0 + 8.0 * std::abs(error) / (dv * dt)) - 1.0);
    const double desired = std::copysign(std::min({maxSpeed, k * dv, std::abs(error) / dt}), error);
    const double previous = j->velocity;
    j->velocity += std::clamp(desired - j->velocity, -dv, dv);
    const double next = j->angle + j->velocity * dt;
    if ((j->target - next) * error <= 0.0 && std::abs(previous) <= dv) {
      // Arriving slowly enough to stop within one step's acceleration: stop on the target.
      j->angle = j->target;
      j->velocity = 0.0;
    } else {
      j->angle = next;
    }
  }
  r.pan.angle = std::clamp(r.pan.angle, h.panMin, h.panMax);
  r.tilt.angle = std::clamp(r.tilt.angle, h.tiltMin, h.tiltMax);
  // Backlash: the camera side stays put until the servo has taken up half the play.
  auto follow = [](double camera, double servo, double play) {
    return play > 0.0 ? std::clamp(camera, servo - 0.5 * play, servo + 0.5 * play) : servo;
  };
  r.panCamera = follow(r.panCamera, r.pan.angle, r.errors.headBacklash.x());
  r.tiltCamera = follow(r.tiltCamera, r.tilt.angle, r.errors.headBacklash.y());
}

void SimulatedWorld::stepRobot(Robot& r, double dt) {
  const auto& w = r.description.walk;
  const Eigen::Vector3d command = commandedVelocity(r);
  const double dv = w.maxAcceleration * dt;
  const double dw = w.maxAngularAcceleration * dt;
  r.velocity.x() += std::clamp(command.x() - r.velocity.x(), -dv, dv);
  r.velocity.y() += std::clamp(command.y() - r.velocity.y(), -dv, dv);
  r.velocity.z() += std::clamp(command.z() - r.velocity.z(), -dw, dw);

  const Pose2 delta(r.velocity.x() * dt, r.velocity.y() * dt, r.velocity.z() * dt);
  r.pose = r.pose * delta;

  // Odometry: the true step with noise proportional to it, so that it drifts with distance.
  const auto& n = r.description.noise;
  const double distance = delta.translation().norm();
  const Pose2 measured(
      delta.x + gauss(n.odometryTranslation * distance), delta.y + gauss(n.odometryTranslation * distance),
      delta.theta + gauss(n.odometryRotation * std::abs(delta.theta) + n.odometryRotationPerMetre * distance));
  r.odometry = r.odometry * measured;

  r.walking = r.velocity.head<2>().norm() > kStandingSpeed || std::abs(r.velocity.z()) > kStandingSpeed ||
              command.head<2>().norm() > kStandingSpeed || std::abs(command.z()) > kStandingSpeed;
  const double targetWeight = r.walking ? 1.0 : 0.0;
  r.swayWeight += std::clamp(targetWeight - r.swayWeight, -kSwayRampRate * dt, kSwayRampRate * dt);
  const double phaseBefore = r.gaitPhase;
  if (r.swayWeight > 0.0)
    r.gaitPhase = std::fmod(r.gaitPhase + 2.0 * std::numbers::pi * w.stepFrequency * dt, 2.0 * std::numbers::pi);
  else
    r.gaitPhase = 0.0;
  // A foot touches down where the sway turns over, twice per gait cycle (phase 0 and pi).
  const bool contact = r.swayWeight > 0.0 && (r.gaitPhase < phaseBefore ||
                                              (phaseBefore < std::numbers::pi && r.gaitPhase >= std::numbers::pi));
  const RobotErrors& e = r.errors;
  if (contact && (e.shock.x() > 0.0 || e.shock.y() > 0.0)) {
    r.shockAmplitude = r.swayWeight * Eigen::Vector2d(errorGauss(e.shock.x()), errorGauss(e.shock.y()));
    r.lastContact = time_ + dt;
  }
  if (e.imuDrift > 0.0) {
    const double sigma = e.imuDrift * std::sqrt(dt);
    r.imuBias += Eigen::Vector2d(errorGauss(sigma), errorGauss(sigma));
  }
  // The torso rolls once per gait cycle (over each stance foot in turn) and pitches once per step.
  const double roll = r.swayWeight * w.swayRollAmplitude * std::sin(r.gaitPhase);
  const double pitch = r.swayWeight * w.swayPitchAmplitude * std::sin(2.0 * r.gaitPhase);
  r.rollRate = (roll - r.roll) / dt;
  r.pitchRate = (pitch - r.pitch) / dt;
  r.roll = roll;
  r.pitch = pitch;
  stepHead(r, dt);
}

void SimulatedWorld::stepBall(double dt) {
  const Eigen::Vector2d before = ball_.position;
  const double speed = ball_.velocity.norm();
  if (speed > 0.0) {
    const double slower = std::max(0.0, speed - field_.ballRollingDeceleration * dt);
    ball_.velocity *= slower / speed;
  }
  ball_.position += ball_.velocity * dt;
  const double r = 0.5 * field_.ballDiameter;
  const double e = field_.ballRestitution;
  // Bounce off the carpet's edge (the hall's boards).
  const Eigen::Vector2d limit(field_.carpetHalfLength() - r, field_.carpetHalfWidth() - r);
  for (int k = 0; k < 2; ++k) {
    if (std::abs(ball_.position[k]) > limit[k]) {
      ball_.position[k] = std::copysign(limit[k], ball_.position[k]);
      ball_.velocity[k] = -e * ball_.velocity[k];
    }
  }
  // Robots and obstacles push the ball away: it bounces off the moving cylinder.
  auto collide = [&](const Eigen::Vector2d& centre, double radius, const Eigen::Vector2d& velocity) {
    const Eigen::Vector2d d = ball_.position - centre;
    const double minDistance = radius + r;
    const double distance = d.norm();
    if (distance >= minDistance || distance < 1e-9) return;
    const Eigen::Vector2d normal = d / distance;
    ball_.position = centre + normal * minDistance;
    Eigen::Vector2d relative = ball_.velocity - velocity;
    const double approach = relative.dot(normal);
    if (approach < 0.0) relative -= (1.0 + e) * approach * normal;
    ball_.velocity = relative + velocity;
  };
  for (const auto& robot : robots_) {
    collide(robot.pose.translation(), robot.description.body.radius, robot.pose.rotation() * robot.velocity.head<2>());
  }
  for (const auto& o : obstacles_) collide(o.position, o.setup.radius, Eigen::Vector2d::Zero());
  for (const auto& o : field_.obstacles) collide(o.position, o.radius, Eigen::Vector2d::Zero());
  // A goal: the whole ball over the goal line between the posts (line positions are line centres).
  for (const FieldGoal& g : field_.goals) {
    const double line = 0.5 * (g.leftPost.x() + g.rightPost.x());
    const double side = line > 0.0 ? 1.0 : -1.0;
    const double over = side * line + r + 0.5 * field_.lineWidth;
    const double low = std::min(g.leftPost.y(), g.rightPost.y()) + 0.5 * g.postDiameter + r;
    const double high = std::max(g.leftPost.y(), g.rightPost.y()) - 0.5 * g.postDiameter - r;
    if (side * before.x() < over && side * ball_.position.x() >= over && ball_.position.y() > low &&
        ball_.position.y() < high)
      goals_.push_back({time_ + dt, g.opponent});
  }
}

bool SimulatedWorld::applyKick(std::size_t robot, const KickRequest& kick) {
  Robot& r = robots_.at(robot);
  if (!kick.active || !finite(kick.direction) || !finite(kick.speed) || !(kick.speed > 0.0)) return false;
  if (time_ - r.lastKick < kickDuration) return false;
  const Eigen::Vector2d relative = r.pose.rotation().transpose() * (ball_.position - r.pose.translation());
  const double reach = r.description.body.radius + 0.5 * field_.ballDiameter + kickReach;
  // In front of the body, within a foot's reach: either foot, a quarter turn wide.
  if (relative.norm() > reach || relative.x() <= 0.0 || std::abs(relative.y()) > relative.x()) return false;
  const double direction = r.pose.theta + kick.direction + errorGauss(r.errors.kickDirection);
  const double speed = std::max(0.0, kick.speed * (1.0 + errorGauss(r.errors.kickSpeed)));
  ball_.velocity = speed * Eigen::Vector2d(std::cos(direction), std::sin(direction));
  r.lastKick = time_;
  ++kicks_;
  return true;
}

void SimulatedWorld::step(double dt) {
  if (!(dt > 0.0) || !finite(dt)) throw std::invalid_argument("SimulatedWorld::step needs a positive time step");
  for (auto& r : robots_) stepRobot(r, dt);
  for (auto& o : obstacles_) {
    const Eigen::Vector2d v = towardsWaypoint(o.setup.waypoints, o.setup.loop, o.waypoint, o.position);
    o.position += v * dt;
  }
  stepBall(dt);
  time_ += dt;
  lastDt_ = dt;
  ++cycle_;
  for (auto& r : robots_) {
    if (r.renderer) record(r);
  }
}

void SimulatedWorld::applyRequests(std::size_t robot, const HeadJointRequest& head, const WalkRequest& walk) {
  Robot& r = robots_.at(robot);
  const auto& h = r.description.head;
  // Non-finite requests are ignored: a module's NaN must not fling the head or the robot.
  if (finite(head.pan)) r.pan.target = std::clamp(head.pan, h.panMin, h.panMax);
  if (finite(head.tilt)) r.tilt.target = std::clamp(head.tilt, h.tiltMin, h.tiltMax);
  r.headMaxSpeed = finite(head.maxSpeed) && head.maxSpeed > 0.0 ? head.maxSpeed : 0.0;
  if (finite(walk.vx) && finite(walk.vy) && finite(walk.vtheta) && finite(walk.target.x) && finite(walk.target.y) &&
      finite(walk.target.theta)) {
    r.walk = walk;
    if (walk.mode == WalkRequest::Mode::target) r.walkTarget = r.pose * walk.target;
  }
}

RenderScene SimulatedWorld::dynamicScene(std::size_t exceptRobot) const {
  RenderScene scene;
  const FieldColour black = field_.colour("robot");
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (i == exceptRobot) continue;
    const auto& r = robots_[i];
    scene.cylinders.push_back({r.pose.translation(), r.description.body.radius, 0.0, r.description.body.height, black});
  }
  for (const auto& o : obstacles_) scene.cylinders.push_back({o.position, o.setup.radius, 0.0, o.setup.height, black});
  const double radius = 0.5 * field_.ballDiameter;
  scene.spheres.push_back(
      {Eigen::Vector3d(ball_.position.x(), ball_.position.y(), radius), radius, field_.colour("ball")});
  return scene;
}

void SimulatedWorld::spawnFalsePositives(Robot& r, const Pose3& camera) {
  std::erase_if(r.falseObjects, [&](const FalseObject& f) { return f.until < time_; });
  const RobotErrors& e = r.errors;
  if (!(e.blobRate > 0.0) && !(e.borderRobotRate > 0.0)) return;
  const CameraModel& cam = r.renderer->camera();
  const FieldColour black = field_.colour("robot");
  const Eigen::Vector2d foot = r.pose.translation();
  if (e.blobRate > 0.0) {
    const int blobs = std::poisson_distribution<int>(e.blobRate)(errorRng_);
    for (int b = 0; b < blobs; ++b) {
      for (int attempt = 0; attempt < kPlacementTries; ++attempt) {
        const Eigen::Vector2d pixel(errorUniform(0.0, cam.width()), errorUniform(0.0, cam.height()));
        const auto ground = cam.groundPoint(camera, pixel);
        if (!ground) continue;
        const double d = (*ground - foot).norm();
        if (d < e.blobRange.x() || d > e.blobRange.y()) continue;
        const double radius = errorUniform(e.blobRadius.x(), e.blobRadius.y());
        r.falseObjects.push_back({{*ground, radius, 0.0, kBlobHeight, black}, time_ + e.blobLifetime});
        break;
      }
    }
  }
  if (e.borderRobotRate > 0.0 && errorUniform(0.0, 1.0) < e.borderRobotRate) {
    // Centred on the left or right image edge (the ray through the edge's middle row), at a
    // random distance: about half of it in the image.
    const double edge = errorUniform(0.0, 1.0) < 0.5 ? 0.0 : cam.width();
    const Eigen::Vector3d ray = camera.rotation * cam.pixelToRay({edge, cam.cy()});
    const double bearing = std::atan2(ray.y(), ray.x());
    const double d = errorUniform(e.borderRobotRange.x(), e.borderRobotRange.y());
    const Eigen::Vector2d centre =
        camera.translation.head<2>() + d * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
    r.falseObjects.push_back(
        {{centre, r.description.body.radius, 0.0, r.description.body.height, black}, time_ + e.borderRobotLifetime});
  }
}

void SimulatedWorld::renderImage(std::size_t robot, cv::Mat& image) {
  Robot& r = robots_.at(robot);
  const Renderer& renderer = this->renderer(robot);
  const RobotErrors& e = r.errors;
  // The image was exposed before the joint angles of this cycle were read.
  double exposure = time_;
  if (e.imageLatency > 0.0 || e.imageJitter > 0.0)
    exposure -= std::max(0.0, e.imageLatency + errorGauss(e.imageJitter));
  const Pose3 camera = cameraFrom(r, stateAt(r, exposure));
  spawnFalsePositives(r, camera);
  RenderScene scene = dynamicScene(robot);
  scene.time = exposure;
  for (const FalseObject& f : r.falseObjects) scene.cylinders.push_back(f.cylinder);
  if (e.rollingShutter > 0.0) {
    // Rows are read out top first; the last row ends the exposure.
    const int rows = renderer.camera().height();
    std::vector<Pose3> poses(static_cast<std::size_t>(rows));
    for (int v = 0; v < rows; ++v) {
      const double share = rows > 1 ? static_cast<double>(v) / (rows - 1) : 1.0;
      poses[static_cast<std::size_t>(v)] = cameraFrom(r, stateAt(r, exposure - (1.0 - share) * e.rollingShutter));
    }
    renderer.renderRolling(poses, scene, headVelocity(robot), image, rng_);
  } else {
    renderer.render(camera, scene, headVelocity(robot), image, rng_);
  }
}

GroundTruth SimulatedWorld::groundTruth(std::size_t robot) const {
  const Robot& me = robots_.at(robot);
  GroundTruth t;
  t.robotName = me.setup.name;
  t.robotPose = me.pose;
  t.cameraPose = cameraPose(robot);
  t.headPan = me.pan.angle;
  t.headTilt = me.tilt.angle;
  t.walking = me.walking;
  t.ballPosition = ball_.position;
  t.ballVelocity = ball_.velocity;
  t.ballRadius = 0.5 * field_.ballDiameter;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (i == robot) continue;
    const Robot& r = robots_[i];
    t.robots.push_back({r.setup.name, r.pose.translation(), r.pose.theta, r.description.body.radius,
                        r.description.body.height, r.setup.opponent == me.setup.opponent,
                        r.setup.controller == Controller::still});
  }
  int n = 0;
  for (const auto& o : field_.obstacles)
    t.obstacles.push_back({"obstacle" + std::to_string(n++), o.position, 0.0, o.radius, o.height, false, true});
  for (const auto& o : obstacles_) {
    t.obstacles.push_back({"obstacle" + std::to_string(n++), o.position, 0.0, o.setup.radius, o.setup.height, false,
                           o.setup.waypoints.empty()});
  }
  return t;
}

void SimulatedWorld::fillInputs(std::size_t robot, Blackboard& bb) {
  Robot& r = robots_.at(robot);
  const CameraModel& cam = camera(robot);

  auto& frame = bb.add<FrameInfo>(std::string(RepresentationTraits<FrameInfo>::name));
  frame.time = time_;
  frame.cycle = cycle_;
  frame.cycleTime = lastDt_;

  // The driver stamps a frame when it arrives (the latency is unknown to the robot). A dropped
  // frame leaves the previous one in the driver's buffer, which the cycle processes again.
  auto& image = bb.add<CameraImage>(std::string(RepresentationTraits<CameraImage>::name));
  const double dropped = r.errors.droppedFrames;
  if (dropped > 0.0 && errorUniform(0.0, 1.0) < dropped && !r.lastImage.empty()) {
    r.lastImage.copyTo(image.image);
    image.timestamp = r.lastImageTime;
    ++r.framesDropped;
  } else {
    renderImage(robot, image.image);
    image.timestamp = time_;
    if (dropped > 0.0) {
      image.image.copyTo(r.lastImage);
      r.lastImageTime = time_;
    }
  }

  auto& info = bb.add<CameraInfo>(std::string(RepresentationTraits<CameraInfo>::name));
  info = {cam.width(), cam.height(), cam.horizontalFov(), cam.verticalFov(), cam.focalLength(), cam.cx(), cam.cy()};

  const auto& n = r.description.noise;
  auto& joints = bb.add<JointAngles>(std::string(RepresentationTraits<JointAngles>::name));
  joints.headPan = r.pan.angle + gauss(n.jointAngle);
  joints.headTilt = r.tilt.angle + gauss(n.jointAngle);
  joints.time = time_;

  // The IMU's values are imuLatency old (its filter and the serial link) and its attitude drifts.
  const Snapshot sensed = r.errors.imuLatency > 0.0 ? stateAt(r, time_ - r.errors.imuLatency) : snapshot(r);
  auto& imu = bb.add<InertialData>(std::string(RepresentationTraits<InertialData>::name));
  imu.roll = sensed.roll + r.imuBias.x() + gauss(n.imuAngle);
  imu.pitch = sensed.pitch + r.imuBias.y() + gauss(n.imuAngle);
  imu.gyro = Eigen::Vector3d(sensed.rollRate + gauss(n.gyro), sensed.pitchRate + gauss(n.gyro),
                             sensed.yawRate + gauss(n.gyro));
  const Eigen::Matrix3d torso = rotationFromRollPitchYaw(sensed.roll, sensed.pitch, 0.0);
  imu.acc = torso.transpose() * Eigen::Vector3d(0.0, 0.0, kGravity);
  for (int k = 0; k < 3; ++k) imu.acc[k] += gauss(n.acc);

  bb.add<OdometryData>(std::string(RepresentationTraits<OdometryData>::name)).pose = r.odometry;
  bb.add<FieldDimensions>(std::string(RepresentationTraits<FieldDimensions>::name)) = field_;
  bb.add<RobotDescription>(std::string(RepresentationTraits<RobotDescription>::name)) = r.description;
  bb.add<GroundTruth>(std::string(RepresentationTraits<GroundTruth>::name)) = groundTruth(robot);
}

void SimulatedWorld::setRobotPose(std::size_t robot, const Pose2& pose) {
  Robot& r = robots_.at(robot);
  r.pose = pose;
  r.walkTarget = pose;
  // Placed, not moved: the past states would smear the move into the next latency.
  r.history.clear();
  if (r.renderer) record(r);
}

void SimulatedWorld::setHeadAngles(std::size_t robot, double pan, double tilt) {
  Robot& r = robots_.at(robot);
  const auto& h = r.description.head;
  r.pan = {std::clamp(pan, h.panMin, h.panMax), 0.0, std::clamp(pan, h.panMin, h.panMax)};
  r.tilt = {std::clamp(tilt, h.tiltMin, h.tiltMax), 0.0, std::clamp(tilt, h.tiltMin, h.tiltMax)};
  r.panCamera = r.pan.angle;
  r.tiltCamera = r.tilt.angle;
  r.history.clear();
  if (r.renderer) record(r);
}

void SimulatedWorld::setBall(const Eigen::Vector2d& position, const Eigen::Vector2d& velocity) {
  ball_.position = position;
  ball_.velocity = velocity;
}

}  // namespace fovea
