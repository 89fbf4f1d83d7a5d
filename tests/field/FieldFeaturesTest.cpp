// The field's static line features against the geometry of the two field files: every
// intersection by type, place and orientation, the centre circle, the marks.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <vector>

#include "FieldLoader.h"
#include "fovea/math/Angle.h"
#include "representations/platform/FieldFeatures.h"

namespace {

using Type = LineIntersection::Type;
constexpr double kPi = std::numbers::pi;

struct Expected {
  Type type;
  Eigen::Vector2d position;
  double orientation;  // rad
};

/// Every expected intersection is found once with its type and orientation, and nothing else.
void expectIntersections(const FieldFeatures& f, const std::vector<Expected>& expected) {
  EXPECT_EQ(f.intersections.size(), expected.size());
  for (const Expected& e : expected) {
    int found = 0;
    for (const FieldIntersection& x : f.intersections) {
      if ((x.position - e.position).norm() > 1e-9) continue;
      ++found;
      EXPECT_EQ(x.type, e.type) << "at " << e.position.transpose();
      EXPECT_NEAR(fovea::angleDifference(x.orientation, e.orientation), 0.0, 1e-9) << "at " << e.position.transpose();
    }
    EXPECT_EQ(found, 1) << "at " << e.position.transpose();
  }
}

/// The intersections of a field of half length hl, half width hw with goal areas `ga` deep and
/// `gw` wide and (pa > 0) penalty areas: the corners and the areas' front corners are L opening
/// into the field, the halfway line and the areas' side lines meet the outer lines in T.
std::vector<Expected> rectangleField(double hl, double hw, double ga, double gw, double pa, double pw) {
  std::vector<Expected> out;
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      // An L's bisector points away from its corner of the field (into the field or the area).
      const double inward = std::atan2(-sy, -sx);
      out.push_back({Type::L, {sx * hl, sy * hw}, inward});
      // A front corner of an area opens towards its goal line and the field's long axis.
      const double towardsGoal = std::atan2(-sy, sx);
      out.push_back({Type::L, {sx * (hl - ga), sy * 0.5 * gw}, towardsGoal});
      out.push_back({Type::T, {sx * hl, sy * 0.5 * gw}, sx > 0 ? kPi : 0.0});  // stem into the field
      if (pa > 0.0) {
        out.push_back({Type::L, {sx * (hl - pa), sy * 0.5 * pw}, towardsGoal});
        out.push_back({Type::T, {sx * hl, sy * 0.5 * pw}, sx > 0 ? kPi : 0.0});
      }
    }
  }
  out.push_back({Type::T, {0.0, hw}, -0.5 * kPi});  // the halfway line, its stem down the field
  out.push_back({Type::T, {0.0, -hw}, 0.5 * kPi});
  return out;
}

void expectMarks(const FieldFeatures& f, const std::vector<Eigen::Vector2d>& marks) {
  ASSERT_EQ(f.marks.size(), marks.size());
  for (std::size_t i = 0; i < marks.size(); ++i) EXPECT_NEAR((f.marks[i] - marks[i]).norm(), 0.0, 1e-12);
}

