#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <random>
#include <vector>

#include "Lighting.h"
#include "fovea/math/CameraModel.h"
#include "fovea/math/Pose3.h"
#include "representations/platform/FieldDimensions.h"

namespace fovea {

/// A vertical cylinder standing between zMin and zMax (robots, posts, pole bands, obstacles).
struct RenderCylinder {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< m, field frame
  double radius = 0.1;                               ///< m
  double zMin = 0.0;                                 ///< m
  double zMax = 0.6;                                 ///< m
  FieldColour colour;
};

struct RenderSphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< m, field frame
  double radius = 0.05;                              ///< m
  FieldColour colour;
};

/// An axis-aligned box (crossbars).
struct RenderBox {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  ///< m, field frame
  Eigen::Vector3d max = Eigen::Vector3d::Zero();  ///< m
  FieldColour colour;
};

struct RenderScene {
  std::vector<RenderCylinder> cylinders;
  std::vector<RenderSphere> spheres;
  std::vector<RenderBox> boxes;
  double time = 0.0;  ///< s, the exposure's time: the light drifts with it
};

struct RenderSettings {
  double pixelNoise = 0.0;          ///< standard deviation per channel, intensity levels (0-255)
  double exposureTime = 0.0;        ///< s; the head's angular velocity times this smears the image
  double textureResolution = 0.01;  ///< m per texel of the precomputed carpet (lines, circle, marks)
  /// Light, shadows and the hall (a field or scenario file's `lighting:`); absent: flat light.
  std::optional<Lighting> lighting;
  double whiteBalance = 0.0;  ///< K the camera's white balance is set for; 0: for the scene's light
};

/// Ray casts camera images of a field: every pixel's ray (through the pixel centre) against the
/// ground plane and the scene's cylinders, spheres and boxes; the nearest hit gives the colour.
/// The carpet's markings are precomputed into a texture once, so the ground costs one lookup per
/// pixel; objects are tested only inside their projected bounding box. Without `lighting` colours
/// are flat (no shading), so that colour classes stay what the field file says. With it, every
/// pixel's palette colour is scaled by the light reaching its surface (a gradient towards the
/// windows, sunlit patches, cast shadows, the sides of round objects facing away from the light),
/// by the camera's colour cast and by vignetting; rays that leave the carpet's surroundings meet
/// the hall's walls (with doors and windows) or its ceiling, and people, furniture and white
/// objects stand between the carpet and the walls. All of it follows from the lighting's seed and
/// the scene's time, so the same seed gives the same pixels.
class Renderer {
 public:
  /// Draws the pixel noise pattern from rng, so a seeded world renders the same images.
  Renderer(const FieldDimensions& field, const CameraModel& camera, const RenderSettings& settings,
           std::mt19937_64& rng);

  const CameraModel& camera() const { return camera_; }
  const RenderSettings& settings() const { return settings_; }
  /// Goals, landmark poles and the field file's obstacles.
  const RenderScene& staticScene() const { return static_; }

  /// The image without noise or blur; `image` becomes CV_8UC3 BGR at the camera's resolution.
  void renderClean(const Pose3& cameraInWorld, const RenderScene& dynamicScene, cv::Mat& image) const;
  /// As renderClean, then motion blur from the head's angular velocity (pan, tilt; rad/s) and
  /// pixel noise (offsets into the noise pattern drawn from rng).
  void render(const Pose3& cameraInWorld, const RenderScene& dynamicScene, const Eigen::Vector2d& headAngularVelocity,
              cv::Mat& image, std::mt19937_64& rng) const;

  /// As render, with a rolling shutter: row v is exposed from rowPoses[v] (one pose per row).
  void renderRolling(const std::vector<Pose3>& rowPoses, const RenderScene& dynamicScene,
                     const Eigen::Vector2d& headAngularVelocity, cv::Mat& image, std::mt19937_64& rng) const;

  /// The carpet's colour at a field point, as the texture holds it (for tests and tools).
  FieldColour groundColour(const Eigen::Vector2d& point) const;

 private:
  enum Ground : std::uint8_t { kCarpet = 0, kLine = 1, kFloor = 2 };
  struct FrameLight;
  /// Ray casts rows [firstRow, endRow) of `image` (already allocated) from one camera pose; lit
  /// by `light` unless it is null (flat light).
  void renderRows(const Pose3& cameraInWorld, const RenderScene& dynamicScene, cv::Mat& image, int firstRow, int endRow,
                  const FrameLight* light) const;
  /// The light of the frame at the scene's time: illumination map, shadow outlines.
  FrameLight frameLight(const RenderScene& dynamicScene) const;
  void addHallClutter(const FieldDimensions& field);
  /// Motion blur and pixel noise on a clean image.
  void finish(const Eigen::Vector2d& headAngularVelocity, cv::Mat& image, std::mt19937_64& rng) const;
  void buildTexture(const FieldDimensions& field);
  void addStaticScene(const FieldDimensions& field);
  std::uint8_t groundClass(const Eigen::Vector2d& point) const;

  CameraModel camera_;
  RenderSettings settings_;
  RenderScene static_;
  FieldColour background_;
  FieldColour groundPalette_[3];
  std::vector<std::uint8_t> texture_;
  int textureCols_ = 0;
  int textureRows_ = 0;
  double textureOriginX_ = 0.0;                         ///< m, field x of the texture's first column edge
  double textureOriginY_ = 0.0;                         ///< m
  Eigen::Vector2d hallHalf_ = Eigen::Vector2d::Zero();  ///< m, the walls' half extents (x, y)
  Eigen::Vector3f cast_ = Eigen::Vector3f::Ones();      ///< b, g, r gains of the camera's colour cast
  std::vector<std::int8_t> noise_;  ///< per channel, several rows long, indexed from a random offset per row
};

}  // namespace fovea
