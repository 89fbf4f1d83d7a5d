#pragma once

#include <cstdint>
#include <vector>

#include "EntropyMapProviderParameters.h"
#include "fovea/math/Grid.h"
#include "fovea/math/PolygonFill.h"
#include "fovea/math/Pose2.h"
#include "representations/behavior/EntropyMap.h"
#include "representations/behavior/Path.h"
#include "representations/modeling/RobotPose.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/platform/CameraInfo.h"

/// The way ahead: the cells along the next pathLength metres of the planned Path, within
/// pathCorridor of it, are what the robot walks into next. Such a cell not inside the camera's
/// ground footprint for t seconds gains pathGain * min(1, t / pathWindow) bits. The gain follows
/// when the cell was last in view, not its occupancy, so a cell that stays uncertain while watched
/// (a moving robot) does not hold the gaze. Cells within the robot's own radius are under it and
/// gain nothing. Footprints are recorded for the cells within pathLength + pathCorridor of the
/// robot only, so the cost does not grow with the map; without a valid Path there is no gain.
class PathFront {
 public:
  /// Adds this cycle's gain to out.entropy (at out.time). The path, camera matrix and camera
  /// info are optional inputs: null when nothing provides them.
  void add(EntropyMap& out, const RobotPose& pose, double robotRadius, const Path* path, const CameraMatrix* matrix,
           const CameraInfo* info, const EntropyMapProviderParameters& params);

 private:
  /// Marks the cells of [low, high] whose centres lie inside this cycle's camera footprint
  /// (CameraMatrix, clipped at `reach` from the camera).
  void recordFootprint(const fovea::Pose2& robot, const fovea::CellIndex& low, const fovea::CellIndex& high, float now,
                       double reach, const CameraMatrix& matrix, const CameraInfo& info);

  std::vector<float> lastInView_;      // s, per map cell: when its centre was last inside the camera footprint
  std::vector<std::uint32_t> marked_;  // per map cell: the last call that added its gain (no cell twice)
  std::uint32_t call_ = 0;
  fovea::GridGeometry lastGeometry_;
  std::vector<fovea::CellSpan> spans_;
};
