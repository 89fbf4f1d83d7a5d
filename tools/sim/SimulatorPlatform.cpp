#include "SimulatorPlatform.h"

#include <string>

#include "representations/platform/CameraImage.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/GroundTruth.h"
#include "representations/platform/HeadJointRequest.h"
#include "representations/platform/InertialData.h"
#include "representations/platform/JointAngles.h"
#include "representations/platform/OdometryData.h"
#include "representations/platform/RobotDescription.h"
#include "representations/platform/WalkRequest.h"

namespace fovea {

namespace {
template <class T>
Dependency dependency() {
  return {std::string(RepresentationTraits<T>::name), &typeOps<T>()};
}
}  // namespace

PlatformSpec simulatorPlatformSpec() {
  PlatformSpec spec;
  spec.provides = {dependency<FrameInfo>(),       dependency<CameraImage>(),  dependency<CameraInfo>(),
                   dependency<JointAngles>(),     dependency<InertialData>(), dependency<OdometryData>(),
                   dependency<FieldDimensions>(), dependency<RobotDescription>(), dependency<GroundTruth>()};
  spec.reads = {dependency<HeadJointRequest>(), dependency<WalkRequest>()};
  spec.restrictedTo["GroundTruth"] = "evaluation";
  return spec;
}

}  // namespace fovea
