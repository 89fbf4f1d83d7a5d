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

}  // namespace

Renderer::Renderer(const FieldDimensions& field, const CameraModel& camera, const RenderSettings& settings,
                   std::mt19937_64& rng)
    : camera_(camera), settings_(settings) {
  background_ = field.colour("background");
  groundPalette_[kCarpet] = field.colour("carpet");
  groundPalette_[kLine] = field.colour("line");
  groundPalette_[kFloor] = field.colour("floor");
  buildTexture(field);
  addStaticScene(field);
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
  renderRows(cameraInWorld, dynamicScene, image, 0, camera_.height());
}

void Renderer::renderRolling(const std::vector<Pose3>& rowPoses, const RenderScene& dynamicScene,
                             const Eigen::Vector2d& headAngularVelocity, cv::Mat& image, std::mt19937_64& rng) const {
  if (rowPoses.size() != static_cast<std::size_t>(camera_.height()))
    throw std::invalid_argument("Renderer::renderRolling needs one camera pose per image row");
  image.create(camera_.height(), camera_.width(), CV_8UC3);
  for (int v = 0; v < camera_.height(); ++v)
    renderRows(rowPoses[static_cast<std::size_t>(v)], dynamicScene, image, v, v + 1);
  finish(headAngularVelocity, image, rng);
}

void Renderer::renderRows(const Pose3& cameraInWorld, const RenderScene& dynamicScene, cv::Mat& image, int firstRow,
                          int endRow) const {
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

  for (int v = firstRow; v < endRow; ++v) {
    Bgr* out = image.ptr<Bgr>(v);
    const Eigen::Vector3d rowRay = firstRay + stepV * v;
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
        }
      }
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
