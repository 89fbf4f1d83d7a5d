#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "RobotLoader.h"
#include "SimulatedWorld.h"
#include "fovea/Pipeline.h"
#include "fovea/Registry.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/InertialData.h"
#include "representations/platform/JointAngles.h"
#include "representations/platform/OdometryData.h"
#include "representations/platform/RobotDescription.h"

namespace {

class Harness {
 public:
  Harness() {
    static const fovea::Registry reg(fovea::Registry::defaultSearchPath());
    fovea::PipelineConfig config;
    config.providers["CameraMatrix"] = {YAML::Node("CameraMatrixProvider"), {}};
    fovea::PlatformSpec platform;
    platform.provides = {{"FrameInfo", &fovea::typeOps<FrameInfo>()},
                         {"JointAngles", &fovea::typeOps<JointAngles>()},
                         {"InertialData", &fovea::typeOps<InertialData>()},
                         {"OdometryData", &fovea::typeOps<OdometryData>()},
                         {"RobotDescription", &fovea::typeOps<RobotDescription>()}};
    pipeline_ = std::make_unique<fovea::Pipeline>(config, reg, platform);
    bb().get<RobotDescription>() = fovea::loadRobot("robots/dd2010.yaml");
  }
  fovea::Blackboard& bb() { return pipeline_->blackboard(); }
  const CameraMatrix& step(double time) {
    bb().get<FrameInfo>().time = time;
    pipeline_->runCycle();
    return bb().get<CameraMatrix>();
  }

 private:
  std::unique_ptr<fovea::Pipeline> pipeline_;
};

TEST(CameraMatrixProvider, SameChainAsTheSimulator) {
  Harness h;
  const RobotDescription robot = h.bb().get<RobotDescription>();
  for (const auto& [roll, pitch, pan, tilt] : {std::array{0.0, 0.0, 0.0, 0.0}, std::array{0.05, -0.02, 0.7, 0.4},
                                               std::array{-0.06, 0.02, -1.2, -0.3}}) {
    h.bb().get<InertialData>().roll = roll;
    h.bb().get<InertialData>().pitch = pitch;
    h.bb().get<JointAngles>().headPan = pan;
    h.bb().get<JointAngles>().headTilt = tilt;
    const CameraMatrix& m = h.step(0.0);
    const fovea::Pose3 expected = fovea::SimulatedWorld::cameraPose(robot, fovea::Pose2(), roll, pitch, pan, tilt);
    EXPECT_TRUE(m.valid);
    EXPECT_LT((m.cameraInRobot.rotation - expected.rotation).norm(), 1e-12);
    EXPECT_LT((m.cameraInRobot.translation - expected.translation).norm(), 1e-12);
  }
  // Upright and looking straight: the camera is neck height + offset above the ground.
  h.bb().get<InertialData>() = InertialData{};
  h.bb().get<JointAngles>() = JointAngles{};
  EXPECT_NEAR(h.step(0.0).cameraInRobot.translation.z(), 0.55, 1e-12);
  EXPECT_NEAR(h.step(0.0).cameraInRobot.translation.x(), 0.03, 1e-12);
}

TEST(CameraMatrixProvider, WalkingSigmasFollowTheOdometry) {
  Harness h;
  const CameraMatrix& standing = h.step(0.0);
  EXPECT_FALSE(standing.walking);
  EXPECT_DOUBLE_EQ(standing.sigmaTilt, 0.02);
  EXPECT_DOUBLE_EQ(standing.sigmaPan, 0.04);
  h.bb().get<OdometryData>().pose = fovea::Pose2(0.005, 0.0, 0.0);  // 0.15 m/s over 33 ms
  const CameraMatrix& walking = h.step(0.033);
  EXPECT_TRUE(walking.walking);
  EXPECT_DOUBLE_EQ(walking.sigmaTilt, 0.04);
  // The sway outlasts the last step by walkingHoldTime (0.5 s).
  EXPECT_TRUE(h.step(0.4).walking);
  EXPECT_FALSE(h.step(0.6).walking);
  EXPECT_DOUBLE_EQ(h.step(0.7).sigmaTilt, 0.02);
  // Turning on the spot is walking too.
  h.bb().get<OdometryData>().pose.theta = 0.02;
  EXPECT_TRUE(h.step(0.733).walking);
}

TEST(CameraMatrixProvider, InvalidForNaNAndFallenRobots) {
  Harness h;
  h.bb().get<JointAngles>().headTilt = std::nan("");
  EXPECT_FALSE(h.step(0.0).valid);
  EXPECT_TRUE(h.step(0.0).cameraInRobot.translation.allFinite());
  h.bb().get<JointAngles>().headTilt = 0.3;
  EXPECT_TRUE(h.step(0.0).valid);
  h.bb().get<InertialData>().pitch = 1.4;  // lying on the front
  EXPECT_FALSE(h.step(0.0).valid);
  h.bb().get<InertialData>().pitch = 0.0;
  h.bb().get<OdometryData>().pose.x = std::nan("");
  const CameraMatrix& m = h.step(0.1);
  EXPECT_TRUE(m.valid);
  EXPECT_FALSE(m.walking);
}

}  // namespace
