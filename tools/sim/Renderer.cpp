#include "Renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace fovea {

namespace {

// Nearest distance along the ray at which objects can be seen, m: closer geometry (the camera's
// own housing) would fill the image.
constexpr double kNearPlane = 0.01;

struct Bgr {
  std::uint8_t b, g, r;
};
Bgr bgr(const FieldColour& c) { return {c.b, c.g, c.r}; }

double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

/// One object of the frame, in the form the inner loop wants, with its image-space bounds.
struct Primitive {
  enum Kind : std::uint8_t { kCylinder, kSphere, kBox } kind;
  Bgr colour;
  int u0, u1, v0, v1;  // inclusive pixel bounds
  // Cylinder: (px, py) camera minus axis, c = px^2 + py^2 - r^2, r^2, zMin, zMax.
  // Sphere: oc = camera minus centre, c = |oc|^2 - r^2.
  // Box: min and max corners minus the camera position.
  double a0, a1, a2, a3, a4, a5, a6;
  float light;  // illumination at the object's place (lit frames)
};

/// A cast shadow on the ground: a capsule (the segment a-b widened by radius), field frame.
struct Shadow {
  Eigen::Vector2d a, b;
  double radius;
  int u0, u1, v0, v1;  // inclusive pixel bounds, per camera pose
};

/// Pixel bounds of the world-space axis-aligned box [lo, hi] in the image, clipped at the near
/// plane; false if the box cannot be seen.
bool imageBounds(const CameraModel& cam, const Pose3& camera, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                 Primitive& p) {
  const Eigen::Matrix3d rt = camera.rotation.transpose();
  Eigen::Vector3d corners[8];
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d w((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
    corners[i] = rt * (w - camera.translation);
  }
  double umin = std::numeric_limits<double>::infinity(), umax = -umin, vmin = umin, vmax = -umin;
  bool any = false;
  auto add = [&](const Eigen::Vector3d& c) {
    const double u = cam.cx() - cam.focalLength() * c.y() / c.x();
    const double v = cam.cy() - cam.focalLength() * c.z() / c.x();
    umin = std::min(umin, u);
    umax = std::max(umax, u);
    vmin = std::min(vmin, v);
    vmax = std::max(vmax, v);
    any = true;
  };
  for (int i = 0; i < 8; ++i) {
    if (corners[i].x() >= kNearPlane) add(corners[i]);
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (i & bit) continue;
      const Eigen::Vector3d& a = corners[i];
      const Eigen::Vector3d& b = corners[i | bit];
      if ((a.x() < kNearPlane) != (b.x() < kNearPlane)) add(a + (b - a) * ((kNearPlane - a.x()) / (b.x() - a.x())));
    }
  }
  if (!any) return false;
  const double big = 1e6;  // keeps the casts below defined for points just past the near plane
  p.u0 = static_cast<int>(std::floor(std::clamp(umin, -big, big))) - 1;
  p.u1 = static_cast<int>(std::ceil(std::clamp(umax, -big, big))) + 1;
  p.v0 = static_cast<int>(std::floor(std::clamp(vmin, -big, big))) - 1;
  p.v1 = static_cast<int>(std::ceil(std::clamp(vmax, -big, big))) + 1;
  p.u0 = std::max(p.u0, 0);
  p.v0 = std::max(p.v0, 0);
  p.u1 = std::min(p.u1, cam.width() - 1);
  p.v1 = std::min(p.v1, cam.height() - 1);
  return p.u0 <= p.u1 && p.v0 <= p.v1;
}

void collect(const CameraModel& cam, const Pose3& camera, const RenderScene& scene, std::vector<Primitive>& out) {
  const Eigen::Vector3d& o = camera.translation;
  for (const auto& c : scene.cylinders) {
    Primitive p{};
    p.kind = Primitive::kCylinder;
    p.colour = bgr(c.colour);
    const double px = o.x() - c.centre.x();
    const double py = o.y() - c.centre.y();
    const double r2 = c.radius * c.radius;
    // A camera inside a cylinder's footprint (its own body) sees nothing of it.
    if (px * px + py * py <= r2) continue;
    if (!imageBounds(cam, camera, {c.centre.x() - c.radius, c.centre.y() - c.radius, c.zMin},
                     {c.centre.x() + c.radius, c.centre.y() + c.radius, c.zMax}, p)) {
      continue;
    }
    p.a0 = px;
    p.a1 = py;
    p.a2 = px * px + py * py - r2;
    p.a3 = r2;
    p.a4 = c.zMin;
    p.a5 = c.zMax;
    out.push_back(p);
  }
  for (const auto& s : scene.spheres) {
    Primitive p{};
    p.kind = Primitive::kSphere;
    p.colour = bgr(s.colour);
    const Eigen::Vector3d oc = o - s.centre;
    if (oc.squaredNorm() <= s.radius * s.radius) continue;
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(s.radius);
    if (!imageBounds(cam, camera, s.centre - r, s.centre + r, p)) continue;
    p.a0 = oc.x();
    p.a1 = oc.y();
    p.a2 = oc.z();
    p.a3 = oc.squaredNorm() - s.radius * s.radius;
    out.push_back(p);
  }
  for (const auto& b : scene.boxes) {
    Primitive p{};
    p.kind = Primitive::kBox;
    p.colour = bgr(b.colour);
    if (!imageBounds(cam, camera, b.min, b.max, p)) continue;
    const Eigen::Vector3d lo = b.min - o;
    const Eigen::Vector3d hi = b.max - o;
    p.a0 = lo.x();
    p.a1 = lo.y();
    p.a2 = lo.z();
    p.a3 = hi.x();
    p.a4 = hi.y();
    p.a5 = hi.z();
    out.push_back(p);
  }
}

/// Ray parameter of the first hit with t in (0, tMax), or tMax if none. d is the ray direction
/// (not unit), oz the camera height.
inline double intersect(const Primitive& p, double dx, double dy, double dz, double oz, double tMax) {
  switch (p.kind) {
    case Primitive::kCylinder: {
      const double a = dx * dx + dy * dy;
      if (a <= 0.0) return tMax;
      const double b = p.a0 * dx + p.a1 * dy;
      if (b >= 0.0) return tMax;  // moving away from the axis: the camera is outside, so no hit
      const double disc = b * b - a * p.a2;
      if (disc < 0.0) return tMax;
      const double t = (-b - std::sqrt(disc)) / a;
      const double z = oz + t * dz;
      if (z >= p.a4 && z <= p.a5) return t < tMax ? t : tMax;
      if (z > p.a5 && oz > p.a5 && dz < 0.0) {
        // Over the top edge: the ray may still come down through the top face.
        const double tc = (p.a5 - oz) / dz;
        const double x = p.a0 + tc * dx;
        const double y = p.a1 + tc * dy;
        if (x * x + y * y <= p.a3 && tc < tMax) return tc;
      }
      return tMax;
    }
    case Primitive::kSphere: {
      const double a = dx * dx + dy * dy + dz * dz;
      const double b = p.a0 * dx + p.a1 * dy + p.a2 * dz;
      if (b >= 0.0) return tMax;
      const double disc = b * b - a * p.a3;
      if (disc < 0.0) return tMax;
      const double t = (-b - std::sqrt(disc)) / a;
      return t > 0.0 && t < tMax ? t : tMax;
    }
    case Primitive::kBox: {
      double tNear = 0.0;
      double tFar = tMax;
      const double lo[3] = {p.a0, p.a1, p.a2};
      const double hi[3] = {p.a3, p.a4, p.a5};
      const double d[3] = {dx, dy, dz};
      for (int k = 0; k < 3; ++k) {
        if (d[k] == 0.0) {
          if (lo[k] > 0.0 || hi[k] < 0.0) return tMax;
          continue;
        }
        double t0 = lo[k] / d[k];
        double t1 = hi[k] / d[k];
        if (t0 > t1) std::swap(t0, t1);
        tNear = std::max(tNear, t0);
        tFar = std::min(tFar, t1);
        if (tNear > tFar) return tMax;
      }
      return tNear > 0.0 && tNear < tMax ? tNear : tMax;
    }
  }
  return tMax;
}

/// Illumination over the hall's floor on a coarse grid, read bilinearly: smooth by construction.
struct LightMap {
  std::vector<float> values;
  int cols = 0, rows = 0;
  double x0 = 0.0, y0 = 0.0, invRes = 1.0;

