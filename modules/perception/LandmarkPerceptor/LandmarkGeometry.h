#pragma once

// Geometry of the landmark perceptor: from an image detection to a position on the ground.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "fovea/math/CameraModel.h"
#include "fovea/math/Gaussian2.h"
#include "fovea/math/GroundProjection.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/perception/LandmarkPercept.h"
#include "representations/platform/FieldDimensions.h"

// du/dv of the image of the vertical world line through pixel (u, v): the ray's point moved
// along the robot's z axis, differentiated through the projection.
inline double verticalSlope(const fovea::CameraModel& camera, const fovea::Pose3& pose, double u, double v) {
  const Eigen::Vector3d ray = camera.pixelToRay({u, v});
  const Eigen::Vector3d up = pose.rotation.transpose() * Eigen::Vector3d::UnitZ();
  const double dv = up.z() - ray.z() * up.x();
  return std::abs(dv) > 1e-9 ? (up.y() - ray.y() * up.x()) / dv : 0.0;
}

/// Where a landmark of the given diameter stands whose lowest point seen is pixel (u, footV) and
/// which is widthPx wide there: from the foot on the ground if it is visible, else from the width.
/// False if neither gives a finite position.
inline bool observeLandmark(const fovea::CameraModel& camera, const CameraMatrix& matrix, double u, double footV,
                            double widthPx, double diameter, bool footVisible, LandmarkObservation& obs) {
  const fovea::Pose3& pose = matrix.cameraInRobot;
  const Eigen::Vector3d ray = pose.rotation * camera.pixelToRay({u, footV});
  if (ray.head<2>().norm() < 1e-9) return false;
  const Eigen::Vector2d camFoot = pose.translation.head<2>();
  Eigen::Vector2d axis;
  Eigen::Matrix2d covariance;
  const auto ground = footVisible ? fovea::imageToGround(camera, pose, {u, footV}) : std::nullopt;
  if (ground) {
    // The foot point seen is the front of the cylinder; its axis lies a radius further.
    const Eigen::Vector2d dir = (*ground - camFoot).normalized();
    axis = *ground + 0.5 * diameter * dir;
    covariance = fovea::groundPointCovariance(pose, axis, matrix.sigmaTilt, matrix.sigmaPan);
  } else {
    if (widthPx < 2.0) return false;
    const double range = camera.focalLength() * diameter / widthPx;
    const Eigen::Vector2d dir = ray.head<2>().normalized();
    axis = camFoot + range * dir;
    // One pixel of width error is range / width of range error.
    const double radial = std::max(range / widthPx, 0.05 * range);
    const double bearing = std::atan2(dir.y(), dir.x());
    covariance = fovea::Gaussian2::covarianceFromAxes(bearing, radial, std::tan(matrix.sigmaPan) * range);
  }
  if (!axis.allFinite() || !covariance.allFinite()) return false;
  obs.position = axis;
  obs.bearing = std::atan2(axis.y(), axis.x());
  obs.distance = axis.norm();
  obs.covariance = covariance;
  obs.footVisible = ground.has_value();
  obs.imageFoot = {u, footV};
  obs.imageWidth = widthPx;
  return true;
}

// Two posts of one colour as far apart as a goal's posts are that goal's: seen from the field,
// the left one in the image is the left post. Image order cannot be mistaken, where the
// crossbar test can be (a bar seen edge-on, clipped at the image top), so it takes precedence.
inline void assignSidesByPairs(const FieldDimensions& field, std::vector<GoalPostPercept>& posts) {
  for (std::size_t i = 0; i < posts.size(); ++i) {
    for (std::size_t j = i + 1; j < posts.size(); ++j) {
      auto& a = posts[i];
      auto& b = posts[j];
      if (a.colour != b.colour) continue;
      const double apart = (a.observation.position - b.observation.position).norm();
      const bool pair = std::any_of(field.goals.begin(), field.goals.end(), [&](const FieldGoal& g) {
        return g.colour == a.colour &&
               std::abs(apart - (g.leftPost - g.rightPost).norm()) <= 0.35 * (g.leftPost - g.rightPost).norm();
      });
      if (!pair) continue;
      const bool aLeft = a.observation.imageFoot.x() < b.observation.imageFoot.x();
      a.side = aLeft ? GoalPostPercept::Side::left : GoalPostPercept::Side::right;
      b.side = aLeft ? GoalPostPercept::Side::right : GoalPostPercept::Side::left;
    }
  }
}

/// m, diameter of the field's landmark poles.
inline double poleDiameter(const FieldDimensions& field) {
  return field.poles.empty() ? 0.2 : field.poles.front().diameter;
}
/// m, post diameter of the goal of that colour (else the first goal's).
inline double postDiameter(const FieldDimensions& field, const std::string& colour) {
  for (const auto& g : field.goals)
    if (g.colour == colour) return g.postDiameter;
  return field.goals.empty() ? 0.1 : field.goals.front().postDiameter;
}
