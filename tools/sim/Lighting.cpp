#include "Lighting.h"

#include <algorithm>
#include <cmath>

#include "fovea/Config.h"
#include "fovea/YamlMap.h"

namespace fovea {

namespace {

FieldColour readColour(const YamlMap& m, const std::string& key, FieldColour fallback) {
  if (!m.has(key)) return fallback;
  const Eigen::Vector3d rgb = m.vector3(key, {0.0, 255.0, false, "(0-255)"});
  return {static_cast<std::uint8_t>(rgb.x()), static_cast<std::uint8_t>(rgb.y()), static_cast<std::uint8_t>(rgb.z())};
}

std::vector<WallOpening> readOpenings(const YamlMap& m, const std::string& key, double bottom, double top,
                                      double hallHeight) {
  std::vector<WallOpening> out;
  for (const auto& e : m.list(key, {"wall", "position", "width", "bottom", "top"})) {
    WallOpening o;
    const std::string wall = e.choice("wall", {"own", "opponent", "left", "right"});
    o.wall = wall == "own"        ? HallWall::own
             : wall == "opponent" ? HallWall::opponent
             : wall == "left"     ? HallWall::left
                                  : HallWall::right;
    o.position = e.number("position", Range::any("m"));
    o.width = e.number("width", Range::positive("m", 50.0));
    o.bottom = e.number("bottom", {0.0, hallHeight, false, "m"}, bottom);
    o.top = e.number("top", {0.0, hallHeight, false, "m"}, top);
    if (o.top <= o.bottom) {
      throw ConfigError(e.where("top"),
                        "'" + e.keyPath("top") + "' must lie above 'bottom' (" + std::to_string(o.bottom) + " m)");
    }
    out.push_back(o);
  }
  return out;
}

/// sRGB of a black body at temperature k (K), 0-255 per channel (b, g, r): Tanner Helland's fit
/// to Mitchell Charity's blackbody table, good to a few levels over 1000-40000 K.
Eigen::Vector3d blackBody(double k) {
  const double t = k / 100.0;
  const double r = t <= 66.0 ? 255.0 : 329.698727446 * std::pow(t - 60.0, -0.1332047592);
  const double g =
      t <= 66.0 ? 99.4708025861 * std::log(t) - 161.1195681661 : 288.1221695283 * std::pow(t - 60.0, -0.0755148492);
  const double b = t >= 66.0 ? 255.0 : t <= 19.0 ? 0.0 : 138.5177312231 * std::log(t - 10.0) - 305.0447927307;
  return Eigen::Vector3d(b, g, r).cwiseMax(1.0).cwiseMin(255.0);
}

}  // namespace

Eigen::Vector3d colourCast(double lightTemperature, double cameraTemperature) {
  const Eigen::Vector3d gains = blackBody(lightTemperature).cwiseQuotient(blackBody(cameraTemperature));
  return gains / gains.y();
}

Lighting readLighting(const YamlMap& parent, const std::string& key) {
  const YamlMap m = parent.map(key, {"seed", "brightness", "ambientShare", "gradient", "azimuth", "elevation", "drift",
                                     "clouds", "cloudPeriod", "patchStrength", "shadows", "colourTemperature",
                                     "vignetting", "hall", "doors", "windows", "people", "furniture", "whiteObjects"});
  Lighting l;
  l.seed = static_cast<std::uint64_t>(m.number("seed", {0.0, 4294967295.0, false, "(integer)"}, 1.0));
  l.brightness = m.number("brightness", Range::positive("(relative)", 4.0), l.brightness);
  l.ambientShare = m.number("ambientShare", {0.0, 1.0, false, "(share)"}, l.ambientShare);
  l.gradient = m.number("gradient", {0.0, 1.9, false, "(relative)"}, l.gradient);
  l.azimuth = m.number("azimuth", {-7.0, 7.0, false, "rad"}, l.azimuth);
  l.elevation = m.number("elevation", {0.05, 1.5707963267948966, false, "rad"}, l.elevation);
  l.drift = m.number("drift", {-1.0, 1.0, false, "rad/s"}, l.drift);
  l.clouds = m.number("clouds", {0.0, 0.9, false, "(relative)"}, l.clouds);
  l.cloudPeriod = m.number("cloudPeriod", Range::positive("s", 3600.0), l.cloudPeriod);
  l.patchStrength = m.number("patchStrength", {0.0, 3.0, false, "(relative)"}, l.patchStrength);
  l.shadows = m.flag("shadows", l.shadows);
  l.colourTemperature = m.number("colourTemperature", {1500.0, 15000.0, false, "K"}, l.colourTemperature);
  l.vignetting = m.number("vignetting", {0.0, 0.9, false, "(share)"}, l.vignetting);
  if (m.has("hall")) {
    const YamlMap h = m.map("hall", {"margin", "height", "wall", "ceiling", "door", "window"});
    l.hall = true;
    l.hallMargin = h.number("margin", Range::positive("m", 50.0), l.hallMargin);
    l.hallHeight = h.number("height", Range::positive("m", 50.0), l.hallHeight);
    l.wallColour = readColour(h, "wall", l.wallColour);
    l.ceilingColour = readColour(h, "ceiling", l.ceilingColour);
    l.doorColour = readColour(h, "door", l.doorColour);
    l.windowColour = readColour(h, "window", l.windowColour);
  }
  l.doors = readOpenings(m, "doors", 0.0, 2.1, l.hallHeight);
  l.windows = readOpenings(m, "windows", 1.0, 2.8, l.hallHeight);
  if (!l.hall && (!l.doors.empty() || !l.windows.empty())) {
    throw ConfigError(m.where(l.doors.empty() ? "windows" : "doors"),
                      "'" + m.keyPath(l.doors.empty() ? "windows" : "doors") + "' needs walls: add a 'hall' section");
  }
  auto count = [&](const std::string& key) { return m.has(key) ? m.integer(key, 0, 200) : 0; };
  l.people = count("people");
  l.furniture = count("furniture");
  l.whiteObjects = count("whiteObjects");
  return l;
}

std::optional<Lighting> loadFieldLighting(const std::string& fieldFile) {
  const YamlMap r(loadYamlFile(fieldFile), fieldFile, "", YamlMap::AnyKeys{});
  if (!r.has("lighting")) return std::nullopt;
  return readLighting(r, "lighting");
}

}  // namespace fovea
