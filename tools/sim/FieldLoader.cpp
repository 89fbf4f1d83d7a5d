#include "FieldLoader.h"

#include <cmath>

#include "fovea/Text.h"
#include "fovea/YamlMap.h"

namespace fovea {

namespace {

const char* const kRequiredColours[] = {"carpet", "line", "ball", "robot", "background", "floor"};

FieldColour readColour(const YamlMap& colours, const std::string& key) {
  const Eigen::Vector3d rgb = colours.vector3(key, {0.0, 255.0, false, "(0-255)"});
  return {static_cast<std::uint8_t>(rgb.x()), static_cast<std::uint8_t>(rgb.y()), static_cast<std::uint8_t>(rgb.z())};
}

void requireColour(const FieldDimensions& field, const YamlMap& reader, const std::string& key) {
  const std::string name = reader.text(key);
  if (!field.colours.count(name)) {
    std::vector<std::string> names;
    for (const auto& [n, c] : field.colours) names.push_back(n);
    throw ConfigError(reader.where(key), "'" + reader.keyPath(key) + "' names colour '" + name +
                                             "', which 'colours' does not define" + didYouMean(name, names));
  }
}

void addRectangleLines(FieldDimensions& f, double xLine, double depth, double width) {
  // Three lines of a goal or penalty area in front of the goal line at xLine, opening towards
  // the centre; the goal line itself is already a boundary line.
  const double inward = xLine > 0 ? -depth : depth;
  f.lines.push_back({{xLine + inward, -0.5 * width}, {xLine + inward, 0.5 * width}});
  f.lines.push_back({{xLine, 0.5 * width}, {xLine + inward, 0.5 * width}});
  f.lines.push_back({{xLine, -0.5 * width}, {xLine + inward, -0.5 * width}});
}

FieldGoal readGoal(const FieldDimensions& field, const YamlMap& g, bool opponent) {
  FieldGoal goal;
  requireColour(field, g, "colour");
  goal.colour = g.text("colour");
  goal.opponent = opponent;
  const double innerWidth = g.number("width", Range::positive("m", field.width));
  goal.postDiameter = g.number("postDiameter", Range::positive("m", 0.5));
  goal.crossbarHeight = g.number("crossbarHeight", Range::positive("m", 3.0));
  goal.depth = g.number("depth", Range::positive("m", field.borderStripWidth));
  const double x = opponent ? 0.5 * field.length : -0.5 * field.length;
  const double postY = 0.5 * (innerWidth + goal.postDiameter);
  // "Left" as seen from the field centre looking into the goal.
  goal.leftPost = {x, opponent ? postY : -postY};
  goal.rightPost = {x, opponent ? -postY : postY};
  return goal;
}

}  // namespace

FieldDimensions loadField(const std::filesystem::path& path) {
  const std::string file = path.string();
  const YamlMap r = YamlMap::file(
      file, {"name", "length", "width", "lineWidth", "borderStripWidth", "centreCircleDiameter", "goalArea",
             "penaltyArea", "penaltyMarkDistance", "ball", "colours", "goals", "poles", "obstacles", "lighting"});
  FieldDimensions f;
  f.name = r.text("name");
  f.length = r.number("length", Range::positive("m", 50.0));
  f.width = r.number("width", Range::positive("m", f.length));
  f.lineWidth = r.number("lineWidth", Range::positive("m", 0.5));
  f.borderStripWidth = r.number("borderStripWidth", Range::nonNegative("m", 10.0));
  f.centreCircleDiameter = r.number("centreCircleDiameter", Range::nonNegative("m", f.width));

  const YamlMap goalArea = r.map("goalArea", {"length", "width"});
  f.goalAreaLength = goalArea.number("length", Range::nonNegative("m", 0.5 * f.length), 0.0);
  f.goalAreaWidth = goalArea.number("width", Range::nonNegative("m", f.width), 0.0);
  const YamlMap penaltyArea = r.map("penaltyArea", {"length", "width"});
  f.penaltyAreaLength = penaltyArea.number("length", Range::nonNegative("m", 0.5 * f.length), 0.0);
  f.penaltyAreaWidth = penaltyArea.number("width", Range::nonNegative("m", f.width), 0.0);
  f.penaltyMarkDistance = r.number("penaltyMarkDistance", Range::nonNegative("m", 0.5 * f.length), 0.0);

  const YamlMap ball = r.map("ball", {"diameter", "rollingDeceleration", "restitution"});
  f.ballDiameter = ball.number("diameter", Range::positive("m", 1.0));
  f.ballRollingDeceleration = ball.number("rollingDeceleration", Range::nonNegative("m/s^2", 10.0));
  f.ballRestitution = ball.number("restitution", {0.0, 1.0, false, ""});

  const YamlMap colours = r.openMap("colours");
  for (const auto& name : colours.keys()) f.colours[name] = readColour(colours, name);
  for (const char* name : kRequiredColours) {
    if (!f.colours.count(name)) {
      throw ConfigError(colours.where(), std::string("'colours' must define '") + name +
                                             "' (the renderer's carpet, line, ball, robot, background and floor)");
    }
  }

  const YamlMap goals = r.map("goals", {"own", "opponent"});
  const std::vector<std::string> goalKeys = {"colour", "width", "postDiameter", "crossbarHeight", "depth"};
  f.goals.push_back(readGoal(f, goals.map("own", goalKeys), false));
  f.goals.push_back(readGoal(f, goals.map("opponent", goalKeys), true));

  for (const auto& p : r.list("poles", {"position", "diameter", "baseHeight", "bandHeight", "bands"})) {
    FieldPole pole;
    pole.position = p.vector2("position", Range::any("m"));
    pole.diameter = p.number("diameter", Range::positive("m", 2.0));
    pole.baseHeight = p.number("baseHeight", Range::nonNegative("m", 5.0), 0.0);
    pole.bandHeight = p.number("bandHeight", Range::positive("m", 5.0));
    pole.bands = p.texts("bands");
    if (pole.bands.empty()) throw ConfigError(p.where("bands"), "'" + p.keyPath("bands") + "' must name at least one colour");
    for (std::size_t i = 0; i < pole.bands.size(); ++i) {
      if (!f.colours.count(pole.bands[i])) {
        throw ConfigError(p.where("bands"), "'" + p.keyPath("bands") + "' names colour '" + pole.bands[i] +
                                                "', which 'colours' does not define");
      }
    }
    f.poles.push_back(pole);
  }
  for (const auto& o : r.list("obstacles", {"position", "radius", "height"})) {
    FieldObstacle obstacle;
    obstacle.position = o.vector2("position", Range::any("m"));
    obstacle.radius = o.number("radius", Range::positive("m", 2.0));
    obstacle.height = o.number("height", Range::positive("m", 5.0));
    f.obstacles.push_back(obstacle);
  }
  for (const auto& pole : f.poles) {
    if (std::abs(pole.position.x()) > f.carpetHalfLength() || std::abs(pole.position.y()) > f.carpetHalfWidth()) {
      throw ConfigError(r.where("poles"), "a pole stands off the carpet; poles must lie within the border strip");
    }
  }

  const double hl = 0.5 * f.length;
  const double hw = 0.5 * f.width;
  f.lines = {{{-hl, hw}, {hl, hw}}, {{-hl, -hw}, {hl, -hw}}, {{-hl, -hw}, {-hl, hw}}, {{hl, -hw}, {hl, hw}}, {{0.0, -hw}, {0.0, hw}}};
  for (const double x : {-hl, hl}) {
    if (f.goalAreaLength > 0 && f.goalAreaWidth > 0) addRectangleLines(f, x, f.goalAreaLength, f.goalAreaWidth);
    if (f.penaltyAreaLength > 0 && f.penaltyAreaWidth > 0) addRectangleLines(f, x, f.penaltyAreaLength, f.penaltyAreaWidth);
  }
  f.marks.push_back({{0.0, 0.0}, 2.0 * f.lineWidth});
  if (f.penaltyMarkDistance > 0) {
    f.marks.push_back({{hl - f.penaltyMarkDistance, 0.0}, 2.0 * f.lineWidth});
    f.marks.push_back({{-hl + f.penaltyMarkDistance, 0.0}, 2.0 * f.lineWidth});
  }
  return f;
}

}  // namespace fovea
