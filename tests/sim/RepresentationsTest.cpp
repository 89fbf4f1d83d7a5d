#include <sstream>

#include <gtest/gtest.h>

#include "SimTestScene.h"
#include "fovea/Blackboard.h"
#include "representations/platform/CameraImage.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/InertialData.h"
#include "representations/platform/JointAngles.h"
#include "representations/platform/OdometryData.h"

namespace {

/// Binary round trip through the type operations the framework logs with, compared as JSON.
template <class T>
void expectRoundTrip(const T& value) {
  const auto& ops = fovea::typeOps<T>();
  std::stringstream binary;
  ops.saveBinary(&value, binary);
  T loaded;
  ops.loadBinary(&loaded, binary);
  std::stringstream a, b;
  ops.saveJson(&value, a);
  ops.saveJson(&loaded, b);
  EXPECT_EQ(a.str(), b.str()) << ops.name;
  EXPECT_NE(a.str().find(std::string(ops.name)), std::string::npos);
}

}  // namespace

TEST(PlatformRepresentations, RoundTripThroughBinaryLogs) {
  auto world = fovea::SimulatedWorld::fromFiles("configs/scenarios/fig2.yaml", 5);
  fovea::Blackboard bb;
  WalkRequest walk;
  walk.mode = WalkRequest::Mode::target;
  walk.target = fovea::Pose2(0.5, 0.1, 0.2);
  HeadJointRequest head;
  head.pan = 0.4;
  world->applyRequests(0, head, walk);
  for (int i = 0; i < 10; ++i) world->step(0.033);
  world->fillInputs(0, bb);
  expectRoundTrip(bb.get<FrameInfo>());
  expectRoundTrip(bb.get<CameraImage>());
  expectRoundTrip(bb.get<CameraInfo>());
  expectRoundTrip(bb.get<JointAngles>());
  expectRoundTrip(bb.get<InertialData>());
  expectRoundTrip(bb.get<OdometryData>());
  expectRoundTrip(bb.get<FieldDimensions>());
  expectRoundTrip(bb.get<RobotDescription>());
  expectRoundTrip(bb.get<GroundTruth>());
  expectRoundTrip(head);
  expectRoundTrip(walk);
  EXPECT_GT(bb.get<OdometryData>().pose.x, 0.0);  // the target made it walk
}

TEST(PlatformRepresentations, CorruptWalkModeMeansStand) {
  WalkRequest walk;
  walk.mode = WalkRequest::Mode::velocity;
  std::stringstream binary;
  fovea::typeOps<WalkRequest>().saveBinary(&walk, binary);
  std::string bytes = binary.str();
  bytes[0] = 7;  // the mode byte comes first
  std::stringstream corrupt(bytes);
  WalkRequest loaded;
  fovea::typeOps<WalkRequest>().loadBinary(&loaded, corrupt);
  EXPECT_EQ(loaded.mode, WalkRequest::Mode::stand);
}
