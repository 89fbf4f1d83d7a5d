// The simulator's error sources of a real robot (RobotErrors, docs/scenarios.md "Error
// sources"): each does what the robot file says, each is seeded, and all are off unless set.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string_view>

#include "SimTestScene.h"
#include "fovea/Blackboard.h"
#include "fovea/Config.h"
#include "fovea/math/Angle.h"
#include "representations/platform/CameraImage.h"
#include "representations/platform/InertialData.h"
#include "representations/platform/JointAngles.h"

namespace {

// A power of two, so that times are exact in binary and a latency of whole steps lands exactly
// on a recorded state.
constexpr double kDt = 1.0 / 32.0;

using fovea::RobotErrors;
using fovea::SimulatedWorld;

std::size_t imageHash(const cv::Mat& image) {
  return std::hash<std::string_view>{}(
      std::string_view(reinterpret_cast<const char*>(image.data), image.total() * image.elemSize()));
}

/// The robot "self" at (-1, 0) facing +x on the 2011 field with the given error sources, an
/// obstacle pole `poleAt` m ahead if positive, noise-free camera and sensors unless `noisy`.
std::unique_ptr<SimulatedWorld> errorWorld(const RobotErrors& errors, std::uint64_t seed = 1, double poleAt = 0.0,
                                           bool noisy = false) {
  std::vector<fovea::ScenarioObstacle> obstacles;
  if (poleAt > 0.0) {
    obstacles.emplace_back();
    obstacles.back().position = {-1.0 + poleAt, 0.0};
  }
  const fovea::Scenario s = makeTestScenario({}, obstacles);
  auto robot = fovea::loadRobot("robots/dd2010.yaml");
  if (!noisy) {
    robot.camera.pixelNoise = 0.0;
    robot.camera.exposureTime = 0.0;
    robot.noise.jointAngle = robot.noise.imuAngle = robot.noise.gyro = robot.noise.acc = 0.0;
    robot.noise.odometryTranslation = robot.noise.odometryRotation = robot.noise.odometryRotationPerMetre = 0.0;
  }
  return std::make_unique<SimulatedWorld>(s, fovea::loadField("configs/fields/kidsize-2011.yaml"),
                                          std::vector<RobotDescription>{robot}, seed, std::vector<RobotErrors>{errors});
}

HeadJointRequest head(double pan, double tilt) {
  HeadJointRequest h;
  h.pan = pan;
  h.tilt = tilt;
  return h;
}

WalkRequest walkInPlace() {
  WalkRequest w;
  w.mode = WalkRequest::Mode::velocity;
  w.vx = 0.01;
  return w;
}

bool isBlack(const cv::Vec3b& p) { return p[0] < 40 && p[1] < 40 && p[2] < 40; }

/// The lowest black row in column u, or -1.
int lowestBlackRow(const cv::Mat& image, int u) {
  for (int v = image.rows - 1; v >= 0; --v) {
    if (isBlack(image.at<cv::Vec3b>(v, u))) return v;
  }
  return -1;
}

std::filesystem::path writeRobot(const std::string& name, const std::string& errors) {
  std::ifstream in("robots/dd2010.yaml");
  std::stringstream text;
  text << in.rdbuf() << errors;
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text.str();
  return path;
}

}  // namespace

