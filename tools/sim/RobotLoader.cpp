#include "RobotLoader.h"

#include "fovea/YamlMap.h"

namespace fovea {

namespace {
const std::vector<std::string> kSections = {"name",  "body", "head", "walk", "camera", "noise", "angularUncertainty",
                                            "errors"};

/// A [min, max] pair within range, min <= max.
Eigen::Vector2d interval(const YamlMap& m, const std::string& key, const Range& range,
                         const Eigen::Vector2d& fallback) {
  if (!m.has(key)) return fallback;
  const Eigen::Vector2d v = m.vector2(key, range);
  if (v.x() > v.y()) throw ConfigError(m.where(key), "'" + m.keyPath(key) + "' must be [min, max] with min <= max");
  return v;
}
}  // namespace

RobotDescription loadRobot(const std::filesystem::path& path) {
  const std::string file = path.string();
  const YamlMap r = YamlMap::file(file, kSections);
  RobotDescription d;
  d.name = r.text("name");

  const YamlMap body = r.map("body", {"height", "radius"});
  d.body.height = body.number("height", Range::positive("m", 2.0));
  d.body.radius = body.number("radius", Range::positive("m", 1.0));

  const YamlMap head = r.map("head", {"neckOffset", "cameraOffset", "cameraPitch", "panMin", "panMax", "tiltMin",
                                      "tiltMax", "maxSpeed", "maxAcceleration"});
  d.head.neckOffset = head.vector3("neckOffset", {-1.0, 2.0, false, "m"});
  if (d.head.neckOffset.z() <= 0.0 || d.head.neckOffset.z() >= d.body.height) {
    throw ConfigError(head.where("neckOffset"),
                      "'head.neckOffset' must put the neck above the ground and below "
                      "'body.height' (" +
                          std::to_string(d.body.height) + " m)");
  }
  d.head.cameraOffset = head.vector3("cameraOffset", {-0.5, 0.5, false, "m"});
  d.head.cameraPitch = head.number("cameraPitch", {-1.6, 1.6, false, "rad"}, 0.0);
  d.head.panMin = head.number("panMin", {-3.15, 0.0, false, "rad"});
  d.head.panMax = head.number("panMax", {0.0, 3.15, false, "rad"});
  d.head.tiltMin = head.number("tiltMin", {-1.6, 1.6, false, "rad"});
  d.head.tiltMax = head.number("tiltMax", {d.head.tiltMin, 1.6, true, "rad"});
  d.head.maxSpeed = head.number("maxSpeed", Range::positive("rad/s", 50.0));
  d.head.maxAcceleration = head.number("maxAcceleration", Range::positive("rad/s^2", 1000.0));

  const YamlMap walk =
      r.map("walk", {"maxForwardSpeed", "maxBackwardSpeed", "maxSidewaysSpeed", "maxTurnSpeed", "maxAcceleration",
                     "maxAngularAcceleration", "swayRollAmplitude", "swayPitchAmplitude", "stepFrequency"});
  d.walk.maxForwardSpeed = walk.number("maxForwardSpeed", Range::nonNegative("m/s", 5.0));
  d.walk.maxBackwardSpeed = walk.number("maxBackwardSpeed", Range::nonNegative("m/s", 5.0));
  d.walk.maxSidewaysSpeed = walk.number("maxSidewaysSpeed", Range::nonNegative("m/s", 5.0));
  d.walk.maxTurnSpeed = walk.number("maxTurnSpeed", Range::nonNegative("rad/s", 20.0));
  d.walk.maxAcceleration = walk.number("maxAcceleration", Range::positive("m/s^2", 50.0));
  d.walk.maxAngularAcceleration = walk.number("maxAngularAcceleration", Range::positive("rad/s^2", 100.0));
  d.walk.swayRollAmplitude = walk.number("swayRollAmplitude", Range::nonNegative("rad", 0.5));
  d.walk.swayPitchAmplitude = walk.number("swayPitchAmplitude", Range::nonNegative("rad", 0.5));
  d.walk.stepFrequency = walk.number("stepFrequency", Range::positive("Hz", 10.0));

  const YamlMap camera = r.map("camera", {"width", "height", "horizontalFov", "pixelNoise", "exposureTime"});
  d.camera.width = camera.integer("width", 16, 8192);
  d.camera.height = camera.integer("height", 16, 8192);
  d.camera.horizontalFov = camera.number("horizontalFov", {0.0, 3.1, true, "rad"});
  d.camera.pixelNoise = camera.number("pixelNoise", Range::nonNegative("intensity levels (0-255)", 100.0), 0.0);
  d.camera.exposureTime = camera.number("exposureTime", Range::nonNegative("s", 0.1), 0.0);

  const YamlMap noise = r.map("noise", {"jointAngle", "imuAngle", "gyro", "acc", "odometryTranslation",
                                        "odometryRotation", "odometryRotationPerMetre", "kickSpeed", "kickDirection"});
  d.noise.jointAngle = noise.number("jointAngle", Range::nonNegative("rad", 0.5));
  d.noise.imuAngle = noise.number("imuAngle", Range::nonNegative("rad", 0.5));
  d.noise.gyro = noise.number("gyro", Range::nonNegative("rad/s", 5.0));
  d.noise.acc = noise.number("acc", Range::nonNegative("m/s^2", 20.0));
  d.noise.odometryTranslation = noise.number("odometryTranslation", Range::nonNegative("(share of the distance)", 1.0));
  d.noise.odometryRotation = noise.number("odometryRotation", Range::nonNegative("(share of the angle)", 1.0));
  d.noise.odometryRotationPerMetre = noise.number("odometryRotationPerMetre", Range::nonNegative("rad/m", 1.0));

  const YamlMap u = r.map("angularUncertainty", {"standingTilt", "standingPan", "walkingTilt", "walkingPan"});
  d.angularUncertainty.standingTilt = u.number("standingTilt", Range::nonNegative("rad", 0.5));
  d.angularUncertainty.standingPan = u.number("standingPan", Range::nonNegative("rad", 0.5));
  d.angularUncertainty.walkingTilt = u.number("walkingTilt", Range::nonNegative("rad", 0.5));
  d.angularUncertainty.walkingPan = u.number("walkingPan", Range::nonNegative("rad", 0.5));
  return d;
}

RobotErrors loadRobotErrors(const std::filesystem::path& path) {
  const YamlMap r = YamlMap::file(path, kSections);
  RobotErrors e;
  // The kick's spread is the robot's noise (`noise:`), but only the simulator applies it.
  if (r.has("noise")) {
    const YamlMap noise = r.openMap("noise");
    e.kickSpeed = noise.number("kickSpeed", {0.0, 1.0, false, "(share of the speed)"}, 0.0);
    e.kickDirection = noise.number("kickDirection", {0.0, 1.0, false, "rad"}, 0.0);
  }
  if (!r.has("errors")) return e;
  const YamlMap m =
      r.map("errors", {"imageLatency", "imageJitter", "headBacklash", "calibration", "calibrationSigma", "imuLatency",
                       "imuDrift", "shock", "shockDecay", "droppedFrames", "blobRate", "blobRadius", "blobRange",
                       "blobLifetime", "borderRobotRate", "borderRobotRange", "borderRobotLifetime", "rollingShutter", "whiteBalance"});
  auto pair = [&](const std::string& key, const Range& range) {
    return m.has(key) ? m.vector2(key, range) : Eigen::Vector2d::Zero().eval();
  };
  auto triple = [&](const std::string& key, const Range& range) {
    return m.has(key) ? m.vector3(key, range) : Eigen::Vector3d::Zero().eval();
  };
  e.imageLatency = m.number("imageLatency", {0.0, 0.2, false, "s"}, 0.0);
  e.imageJitter = m.number("imageJitter", {0.0, 0.05, false, "s"}, 0.0);
  e.headBacklash = pair("headBacklash", {0.0, 0.2, false, "rad"});
  e.calibration = triple("calibration", {-0.2, 0.2, false, "rad"});
  e.calibrationSigma = triple("calibrationSigma", {0.0, 0.1, false, "rad"});
  e.imuLatency = m.number("imuLatency", {0.0, 0.2, false, "s"}, 0.0);
  e.imuDrift = m.number("imuDrift", {0.0, 0.1, false, "rad/sqrt(s)"}, 0.0);
  e.shock = pair("shock", {0.0, 0.2, false, "rad"});
  e.shockDecay = m.number("shockDecay", Range::positive("s", 1.0), e.shockDecay);
  e.droppedFrames = m.number("droppedFrames", {0.0, 1.0, false, "(share of frames)"}, 0.0);
  if (e.droppedFrames >= 1.0) throw ConfigError(m.where("droppedFrames"), "'errors.droppedFrames' must be below 1");
  e.blobRate = m.number("blobRate", {0.0, 50.0, false, "(blobs per frame)"}, 0.0);
  e.blobRadius = interval(m, "blobRadius", {0.001, 0.5, false, "m"}, e.blobRadius);
  e.blobRange = interval(m, "blobRange", {0.0, 20.0, false, "m"}, e.blobRange);
  e.blobLifetime = m.number("blobLifetime", {0.0, 10.0, false, "s"}, 0.0);
  e.borderRobotRate = m.number("borderRobotRate", {0.0, 1.0, false, "(share of frames)"}, 0.0);
  e.borderRobotRange = interval(m, "borderRobotRange", {0.0, 20.0, false, "m"}, e.borderRobotRange);
  e.borderRobotLifetime = m.number("borderRobotLifetime", {0.0, 10.0, false, "s"}, 0.0);
  e.rollingShutter = m.number("rollingShutter", {0.0, 0.1, false, "s"}, 0.0);
  e.whiteBalance = m.number("whiteBalance", {0.0, 15000.0, false, "K (0: balanced for the light)"}, 0.0);
  return e;
}

}  // namespace fovea