TEST(FieldFeatures, The2024Field) {
  const FieldDimensions field = fovea::loadField("configs/fields/kidsize-2024.yaml");
  const FieldFeatures f = fieldFeatures(field);
  // 17 lines: touch, goal and halfway lines, three per goal area and per penalty area.
  EXPECT_EQ(f.lines.size(), 17u);
  // 12 L (4 corners, 2 front corners per goal area and per penalty area), 10 T, no X.
  expectIntersections(f, rectangleField(4.5, 3.0, 1.0, 3.0, 2.0, 5.0));
  ASSERT_GE(f.halfwayLine, 0);
  const FieldLine& halfway = f.lines[static_cast<std::size_t>(f.halfwayLine)];
  EXPECT_NEAR(halfway.from.x(), 0.0, 1e-12);
  EXPECT_NEAR(halfway.to.x(), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(halfway.to.y() - halfway.from.y()), 6.0, 1e-12);
  EXPECT_TRUE(f.hasCircle());
  EXPECT_NEAR(f.circleCentre.norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(f.circleRadius, 0.75);
  expectMarks(f, {{0.0, 0.0}, {3.0, 0.0}, {-3.0, 0.0}});  // penalty marks 1.5 m before the goal lines
  EXPECT_TRUE(halvesLookAlike(field));
}

TEST(FieldFeatures, The2011Field) {
  const FieldDimensions field = fovea::loadField("configs/fields/kidsize-2011.yaml");
  const FieldFeatures f = fieldFeatures(field);
  EXPECT_EQ(f.lines.size(), 11u);  // no penalty area
  // 8 L (4 corners, the goal areas' 4 front corners), 6 T, no X.
  expectIntersections(f, rectangleField(3.0, 2.0, 0.6, 2.2, 0.0, 0.0));
  ASSERT_GE(f.halfwayLine, 0);
  EXPECT_NEAR(f.lines[static_cast<std::size_t>(f.halfwayLine)].from.x(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(f.circleRadius, 0.6);
  expectMarks(f, {{0.0, 0.0}, {1.2, 0.0}, {-1.2, 0.0}});  // 1.8 m before the goal lines
  EXPECT_FALSE(halvesLookAlike(field));                   // yellow and blue goals, poles
}

TEST(FieldFeatures, EveryTNamesItsBarFirstAndItsStemSecond) {
  const FieldFeatures f = fieldFeatures(fovea::loadField("configs/fields/kidsize-2024.yaml"));
  for (const FieldIntersection& x : f.intersections) {
    if (x.type != Type::T) continue;
    const FieldLine& bar = f.lines[static_cast<std::size_t>(x.first)];
    const FieldLine& stem = f.lines[static_cast<std::size_t>(x.second)];
    // The stem ends at the meeting point and leaves it along the orientation; the bar passes it.
    const Eigen::Vector2d away = (stem.from - x.position).norm() > (stem.to - x.position).norm() ? stem.from : stem.to;
    const Eigen::Vector2d direction = (away - x.position).normalized();
    EXPECT_NEAR(fovea::angleDifference(std::atan2(direction.y(), direction.x()), x.orientation), 0.0, 1e-9);
    EXPECT_GT((bar.from - x.position).norm(), 0.25);
    EXPECT_GT((bar.to - x.position).norm(), 0.25);
  }
}

TEST(FieldFeatures, CrossingsMeetingsAndMisses) {
  FieldDimensions field;
  field.centreCircleDiameter = 0.0;
  field.marks.clear();
  field.lines = {{{-1.0, 0.0}, {1.0, 0.0}},  // crossed in its middle by the next: X
                 {{0.0, -1.0}, {0.0, 1.0}},  //
                 {{3.0, 0.0}, {4.0, 1.0}},   // 45 deg to the first two: no intersection with either
                 {{5.0, 5.0}, {5.0, 6.0}}};  // meets nothing
  const FieldFeatures f = fieldFeatures(field);
  ASSERT_EQ(f.intersections.size(), 1u);
  EXPECT_EQ(f.intersections[0].type, Type::X);
  EXPECT_NEAR(f.intersections[0].position.norm(), 0.0, 1e-12);
  EXPECT_NEAR(f.intersections[0].orientation, 0.0, 1e-12);  // along the first line
  EXPECT_FALSE(f.hasCircle());
  EXPECT_TRUE(f.marks.empty());
  // The halfway line is the first through the circle's centre (here the origin), even without a circle.
  EXPECT_EQ(f.halfwayLine, 0);
  // A line ending a line width short of another still meets it: a T.
  field.lines = {{{-1.0, 0.0}, {1.0, 0.0}}, {{0.0, 0.04}, {0.0, 1.0}}};
  const FieldFeatures t = fieldFeatures(field);
  ASSERT_EQ(t.intersections.size(), 1u);
  EXPECT_EQ(t.intersections[0].type, Type::T);
  EXPECT_NEAR(t.intersections[0].orientation, 0.5 * kPi, 1e-12);
  EXPECT_EQ(t.intersections[0].first, 0);
  EXPECT_EQ(t.intersections[0].second, 1);
}

}  // namespace