  float at(double x, double y) const {
    const double fx = std::clamp((x - x0) * invRes, 0.0, cols - 1.001);
    const double fy = std::clamp((y - y0) * invRes, 0.0, rows - 1.001);
    const int ix = static_cast<int>(fx);
    const int iy = static_cast<int>(fy);
    const float wx = static_cast<float>(fx - ix);
    const float wy = static_cast<float>(fy - iy);
    const float* p = values.data() + static_cast<std::size_t>(iy) * cols + ix;
    return (p[0] * (1 - wx) + p[1] * wx) * (1 - wy) + (p[cols] * (1 - wx) + p[cols + 1] * wx) * wy;
  }
};

// Grid step of the light map, m: the light changes over metres, so 0.1 m loses nothing.
constexpr double kLightMapResolution = 0.1;
// Width of a shadow's soft edge, m (a window is not a point source).
constexpr double kPenumbra = 0.02;

/// Outward unit normal of a hall wall and the point where an opening's centre lies in it.
Eigen::Vector2d wallNormal(HallWall w) {
  switch (w) {
    case HallWall::own:
      return {-1.0, 0.0};
    case HallWall::opponent:
      return {1.0, 0.0};
    case HallWall::left:
      return {0.0, 1.0};
    case HallWall::right:
      return {0.0, -1.0};
  }
  return {1.0, 0.0};
}

Eigen::Vector2d wallPoint(HallWall w, double position, const Eigen::Vector2d& half) {
  switch (w) {
    case HallWall::own:
      return {-half.x(), position};
    case HallWall::opponent:
      return {half.x(), position};
    case HallWall::left:
      return {position, half.y()};
    case HallWall::right:
      return {position, -half.y()};
  }
  return {0.0, 0.0};
}

void addShadow(std::vector<Shadow>& out, const Eigen::Vector2d& base, double z0, double z1, double radius,
               const Eigen::Vector2d& away, double invTan) {
  out.push_back({base + away * (z0 * invTan), base + away * (z1 * invTan), radius, 0, -1, 0, -1});
}

bool shadowBounds(const CameraModel& cam, const Pose3& camera, Shadow& s) {
  Primitive p{};
  const Eigen::Vector2d lo = s.a.cwiseMin(s.b) - Eigen::Vector2d::Constant(s.radius + kPenumbra);
  const Eigen::Vector2d hi = s.a.cwiseMax(s.b) + Eigen::Vector2d::Constant(s.radius + kPenumbra);
  if (!imageBounds(cam, camera, {lo.x(), lo.y(), 0.0}, {hi.x(), hi.y(), 0.0}, p)) return false;
  s.u0 = p.u0;
  s.u1 = p.u1;
  s.v0 = p.v0;
  s.v1 = p.v1;
  return true;
}

}  // namespace