TEST(ErrorSources, OffUnlessTheRobotFileSetsThem) {
  for (const char* file : {"robots/dd2010.yaml", "robots/modern-kidsize.yaml", "robots/nao-v6.yaml"}) {
    const RobotErrors e = fovea::loadRobotErrors(file);
    EXPECT_EQ(e.imageLatency, 0.0) << file;
    EXPECT_TRUE(e.calibration.isZero(0.0) && e.calibrationSigma.isZero(0.0) && e.headBacklash.isZero(0.0)) << file;
    EXPECT_EQ(e.droppedFrames + e.blobRate + e.borderRobotRate + e.rollingShutter + e.imuLatency + e.imuDrift, 0.0)
        << file;
  }
  // All sources off render and sense exactly what a world without error sources does.
  auto plain = errorWorld(RobotErrors{}, 3, 2.0, true);
  fovea::Scenario s = plain->scenario();
  auto robot = plain->description(0);
  SimulatedWorld none(s, plain->field(), {robot}, 3);
  for (int i = 0; i < 5; ++i) {
    fovea::Blackboard a, b;
    plain->applyRequests(0, head(0.3 * i, 0.4), walkInPlace());
    none.applyRequests(0, head(0.3 * i, 0.4), walkInPlace());
    plain->fillInputs(0, a);
    none.fillInputs(0, b);
    EXPECT_EQ(imageHash(a.get<CameraImage>().image), imageHash(b.get<CameraImage>().image));
    EXPECT_EQ(a.get<InertialData>().roll, b.get<InertialData>().roll);
    plain->step(kDt);
    none.step(kDt);
  }
}

