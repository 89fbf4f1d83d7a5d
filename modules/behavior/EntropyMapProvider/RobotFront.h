#pragma once

#include <vector>

#include "EntropyMapProviderParameters.h"
#include "fovea/math/Grid.h"
#include "fovea/math/PolygonFill.h"
#include "fovea/math/Pose2.h"
#include "representations/behavior/EntropyMap.h"
#include "representations/modeling/RobotPose.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/platform/CameraInfo.h"
#include "representations/platform/WalkRequest.h"

/// The robot's front (the cells it walks into next, what path planning needs first): a front
/// cell not inside the camera's ground footprint for t seconds gains
/// frontGain * min(1, t / frontWindow) bits. The gain depends on when the cell was last in
/// view, not on its occupancy, so a cell that stays uncertain while watched (a moving robot)
/// does not hold the gaze. Footprints are recorded for the cells within frontMaxDistance +
/// frontMargin of the robot only, so the cost does not grow with the map.
class RobotFront {
 public:
  /// Adds this cycle's front gain to out.entropy (at out.time). The camera and the walk are
  /// optional inputs: null when nothing provides them (no footprint, no turn lookahead).
  void add(EntropyMap& out, const RobotPose& pose, const WalkRequest* walk, const CameraMatrix* matrix,
           const CameraInfo* info, const EntropyMapProviderParameters& params);

 private:
  /// Marks the cells of [low, high] whose centres lie inside this cycle's camera footprint
  /// (CameraMatrix, clipped at frontMaxDistance + frontMargin).
  void recordFootprint(const fovea::Pose2& robot, const fovea::CellIndex& low, const fovea::CellIndex& high, float now,
                       const CameraMatrix& matrix, const CameraInfo& info, const EntropyMapProviderParameters& params);

  std::vector<float>
      lastInView_;  // s, per map cell: when its centre was last inside the camera footprint (front cells only)
  fovea::GridGeometry lastGeometry_;
  std::vector<fovea::CellSpan> spans_;
};
