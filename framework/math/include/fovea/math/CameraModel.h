#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "fovea/math/Pose3.h"

namespace fovea {

/// The horizon in the image: the pixels whose viewing ray is parallel to the ground,
/// a * u + b * v + c = 0. Below the horizon (rays that reach the ground) the value is negative.
struct HorizonLine {
  double a = 0.0;
  double b = 0.0;
  double c = 0.0;

  /// Image row of the horizon at column u, px; empty if the horizon is vertical in the image.
  std::optional<double> rowAt(double u) const;
  /// True if the ray through (u, v) points downwards and so can hit the ground.
  bool belowHorizon(double u, double v) const { return a * u + b * v + c < 0.0; }
};

/// Radial and lateral standard deviations of a ground point, m.
struct GroundSigma {
  double radial = 0.0;
  double lateral = 0.0;
};

/// A pinhole camera without distortion. Camera frame: x along the optical axis, y left, z up
/// (the robot convention, so that a camera pose with identity rotation looks along the robot's
/// x axis). Image coordinates are continuous: u to the right, v down, the pixel in column i and
/// row j covers [i, i+1) x [j, j+1) and has its centre at (i + 0.5, j + 0.5).
class CameraModel {
 public:
  CameraModel() : CameraModel(640, 480, 1.3962634015954636) {}
  /// Square pixels, principal point in the image centre; focal length from the horizontal
  /// field of view, rad, across the full image width.
  CameraModel(int width, int height, double horizontalFov);

  int width() const { return width_; }
  int height() const { return height_; }
  double focalLength() const { return f_; }  ///< px
  double cx() const { return cx_; }          ///< px
  double cy() const { return cy_; }          ///< px
  double horizontalFov() const { return horizontalFov_; }  ///< rad
  double verticalFov() const { return verticalFov_; }      ///< rad

  /// Viewing ray through an image point in the camera frame, (1, (cx-u)/f, (cy-v)/f): not unit.
  Eigen::Vector3d pixelToRay(const Eigen::Vector2d& pixel) const;
  /// Image point of a direction or point in the camera frame; empty if it lies behind the camera.
  std::optional<Eigen::Vector2d> rayToPixel(const Eigen::Vector3d& inCamera) const;
  /// Image point of a point in the world, given the camera pose in the world.
  std::optional<Eigen::Vector2d> project(const Pose3& cameraInWorld, const Eigen::Vector3d& point) const;
  bool inImage(const Eigen::Vector2d& pixel) const;

  /// Where the ray through an image point meets the ground plane z = 0, m, in the frame the
  /// camera pose is given in; empty at or above the horizon.
  std::optional<Eigen::Vector2d> groundPoint(const Pose3& cameraInWorld, const Eigen::Vector2d& pixel) const;
  HorizonLine horizon(const Pose3& cameraInWorld) const;

  /// The part of the ground the image shows, as a polygon in the frame the camera pose is given
  /// in, m (counter-clockwise seen from above when the camera is upright). Where the view reaches
  /// beyond maxDistance from the camera's foot point or above the horizon, the image border's
  /// ground point is replaced by the point at maxDistance along the same bearing, so the polygon
  /// is the footprint clipped to a disc. Empty if the camera sees no ground.
  std::vector<Eigen::Vector2d> fieldOfViewPolygon(const Pose3& cameraInWorld, double maxDistance,
                                                  int samplesPerEdge = 16) const;

  /// Ground-point uncertainty from angular uncertainty (REFERENCE: radial
  /// h / tan(atan(h/d) - sigmaTilt) - d, lateral tan(sigmaPan) * d) for a camera at height h, m,
  /// and a point at ground distance d, m. The radial sigma is infinite when the tilt error could
  /// lift the ray to the horizon.
  static GroundSigma groundSigma(double cameraHeight, double distance, double sigmaTilt, double sigmaPan);

 private:
  int width_;
  int height_;
  double horizontalFov_;
  double verticalFov_;
  double f_;
  double cx_;
  double cy_;
};

}  // namespace fovea
