#include "RobotLoader.h"

#include "fovea/YamlMap.h"

namespace fovea {

RobotDescription loadRobot(const std::filesystem::path& path) {
  const std::string file = path.string();
  const YamlMap r = YamlMap::file(file, {"name", "body", "head", "walk", "camera", "noise", "angularUncertainty"});
  RobotDescription d;
  d.name = r.text("name");

  const YamlMap body = r.map("body", {"height", "radius"});
  d.body.height = body.number("height", Range::positive("m", 2.0));
  d.body.radius = body.number("radius", Range::positive("m", 1.0));

  const YamlMap head = r.map("head", {"neckOffset", "cameraOffset", "cameraPitch", "panMin", "panMax", "tiltMin",
                                      "tiltMax", "maxSpeed", "maxAcceleration"});
  d.head.neckOffset = head.vector3("neckOffset", {-1.0, 2.0, false, "m"});
  if (d.head.neckOffset.z() <= 0.0 || d.head.neckOffset.z() >= d.body.height) {
    throw ConfigError(head.where("neckOffset"), "'head.neckOffset' must put the neck above the ground and below "
                                                "'body.height' (" + std::to_string(d.body.height) + " m)");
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
                                        "odometryRotation", "odometryRotationPerMetre"});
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

}  // namespace fovea