TEST(ErrorSources, LoadedFromTheRobotFileWithLocatedErrors) {
  const auto good = writeRobot("fovea-errors-good.yaml",
                               "errors:\n  imageLatency: 0.03\n  headBacklash: [0.01, 0.02]\n"
                               "  calibration: [0.0, 0.0175, -0.01]\n  blobRange: [0.5, 2.5]\n");
  const RobotErrors e = fovea::loadRobotErrors(good);
  EXPECT_DOUBLE_EQ(e.imageLatency, 0.03);
  EXPECT_DOUBLE_EQ(e.headBacklash.y(), 0.02);
  EXPECT_DOUBLE_EQ(e.calibration.y(), 0.0175);
  EXPECT_DOUBLE_EQ(e.blobRange.x(), 0.5);
  EXPECT_DOUBLE_EQ(e.blobRadius.y(), 0.05);  // the default where the file says nothing
  // The description loader accepts the section and ignores it: modules never see the errors.
  EXPECT_NO_THROW(fovea::loadRobot(good));

  auto message = [](const std::string& text) {
    try {
      fovea::loadRobotErrors(writeRobot("fovea-errors-bad.yaml", text));
    } catch (const fovea::ConfigError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  // The appended section's second line, after the robot file's own lines.
  std::ifstream robotFile("robots/dd2010.yaml");
  const auto robotLines = std::count(std::istreambuf_iterator<char>(robotFile), {}, '\n');
  EXPECT_NE(message("errors:\n  imageLatnecy: 0.03\n")
                .find(":" + std::to_string(robotLines + 2) +
                      ":3: unknown key 'errors.imageLatnecy' (did you mean 'imageLatency'?)"),
            std::string::npos)
      << message("errors:\n  imageLatnecy: 0.03\n");
  EXPECT_NE(message("errors:\n  droppedFrames: 1.0\n").find("'errors.droppedFrames' must be below 1"),
            std::string::npos);
  EXPECT_NE(message("errors:\n  blobRange: [2.0, 1.0]\n").find("must be [min, max] with min <= max"),
            std::string::npos);
  EXPECT_NE(message("errors:\n  imageLatency: -0.01\n").find("imageLatency"), std::string::npos);
}

TEST(ErrorSources, CalibrationTiltMovesTheProjectedGroundPointAsTheGeometrySays) {
  // The pole's foot 2 m ahead, the head tilted to put it near the optical axis; the camera is
  // really tilted 1 deg further down than the robot believes.
  const double tiltError = 1.0 * M_PI / 180.0;
  RobotErrors e;
  e.calibration.y() = tiltError;
  auto truth = errorWorld(RobotErrors{}, 1, 2.0);
  auto biased = errorWorld(e, 1, 2.0);
  for (auto* w : {truth.get(), biased.get()}) w->setHeadAngles(0, 0.0, 0.27);
  EXPECT_EQ(biased->calibrationError(0).y(), tiltError);

  fovea::Blackboard a, b;
  truth->fillInputs(0, a);
  biased->fillInputs(0, b);
  const cv::Mat& clean = a.get<CameraImage>().image;
  const cv::Mat& tilted = b.get<CameraImage>().image;
  const int u = clean.cols / 2;
  const int footClean = lowestBlackRow(clean, u);
  const int footTilted = lowestBlackRow(tilted, u);
  ASSERT_GT(footClean, 0);
  ASSERT_GT(footTilted, 0);
  // Turning the camera down by delta moves a point near the image centre up by f * tan(delta) rows.
  const double f = truth->camera(0).focalLength();
  EXPECT_NEAR(footClean - footTilted, f * std::tan(tiltError), 1.5);

  // Projected through the camera pose the robot believes (the nominal chain), the foot lands
  // where the geometry says: h / tan(atan(h / d) - delta) instead of d.
  const auto& robot = biased->description(0);
  const fovea::Pose3 believed = SimulatedWorld::cameraPose(robot, biased->robotPose(0), 0.0, 0.0, 0.0, 0.27);
  const double h = believed.translation.z();
  const double d = 0.9 - believed.translation.x();  // the pole's front face (x = 0.9) from the camera's foot
  const auto seen = biased->camera(0).groundPoint(believed, {u + 0.5, footTilted + 1.0});
  const auto seenClean = truth->camera(0).groundPoint(believed, {u + 0.5, footClean + 1.0});
  ASSERT_TRUE(seen && seenClean);
  const double cleanDistance = seenClean->x() - believed.translation.x();
  EXPECT_NEAR(cleanDistance, d, 0.02);
  const double expected = h / std::tan(std::atan(h / cleanDistance) - tiltError);
  EXPECT_NEAR(seen->x() - believed.translation.x(), expected, 0.02);
  EXPECT_GT(expected - cleanDistance, 0.12);  // about 15 cm at 2 m: the error is not small
}

TEST(ErrorSources, ImageLatencyShowsTheCameraAsItWasWhileTheHeadMoves) {
  // Latency of exactly two steps: the image is the one a latency-free camera took two steps ago.
  RobotErrors e;
  e.imageLatency = 2 * kDt;
  auto late = errorWorld(e, 1, 1.5);
  auto now = errorWorld(RobotErrors{}, 1, 1.5);
  std::vector<std::size_t> hashes;
  for (int i = 0; i < 12; ++i) {
    for (auto* w : {late.get(), now.get()}) w->applyRequests(0, head(1.0, 0.4), WalkRequest{});
    fovea::Blackboard a, b;
    late->fillInputs(0, a);
    now->fillInputs(0, b);
    hashes.push_back(imageHash(b.get<CameraImage>().image));
    if (i >= 4) {
      EXPECT_EQ(imageHash(a.get<CameraImage>().image), hashes[i - 2]) << i;
      EXPECT_NE(imageHash(a.get<CameraImage>().image), hashes[i]) << i;  // the head moves
      // The joints are read now: the measured angle is the latency-free camera's.
      EXPECT_EQ(a.get<JointAngles>().headPan, b.get<JointAngles>().headPan);
    }
    late->step(kDt);
    now->step(kDt);
  }
  // Jitter: the same seed gives the same frames, another seed other frames.
  e.imageJitter = 0.01;
  auto j1 = errorWorld(e, 5, 1.5), j2 = errorWorld(e, 5, 1.5), j3 = errorWorld(e, 6, 1.5);
  int differ = 0;
  for (int i = 0; i < 8; ++i) {
    fovea::Blackboard a, b, c;
    for (auto* w : {j1.get(), j2.get(), j3.get()}) w->applyRequests(0, head(-1.0, 0.4), WalkRequest{});
    j1->fillInputs(0, a);
    j2->fillInputs(0, b);
    j3->fillInputs(0, c);
    EXPECT_EQ(imageHash(a.get<CameraImage>().image), imageHash(b.get<CameraImage>().image));
    differ += imageHash(a.get<CameraImage>().image) != imageHash(c.get<CameraImage>().image);
    for (auto* w : {j1.get(), j2.get(), j3.get()}) w->step(kDt);
  }
  EXPECT_GE(differ, 4);
}

TEST(ErrorSources, BacklashLetsTheCameraLagTheServoByHalfThePlay) {
  RobotErrors e;
  e.headBacklash = {0.04, 0.02};
  auto world = errorWorld(e);
  world->setHeadAngles(0, 0.0, 0.3);
  world->applyRequests(0, head(0.5, 0.5), WalkRequest{});
  for (int i = 0; i < 64; ++i) world->step(kDt);
  EXPECT_DOUBLE_EQ(world->headPan(0), 0.5);
  // Pushed from below: half the play behind (the servo's profile may overshoot by a little).
  const Eigen::Vector2d pushed = world->cameraHeadAngles(0);
  EXPECT_NEAR(pushed.x(), 0.48, 0.002);
  EXPECT_NEAR(pushed.y(), 0.49, 0.002);
  // Back by less than the play: the camera does not move at all.
  world->applyRequests(0, head(0.47, 0.49), WalkRequest{});
  for (int i = 0; i < 64; ++i) world->step(kDt);
  EXPECT_EQ(world->cameraHeadAngles(0), pushed);
  // Further back: now it trails on the other side.
  world->applyRequests(0, head(0.2, 0.3), WalkRequest{});
  for (int i = 0; i < 64; ++i) world->step(kDt);
  EXPECT_NEAR(world->cameraHeadAngles(0).x(), 0.22, 0.002);
  EXPECT_NEAR(world->cameraHeadAngles(0).y(), 0.31, 0.002);
  // The servo reports its own angle; the camera's true heading is the lagging one.
  fovea::Blackboard bb;
  world->fillInputs(0, bb);
  EXPECT_DOUBLE_EQ(bb.get<JointAngles>().headPan, 0.2);
  const Eigen::Vector3d axis = world->cameraPose(0).rotation.col(0);
  EXPECT_NEAR(std::atan2(axis.y(), axis.x()), world->cameraHeadAngles(0).x(), 1e-9);
}

TEST(ErrorSources, ImuIsLateAndDrifts) {
  RobotErrors e;
  e.imuLatency = 3 * kDt;
  auto world = errorWorld(e);
  world->applyRequests(0, head(0.0, 0.3), walkInPlace());
  std::vector<double> roll;
  for (int i = 0; i < 64; ++i) {
    roll.push_back(world->torsoRoll(0));
    if (i >= 3) {
      fovea::Blackboard bb;
      world->fillInputs(0, bb);
      EXPECT_EQ(bb.get<InertialData>().roll, roll[i - 3]) << i;
    }
    world->step(kDt);
  }
  EXPECT_GT(*std::max_element(roll.begin(), roll.end()), 0.03);  // it sways, so the latency shows

  // Drift: a random walk of the attitude's bias, sigma * sqrt(t) after t seconds.
  RobotErrors drift;
  drift.imuDrift = 0.002;
  double squares = 0.0;
  const int seeds = 40;
  for (int seed = 1; seed <= seeds; ++seed) {
    auto w = errorWorld(drift, seed);
    for (int i = 0; i < 16 * 32; ++i) w->step(kDt);
    fovea::Blackboard bb;
    w->fillInputs(0, bb);
    squares += std::pow(bb.get<InertialData>().roll, 2) + std::pow(bb.get<InertialData>().pitch, 2);
  }
  const double rms = std::sqrt(squares / (2 * seeds));
  EXPECT_NEAR(rms, 0.002 * 4.0, 0.002 * 4.0 * 0.3);
}

TEST(ErrorSources, WalkingShocksKnockTheCameraAtFootContact) {
  RobotErrors e;
  e.shock = {0.0, 0.02};
  e.shockDecay = 0.05;
  auto world = errorWorld(e, 7);
  world->applyRequests(0, head(0.0, 0.3), walkInPlace());
  const auto& robot = world->description(0);
  std::vector<double> knocks;
  double previous = 0.0;
  for (int i = 0; i < 20 * 32; ++i) {
    world->step(kDt);
    const fovea::Pose3 nominal = SimulatedWorld::cameraPose(
        robot, world->robotPose(0), world->torsoRoll(0), world->torsoPitch(0), world->headPan(0), world->headTilt(0));
    const Eigen::Matrix3d knock = nominal.rotation.transpose() * world->cameraPose(0).rotation;
    const double pitch = std::asin(-knock(2, 0));
    // A knock starts where the deviation jumps instead of decaying.
    if (std::abs(pitch) > std::abs(previous) * std::exp(-kDt / e.shockDecay) + 1e-12) knocks.push_back(pitch);
    previous = pitch;
  }
  // Two foot contacts per gait cycle at 1.4 Hz over the 20 s, after the sway's ramp.
  EXPECT_NEAR(static_cast<double>(knocks.size()), 2 * 1.4 * 20, 3.0);
  double squares = 0.0;
  for (double k : knocks) squares += k * k;
  EXPECT_NEAR(std::sqrt(squares / knocks.size()), 0.02, 0.006);
  // Standing still, the knocks die away.
  world->applyRequests(0, head(0.0, 0.3), WalkRequest{});
  for (int i = 0; i < 64; ++i) world->step(kDt);
  const fovea::Pose3 nominal =
      SimulatedWorld::cameraPose(robot, world->robotPose(0), 0.0, 0.0, world->headPan(0), world->headTilt(0));
  EXPECT_TRUE(world->cameraPose(0).rotation.isApprox(nominal.rotation, 1e-9));
}

TEST(ErrorSources, DroppedFramesDropAtTheSetRateUnderASeed) {
  RobotErrors e;
  e.droppedFrames = 0.2;
  const int frames = 400;
  auto count = [&](std::uint64_t seed, std::vector<std::size_t>* hashes) {
    auto world = errorWorld(e, seed, 1.0);
    std::size_t previousHash = 0;
    double previousStamp = -1.0;
    for (int i = 0; i < frames; ++i) {
      world->applyRequests(0, head(std::sin(0.1 * i), 0.4), WalkRequest{});
      fovea::Blackboard bb;
      const std::uint64_t before = world->framesDropped(0);
      world->fillInputs(0, bb);
      const auto& image = bb.get<CameraImage>();
      if (world->framesDropped(0) > before) {
        // The cycle gets the previous frame again, with its old time stamp.
        EXPECT_EQ(imageHash(image.image), previousHash);
        EXPECT_EQ(image.timestamp, previousStamp);
      } else {
        EXPECT_EQ(image.timestamp, world->time());
      }
      previousHash = imageHash(image.image);
      previousStamp = image.timestamp;
      if (hashes) hashes->push_back(previousHash);
      world->step(kDt);
    }
    return world->framesDropped(0);
  };
  std::vector<std::size_t> a, b;
  const auto dropped = count(11, &a);
  // Binomial(400, 0.2): 80 +- 8 (1 sigma).
  EXPECT_NEAR(static_cast<double>(dropped), 0.2 * frames, 4 * std::sqrt(frames * 0.2 * 0.8));
  EXPECT_EQ(count(11, &b), dropped);
  EXPECT_EQ(a, b);
}

TEST(ErrorSources, FalsePositivesAreDrawnIntoTheImage) {
  // An empty stretch of carpet ahead: no black pixel unless the error sources draw one.
  RobotErrors blobs;
  blobs.blobRate = 4.0;
  blobs.blobRange = {1.0, 2.0};
  blobs.blobRadius = {0.03, 0.05};
  auto clean = errorWorld(RobotErrors{});
  auto dirty = errorWorld(blobs, 2);
  for (auto* w : {clean.get(), dirty.get()}) w->setHeadAngles(0, 0.0, 0.35);
  int framesWithBlobs = 0;
  for (int i = 0; i < 10; ++i) {
    fovea::Blackboard a, b;
    clean->fillInputs(0, a);
    dirty->fillInputs(0, b);
    const cv::Mat& cleanImage = a.get<CameraImage>().image;
    const cv::Mat& image = b.get<CameraImage>().image;
    const fovea::Pose3 camera = dirty->cameraPose(0);
    int black = 0;
    for (int v = 0; v < image.rows; ++v) {
      for (int u = 0; u < image.cols; ++u) {
        ASSERT_FALSE(isBlack(cleanImage.at<cv::Vec3b>(v, u)));
        if (!isBlack(image.at<cv::Vec3b>(v, u))) continue;
        ++black;
        // Every blob pixel lies on the carpet within the range (plus a blob radius).
        const auto g = dirty->camera(0).groundPoint(camera, {u + 0.5, v + 0.5});
        ASSERT_TRUE(g);
        const double d = (*g - dirty->robotPose(0).translation()).norm();
        // A blob's 1 cm top seen from 0.55 m projects up to 4 cm beyond it.
        EXPECT_GE(d, 1.0 - 0.1);
        EXPECT_LE(d, 2.0 + 0.1);
      }
    }
    framesWithBlobs += black > 0;
    clean->step(kDt);
    dirty->step(kDt);
  }
  EXPECT_GE(framesWithBlobs, 9);  // P(no blob in view) = e^-4 per frame

  // Partial robots: black at the left or right image edge, never in the middle.
  RobotErrors border;
  border.borderRobotRate = 1.0;
  border.borderRobotRange = {1.0, 2.0};
  auto world = errorWorld(border, 4);
  world->setHeadAngles(0, 0.0, 0.3);
  for (int i = 0; i < 6; ++i) {
    fovea::Blackboard bb;
    world->fillInputs(0, bb);
    const cv::Mat& image = bb.get<CameraImage>().image;
    const bool left = lowestBlackRow(image, 0) >= 0;
    const bool right = lowestBlackRow(image, image.cols - 1) >= 0;
    EXPECT_TRUE(left || right) << i;
    EXPECT_EQ(lowestBlackRow(image, image.cols / 2), -1) << i;
    world->step(kDt);
  }
}

TEST(ErrorSources, RollingShutterExposesEachRowFromItsOwnPose) {
  RobotErrors e;
  e.rollingShutter = 4 * kDt;  // long, so that the rows' poses differ by whole recorded steps
  auto world = errorWorld(e, 1, 1.5);
  for (int i = 0; i < 8; ++i) {
    world->applyRequests(0, head(1.5, 0.4), WalkRequest{});
    world->step(kDt);
  }
  cv::Mat rolling, first, last;
  world->renderImage(0, rolling);
  const double t = world->time();
  world->renderer(0).renderClean(world->cameraPoseAt(0, t - e.rollingShutter), world->dynamicScene(0), first);
  world->renderer(0).renderClean(world->cameraPose(0), world->dynamicScene(0), last);
  const int bottom = rolling.rows - 1;
  EXPECT_EQ(cv::norm(rolling.row(0), first.row(0), cv::NORM_L1), 0.0);
  EXPECT_EQ(cv::norm(rolling.row(bottom), last.row(bottom), cv::NORM_L1), 0.0);
  EXPECT_GT(cv::norm(rolling.row(0), last.row(0), cv::NORM_L1), 0.0);  // the head turned meanwhile
}

TEST(ErrorSources, SameSeedSameImagesBitForBit) {
  RobotErrors all;
  all.imageLatency = 0.03;
  all.imageJitter = 0.005;
  all.headBacklash = {0.01, 0.01};
  all.calibrationSigma = {0.01, 0.01, 0.01};
  all.imuLatency = 0.02;
  all.imuDrift = 0.001;
  all.shock = {0.01, 0.02};
  all.droppedFrames = 0.1;
  all.blobRate = 1.0;
  all.borderRobotRate = 0.2;
  all.rollingShutter = 0.02;
  auto run = [&](std::uint64_t seed) {
    auto world = errorWorld(all, seed, 1.5, true);
    std::vector<std::size_t> out;
    for (int i = 0; i < 20; ++i) {
      world->applyRequests(0, head(std::sin(0.3 * i), 0.4), walkInPlace());
      fovea::Blackboard bb;
      world->fillInputs(0, bb);
      out.push_back(imageHash(bb.get<CameraImage>().image));
      out.push_back(std::hash<double>{}(bb.get<InertialData>().pitch));
      world->step(kDt);
    }
    return out;
  };
  EXPECT_EQ(run(9), run(9));
  EXPECT_NE(run(9), run(10));
}