struct Renderer::FrameLight {
  const Lighting* lighting = nullptr;
  Eigen::Vector2d toLight = Eigen::Vector2d::UnitX();  ///< unit, horizontal direction to the light
  Eigen::Vector3d toLight3 = Eigen::Vector3d::UnitX();
  float level = 1.0f;  ///< brightness now (clouds)
  LightMap map;
  std::vector<Shadow> shadows;
};

Renderer::FrameLight Renderer::frameLight(const RenderScene& dynamicScene) const {
  const Lighting& l = *settings_.lighting;
  FrameLight f;
  f.lighting = &l;
  const double azimuth = l.azimuth + l.drift * dynamicScene.time;
  f.toLight = {std::cos(azimuth), std::sin(azimuth)};
  f.toLight3 = {std::cos(l.elevation) * f.toLight.x(), std::cos(l.elevation) * f.toLight.y(), std::sin(l.elevation)};
  // The cloud phase is fixed by the seed, so that runs with the same lighting see the same sky.
  const double phase = static_cast<double>(l.seed % 1000) * 0.001 * 2.0 * M_PI;
  f.level = static_cast<float>(l.brightness *
                               (1.0 + l.clouds * std::sin(2.0 * M_PI * dynamicScene.time / l.cloudPeriod + phase)));

  LightMap& m = f.map;
  m.invRes = 1.0 / kLightMapResolution;
  m.x0 = -hallHalf_.x();
  m.y0 = -hallHalf_.y();
  m.cols = static_cast<int>(std::ceil(2.0 * hallHalf_.x() * m.invRes)) + 2;
  m.rows = static_cast<int>(std::ceil(2.0 * hallHalf_.y() * m.invRes)) + 2;
  m.values.resize(static_cast<std::size_t>(m.cols) * m.rows);
  // Extent of the hall along the light's direction: the gradient is +-gradient/2 at its edges.
  const double extent = hallHalf_.x() * std::abs(f.toLight.x()) + hallHalf_.y() * std::abs(f.toLight.y());
  const double invTan = 1.0 / std::tan(l.elevation);
  struct Patch {
    Eigen::Vector2d centre;
    double inv2s2;
  };
  std::vector<Patch> patches;
  if (l.patchStrength > 0.0) {
    for (const auto& w : l.windows) {
      // Sunlight enters through a window only in the wall on the light's side.
      if (wallNormal(w.wall).dot(f.toLight) <= 0.05) continue;
      const double sigma = 0.5 * w.width;
      patches.push_back({wallPoint(w.wall, w.position, hallHalf_) - f.toLight * (0.5 * (w.bottom + w.top) * invTan),
                         1.0 / (2.0 * sigma * sigma)});
    }
  }
  for (int row = 0; row < m.rows; ++row) {
    for (int col = 0; col < m.cols; ++col) {
      const Eigen::Vector2d p(m.x0 + col * kLightMapResolution, m.y0 + row * kLightMapResolution);
      double light = 1.0 + 0.5 * l.gradient * p.dot(f.toLight) / extent;
      for (const auto& patch : patches)
        light += l.patchStrength * std::exp(-(p - patch.centre).squaredNorm() * patch.inv2s2);
      m.values[static_cast<std::size_t>(row) * m.cols + col] = static_cast<float>(light) * f.level;
    }
  }

  if (l.shadows) {
    const Eigen::Vector2d away = -f.toLight;
    for (const RenderScene* scene : {&static_, &dynamicScene}) {
      for (const auto& c : scene->cylinders) addShadow(f.shadows, c.centre, c.zMin, c.zMax, c.radius, away, invTan);
      for (const auto& s : scene->spheres)
        addShadow(f.shadows, s.centre.head<2>(), s.centre.z(), s.centre.z(), s.radius, away, invTan);
      for (const auto& b : scene->boxes) {
        // A bar's shadow: its long axis at its mid height, as wide as its short side.
        const Eigen::Vector3d size = b.max - b.min;
        const Eigen::Vector2d mid = 0.5 * (b.min + b.max).head<2>();
        const bool alongX = size.x() >= size.y();
        const Eigen::Vector2d half =
            alongX ? Eigen::Vector2d(0.5 * size.x(), 0.0) : Eigen::Vector2d(0.0, 0.5 * size.y());
        const double z = 0.5 * (b.min.z() + b.max.z());
        const Eigen::Vector2d shift = away * (z * invTan);
        const double radius = 0.5 * std::min(size.x(), size.y());
        f.shadows.push_back({mid - half + shift, mid + half + shift, radius, 0, -1, 0, -1});
      }
    }
  }
  return f;
}

void Renderer::addHallClutter(const FieldDimensions& field) {
  const Lighting& l = *settings_.lighting;
  std::mt19937_64 rng(l.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto uniform = [&](double a, double b) { return a + (b - a) * unit(rng); };
  const Eigen::Vector2d carpet(field.carpetHalfLength(), field.carpetHalfWidth());
  // A point on the floor between `near` m beyond the carpet's edge and `wallGap` m before the
  // walls, uniform along the carpet's perimeter; the wall it is nearest faces it.
  auto place = [&](double nearGap, double farGap, double footprint) {
    const double depth = std::max(0.0, l.hallMargin - farGap - nearGap - footprint);
    const double perimeter = 4.0 * (carpet.x() + carpet.y());
    const double s = uniform(0.0, perimeter);
    const double out = nearGap + footprint + uniform(0.0, depth);
    if (s < 2.0 * carpet.x()) {
      const double x = -carpet.x() + s;
      return Eigen::Vector3d(x, (s < carpet.x() ? 1.0 : -1.0) * (carpet.y() + out), 1.0);
    }
    const double y = -carpet.y() + (s - 2.0 * carpet.x());
    return Eigen::Vector3d((s - 2.0 * carpet.x() < carpet.y() ? 1.0 : -1.0) * (carpet.x() + out), y, 0.0);
  };
  const FieldColour trousers[] = {{40, 50, 90}, {25, 25, 25}, {150, 130, 90}, {90, 90, 95}};
  const FieldColour shirts[] = {{240, 240, 240}, {190, 40, 40}, {40, 80, 170},  {60, 140, 70},
                                {230, 200, 40},  {30, 30, 30},  {130, 130, 135}};
  const FieldColour skins[] = {{225, 185, 160}, {170, 120, 90}, {110, 75, 55}};
  auto pick = [&](const auto& list) { return list[static_cast<std::size_t>(uniform(0.0, std::size(list) - 1e-9))]; };
  for (int i = 0; i < l.people; ++i) {
    const double radius = uniform(0.17, 0.24);
    const Eigen::Vector3d p = place(0.3, 0.3, radius);
    const double height = uniform(1.5, 1.9);
    const double hip = 0.47 * height;
    const double shoulder = height - 0.24;
    const Eigen::Vector2d c = p.head<2>();
    static_.cylinders.push_back({c, radius, 0.0, hip, pick(trousers)});
    static_.cylinders.push_back({c, radius, hip, shoulder, pick(shirts)});
    static_.spheres.push_back({{c.x(), c.y(), height - 0.11}, 0.11, pick(skins)});
  }
  const FieldColour furniture[] = {{120, 80, 50}, {95, 95, 100}, {60, 75, 120}, {150, 110, 70}};
  for (int i = 0; i < l.furniture; ++i) {
    const double length = uniform(0.8, 1.8);
    const double depth = uniform(0.4, 0.8);
    const double height = uniform(0.45, 1.8);
    const Eigen::Vector3d p = place(0.5, 0.1, 0.5 * depth);
    // Long side along the carpet's edge it stands by (p.z(): beside a touch line).
    const Eigen::Vector2d half =
        p.z() > 0.5 ? Eigen::Vector2d(0.5 * length, 0.5 * depth) : Eigen::Vector2d(0.5 * depth, 0.5 * length);
    static_.boxes.push_back(
        {{p.x() - half.x(), p.y() - half.y(), 0.0}, {p.x() + half.x(), p.y() + half.y(), height}, pick(furniture)});
  }
  const FieldColour white = field.colour("line");
  for (int i = 0; i < l.whiteObjects; ++i) {
    const Eigen::Vector2d half(uniform(0.08, 0.25), uniform(0.08, 0.25));
    const double height = uniform(0.1, 0.6);
    const Eigen::Vector3d p = place(0.02, 0.1, std::max(half.x(), half.y()) + 0.3 * unit(rng));
    static_.boxes.push_back(
        {{p.x() - half.x(), p.y() - half.y(), 0.0}, {p.x() + half.x(), p.y() + half.y(), height}, white});
  }
}

Renderer::Renderer(const FieldDimensions& field, const CameraModel& camera, const RenderSettings& settings,
                   std::mt19937_64& rng)
    : camera_(camera), settings_(settings) {
  background_ = field.colour("background");
  groundPalette_[kCarpet] = field.colour("carpet");
  groundPalette_[kLine] = field.colour("line");
  groundPalette_[kFloor] = field.colour("floor");
  buildTexture(field);
  addStaticScene(field);
  if (settings_.lighting) {
    const Lighting& l = *settings_.lighting;
    hallHalf_ = {field.carpetHalfLength() + l.hallMargin, field.carpetHalfWidth() + l.hallMargin};
    if (settings_.whiteBalance > 0.0) cast_ = colourCast(l.colourTemperature, settings_.whiteBalance).cast<float>();
    addHallClutter(field);
  }
  if (settings_.pixelNoise > 0.0) {
    std::normal_distribution<double> gauss(0.0, settings_.pixelNoise);
    // Eight rows' worth, so that per-row random offsets give rows that do not repeat visibly.
    noise_.resize(static_cast<std::size_t>(3 * camera_.width() * 9));
    for (auto& n : noise_) n = static_cast<std::int8_t>(std::clamp(std::lround(gauss(rng)), -127L, 127L));
  }
}

void Renderer::buildTexture(const FieldDimensions& field) {
  const double res = settings_.textureResolution;
  textureOriginX_ = -field.carpetHalfLength();
  textureOriginY_ = -field.carpetHalfWidth();
  textureCols_ = static_cast<int>(std::ceil(2.0 * field.carpetHalfLength() / res));
  textureRows_ = static_cast<int>(std::ceil(2.0 * field.carpetHalfWidth() / res));
  texture_.assign(static_cast<std::size_t>(textureCols_) * textureRows_, kCarpet);
  const double halfLine = 0.5 * field.lineWidth;
  const double circleRadius = 0.5 * field.centreCircleDiameter;
  // Each feature paints the texels of its bounding box (one texel of margin) that its test
  // accepts, rather than every texel testing every feature: the same texture, at a cost that
  // follows the lines' area, which keeps building a world quick in unoptimised, sanitised builds.
  auto paint = [&](Eigen::Vector2d low, Eigen::Vector2d high, auto&& isLine) {
    const int col0 = std::max(0, static_cast<int>(std::floor((low.x() - textureOriginX_) / res)) - 1);
    const int col1 = std::min(textureCols_ - 1, static_cast<int>(std::ceil((high.x() - textureOriginX_) / res)) + 1);
    const int row0 = std::max(0, static_cast<int>(std::floor((low.y() - textureOriginY_) / res)) - 1);
    const int row1 = std::min(textureRows_ - 1, static_cast<int>(std::ceil((high.y() - textureOriginY_) / res)) + 1);
    for (int row = row0; row <= row1; ++row) {
      for (int col = col0; col <= col1; ++col) {
        const Eigen::Vector2d p(textureOriginX_ + (col + 0.5) * res, textureOriginY_ + (row + 0.5) * res);
        if (isLine(p)) texture_[static_cast<std::size_t>(row) * textureCols_ + col] = kLine;
      }
    }
  };
  if (circleRadius > 0) {
    const Eigen::Vector2d reach = Eigen::Vector2d::Constant(circleRadius + halfLine);
    paint(-reach, reach, [&](const Eigen::Vector2d& p) { return std::abs(p.norm() - circleRadius) <= halfLine; });
  }
  for (const auto& l : field.lines) {
    const Eigen::Vector2d margin = Eigen::Vector2d::Constant(halfLine);
    paint(l.from.cwiseMin(l.to) - margin, l.from.cwiseMax(l.to) + margin,
          [&](const Eigen::Vector2d& p) { return segmentDistance(p, l.from, l.to) <= halfLine; });
  }
  for (const auto& m : field.marks) {
    const Eigen::Vector2d reach = Eigen::Vector2d::Constant(std::max(0.5 * m.size, halfLine));
    paint(m.position - reach, m.position + reach, [&](const Eigen::Vector2d& p) {
      const double dx = std::abs(p.x() - m.position.x());
      const double dy = std::abs(p.y() - m.position.y());
      return (dx <= 0.5 * m.size && dy <= halfLine) || (dy <= 0.5 * m.size && dx <= halfLine);
    });
  }
}

void Renderer::addStaticScene(const FieldDimensions& field) {
  for (const auto& g : field.goals) {
    const FieldColour c = field.colour(g.colour);
    const double r = 0.5 * g.postDiameter;
    for (const auto& post : {g.leftPost, g.rightPost}) static_.cylinders.push_back({post, r, 0.0, g.crossbarHeight, c});
    const double yLo = std::min(g.leftPost.y(), g.rightPost.y());
    const double yHi = std::max(g.leftPost.y(), g.rightPost.y());
    static_.boxes.push_back(
        {{g.leftPost.x() - r, yLo, g.crossbarHeight - g.postDiameter}, {g.leftPost.x() + r, yHi, g.crossbarHeight}, c});
  }
  for (const auto& pole : field.poles) {
    for (std::size_t i = 0; i < pole.bands.size(); ++i) {
      const double z0 = pole.baseHeight + pole.bandHeight * static_cast<double>(i);
      static_.cylinders.push_back(
          {pole.position, 0.5 * pole.diameter, z0, z0 + pole.bandHeight, field.colour(pole.bands[i])});
    }
    if (pole.baseHeight > 0)
      static_.cylinders.push_back({pole.position, 0.5 * pole.diameter, 0.0, pole.baseHeight, field.colour("line")});
  }
  for (const auto& o : field.obstacles)
    static_.cylinders.push_back({o.position, o.radius, 0.0, o.height, field.colour("robot")});
}

std::uint8_t Renderer::groundClass(const Eigen::Vector2d& point) const {
  const double res = settings_.textureResolution;
  const double fx = (point.x() - textureOriginX_) / res;
  const double fy = (point.y() - textureOriginY_) / res;
  if (!(fx >= 0.0 && fy >= 0.0 && fx < textureCols_ && fy < textureRows_)) return kFloor;
  return texture_[static_cast<std::size_t>(fy) * textureCols_ + static_cast<std::size_t>(fx)];
}

FieldColour Renderer::groundColour(const Eigen::Vector2d& point) const { return groundPalette_[groundClass(point)]; }

void Renderer::renderClean(const Pose3& cameraInWorld, const RenderScene& dynamicScene, cv::Mat& image) const {
  image.create(camera_.height(), camera_.width(), CV_8UC3);
  if (!settings_.lighting) {
    renderRows(cameraInWorld, dynamicScene, image, 0, camera_.height(), nullptr);
    return;
  }
  const FrameLight light = frameLight(dynamicScene);
  renderRows(cameraInWorld, dynamicScene, image, 0, camera_.height(), &light);
}

void Renderer::renderRolling(const std::vector<Pose3>& rowPoses, const RenderScene& dynamicScene,
                             const Eigen::Vector2d& headAngularVelocity, cv::Mat& image, std::mt19937_64& rng) const {
  if (rowPoses.size() != static_cast<std::size_t>(camera_.height()))
    throw std::invalid_argument("Renderer::renderRolling needs one camera pose per image row");
  image.create(camera_.height(), camera_.width(), CV_8UC3);
  std::optional<FrameLight> light;
  if (settings_.lighting) light = frameLight(dynamicScene);
  for (int v = 0; v < camera_.height(); ++v)
    renderRows(rowPoses[static_cast<std::size_t>(v)], dynamicScene, image, v, v + 1, light ? &*light : nullptr);
  finish(headAngularVelocity, image, rng);
}

void Renderer::renderRows(const Pose3& cameraInWorld, const RenderScene& dynamicScene, cv::Mat& image, int firstRow,
                          int endRow, const FrameLight* light) const {
  const int width = camera_.width();

  std::vector<Primitive> primitives;
  primitives.reserve(static_.cylinders.size() + static_.boxes.size() + dynamicScene.cylinders.size() +
                     dynamicScene.spheres.size() + dynamicScene.boxes.size());
  collect(camera_, cameraInWorld, static_, primitives);
  collect(camera_, cameraInWorld, dynamicScene, primitives);

  const Eigen::Matrix3d& r = cameraInWorld.rotation;
  const Eigen::Vector3d& o = cameraInWorld.translation;
  const double f = camera_.focalLength();
  // Ray through pixel centre (u + 0.5, v + 0.5): d = r * (1, (cx - u - 0.5) / f, (cy - v - 0.5) / f),
  // linear in u and v, so each pixel's ray is the previous one plus a constant step.
  const Eigen::Vector3d stepU = -r.col(1) / f;
  const Eigen::Vector3d stepV = -r.col(2) / f;
  const Eigen::Vector3d firstRay = r * camera_.pixelToRay({0.5, 0.5});

  const Bgr sky = bgr(background_);
  const Bgr palette[3] = {bgr(groundPalette_[0]), bgr(groundPalette_[1]), bgr(groundPalette_[2])};
  const double invRes = 1.0 / settings_.textureResolution;
  const double tx0 = (o.x() - textureOriginX_) * invRes;
  const double ty0 = (o.y() - textureOriginY_) * invRes;
  const auto cols = static_cast<unsigned>(textureCols_);
  const auto rows = static_cast<unsigned>(textureRows_);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> depth(static_cast<std::size_t>(width));

  // Lit frames: the light reaching each pixel's surface, whether it shows the ground, and how
  // deep it lies in a shadow (0-1).
  std::vector<float> lightAt;
  std::vector<std::uint8_t> onGround;
  std::vector<float> shade;
  std::vector<Shadow> shadows;
  const Lighting* lighting = light ? light->lighting : nullptr;
  const bool hall = lighting && lighting->hall;
  float ambient = 1.0f;
  float vignetteRow = 0.0f;
  std::vector<float> vignetteColumn;
  if (light) {
    lightAt.resize(static_cast<std::size_t>(width));
    onGround.resize(static_cast<std::size_t>(width));
    shade.resize(static_cast<std::size_t>(width));
    ambient = static_cast<float>(lighting->ambientShare);
    for (Shadow s : light->shadows)
      if (shadowBounds(camera_, cameraInWorld, s)) shadows.push_back(s);
    for (auto& p : primitives) {
      Eigen::Vector2d centre;
      if (p.kind == Primitive::kBox)
        centre = o.head<2>() + 0.5 * Eigen::Vector2d(p.a0 + p.a3, p.a1 + p.a4);
      else
        centre = o.head<2>() - Eigen::Vector2d(p.a0, p.a1);
      p.light = light->map.at(centre.x(), centre.y());
    }
    vignetteColumn.resize(static_cast<std::size_t>(width));
    const double cx = 0.5 * width;
    const double cy = 0.5 * camera_.height();
    const double norm = lighting->vignetting / (cx * cx + cy * cy);
    for (int u = 0; u < width; ++u) vignetteColumn[u] = static_cast<float>(norm * (u + 0.5 - cx) * (u + 0.5 - cx));
  }
  const Bgr wall = lighting ? bgr(lighting->wallColour) : sky;
  const Bgr ceiling = lighting ? bgr(lighting->ceilingColour) : sky;
  const Bgr door = lighting ? bgr(lighting->doorColour) : sky;
  const Bgr window = lighting ? bgr(lighting->windowColour) : sky;

  // Where a ray leaves the hall (inside the walls it meets one of them or the ceiling): colour
  // and ray parameter.
  auto hallHit = [&](double dx, double dy, double dz, Bgr& colour, float& lightLevel) {
    const double tx = dx > 0.0 ? (hallHalf_.x() - o.x()) / dx : dx < 0.0 ? (-hallHalf_.x() - o.x()) / dx : inf;
    const double ty = dy > 0.0 ? (hallHalf_.y() - o.y()) / dy : dy < 0.0 ? (-hallHalf_.y() - o.y()) / dy : inf;
    const double t = std::min(tx, ty);
    const double z = o.z() + t * dz;
    if (z > lighting->hallHeight) {
      colour = ceiling;
      lightLevel = light->level;
      return (lighting->hallHeight - o.z()) / dz;
    }
    const HallWall w =
        tx < ty ? (dx > 0.0 ? HallWall::opponent : HallWall::own) : (dy > 0.0 ? HallWall::left : HallWall::right);
    const double along = tx < ty ? o.y() + t * dy : o.x() + t * dx;
    colour = wall;
    lightLevel = light->level;
    for (const auto& d : lighting->doors) {
      if (d.wall == w && std::abs(along - d.position) <= 0.5 * d.width && z >= d.bottom && z <= d.top) colour = door;
    }
    for (const auto& win : lighting->windows) {
      if (win.wall == w && std::abs(along - win.position) <= 0.5 * win.width && z >= win.bottom && z <= win.top) {
        colour = window;
        lightLevel = 1.0f;  // the daylight outside, not the hall's light
      }
    }
    return t;
  };

  for (int v = firstRow; v < endRow; ++v) {
    Bgr* out = image.ptr<Bgr>(v);
    const Eigen::Vector3d rowRay = firstRay + stepV * v;
    if (light) {
      for (int u = 0; u < width; ++u) {
        const double dz = rowRay.z() + stepU.z() * u;
        const double dx = rowRay.x() + stepU.x() * u;
        const double dy = rowRay.y() + stepU.y() * u;
        onGround[u] = 0;
        shade[u] = 0.0f;
        const double tGround = dz < 0.0 ? -o.z() / dz : inf;
        const double x = o.x() + tGround * dx;
        const double y = o.y() + tGround * dy;
        if (tGround < inf && (!hall || (std::abs(x) <= hallHalf_.x() && std::abs(y) <= hallHalf_.y()))) {
          const double gx = (x - textureOriginX_) * invRes;
          const double gy = (y - textureOriginY_) * invRes;
          out[u] = gx >= 0.0 && gy >= 0.0 && gx < cols && gy < rows
                       ? palette[texture_[static_cast<std::size_t>(gy) * cols + static_cast<std::size_t>(gx)]]
                       : palette[kFloor];
          lightAt[u] = light->map.at(x, y);
          onGround[u] = 1;
          depth[u] = tGround;
        } else if (hall) {
          depth[u] = hallHit(dx, dy, dz, out[u], lightAt[u]);
        } else {
          out[u] = sky;
          lightAt[u] = light->level;
          depth[u] = inf;
        }
      }
    } else {
      for (int u = 0; u < width; ++u) {
        const double dz = rowRay.z() + stepU.z() * u;
        if (dz >= 0.0) {
          out[u] = sky;
          depth[u] = inf;
          continue;
        }
        const double t = -o.z() / dz;
        // Texel coordinates of the ground hit, straight from the ray: o + t d, scaled to texels.
        const double gx = tx0 + t * (rowRay.x() + stepU.x() * u) * invRes;
        const double gy = ty0 + t * (rowRay.y() + stepU.y() * u) * invRes;
        // Negative or huge values fail the unsigned range test; the double range check keeps the
        // conversion defined.
        if (gx >= 0.0 && gy >= 0.0 && gx < cols && gy < rows) {
          out[u] = palette[texture_[static_cast<std::size_t>(gy) * cols + static_cast<std::size_t>(gx)]];
        } else {
          out[u] = palette[kFloor];
        }
        depth[u] = t;
      }
    }
    for (const auto& s : shadows) {
      if (v < s.v0 || v > s.v1) continue;
      for (int u = s.u0; u <= s.u1; ++u) {
        if (!onGround[u]) continue;
        const double dx = rowRay.x() + stepU.x() * u;
        const double dy = rowRay.y() + stepU.y() * u;
        const Eigen::Vector2d p(o.x() + depth[u] * dx, o.y() + depth[u] * dy);
        const double inside = (s.radius - segmentDistance(p, s.a, s.b)) / kPenumbra + 0.5;
        if (inside > 0.0) shade[u] = std::max(shade[u], static_cast<float>(std::min(inside, 1.0)));
      }
    }
    for (const auto& p : primitives) {
      if (v < p.v0 || v > p.v1) continue;
      for (int u = p.u0; u <= p.u1; ++u) {
        const double dx = rowRay.x() + stepU.x() * u;
        const double dy = rowRay.y() + stepU.y() * u;
        const double dz = rowRay.z() + stepU.z() * u;
        const double t = intersect(p, dx, dy, dz, o.z(), depth[u]);
        if (t < depth[u]) {
          depth[u] = t;
          out[u] = p.colour;
          if (light) {
            onGround[u] = 0;
            shade[u] = 0.0f;
            // Round things are lit on the side facing the light; boxes and top faces evenly.
            double facing = 1.0;
            if (p.kind == Primitive::kCylinder) {
              const Eigen::Vector2d n(p.a0 + t * dx, p.a1 + t * dy);
              facing = std::max(0.0, n.dot(light->toLight) / std::sqrt(p.a3));
            } else if (p.kind == Primitive::kSphere) {
              const Eigen::Vector3d n(p.a0 + t * dx, p.a1 + t * dy, p.a2 + t * dz);
              facing =
                  std::max(0.0, n.dot(light->toLight3) / std::sqrt(p.a0 * p.a0 + p.a1 * p.a1 + p.a2 * p.a2 - p.a3));
            }
            lightAt[u] = p.light * static_cast<float>(ambient + (1.0f - ambient) * facing);
          }
        }
      }
    }
    if (!light) continue;
    const double cy = 0.5 * camera_.height();
    vignetteRow =
        static_cast<float>(lighting->vignetting * (v + 0.5 - cy) * (v + 0.5 - cy) / (0.25 * width * width + cy * cy));
    for (int u = 0; u < width; ++u) {
      const float level = lightAt[u] * (1.0f - shade[u] * (1.0f - ambient)) * (1.0f - vignetteRow - vignetteColumn[u]);
      // level >= 0, so rounding is adding a half and truncating.
      auto scale = [&](std::uint8_t c, float gain) {
        return static_cast<std::uint8_t>(std::min(255.0f, c * level * gain + 0.5f));
      };
      out[u] = {scale(out[u].b, cast_.x()), scale(out[u].g, cast_.y()), scale(out[u].r, cast_.z())};
    }
  }
}

void Renderer::render(const Pose3& cameraInWorld, const RenderScene& dynamicScene,
                      const Eigen::Vector2d& headAngularVelocity, cv::Mat& image, std::mt19937_64& rng) const {
  renderClean(cameraInWorld, dynamicScene, image);
  finish(headAngularVelocity, image, rng);
}

void Renderer::finish(const Eigen::Vector2d& headAngularVelocity, cv::Mat& image, std::mt19937_64& rng) const {
  if (settings_.exposureTime > 0.0) {
    // The head turning by omega * exposure during the exposure sweeps the image by f times that;
    // a box filter along each axis approximates the linear smear.
    const double f = camera_.focalLength();
    const int kx = static_cast<int>(std::lround(std::abs(headAngularVelocity.x()) * settings_.exposureTime * f));
    const int ky = static_cast<int>(std::lround(std::abs(headAngularVelocity.y()) * settings_.exposureTime * f));
    if (kx > 1 || ky > 1) cv::blur(image, image, cv::Size(std::max(kx, 1), std::max(ky, 1)));
  }
  if (noise_.empty()) return;
  const int rowBytes = 3 * camera_.width();
  std::uniform_int_distribution<int> offset(0, static_cast<int>(noise_.size()) - rowBytes);
  for (int v = 0; v < image.rows; ++v) {
    std::uint8_t* px = image.ptr<std::uint8_t>(v);
    const std::int8_t* n = noise_.data() + offset(rng);
    for (int i = 0; i < rowBytes; ++i) px[i] = static_cast<std::uint8_t>(std::clamp(px[i] + n[i], 0, 255));
  }
}

}  // namespace fovea
