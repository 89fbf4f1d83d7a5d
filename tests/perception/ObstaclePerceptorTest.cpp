// ObstaclePerceptor on rendered images: obstacle points against the geometry of the scene.

#include <gtest/gtest.h>

#include <array>

#include "VisionMeasures.h"

namespace {

TEST(ObstaclePerceptor, ObstaclePoleAt1To3MetresWithinTheProjectionError) {
  // Limits: a few pixels of foot quantisation and the camera matrix's tilt noise (head joint 0.005
  // and torso IMU 0.01 rad, together 0.011 rad) projected, whose mean magnitude is about
  // 0.8 (h^2 + d^2) / h 0.011 = 0.02, 0.07 and 0.15 m at 1, 2 and 3 m.
  for (const auto& [d, meanLimit, maxLimit] :
       {std::array{1.0, 0.03, 0.08}, std::array{2.0, 0.09, 0.25}, std::array{3.0, 0.18, 0.5}}) {
    const ObstacleFigures f = measureObstacle(d, 10);
    EXPECT_EQ(f.misses, 0) << d;
    EXPECT_GE(f.endpoints, 50) << d;
    EXPECT_LT(f.meanError, meanLimit) << d;
    EXPECT_LT(f.maxError, maxLimit) << d;
    // The percept's claimed radial sigma (standing, 0.02 rad) covers the error made.
    EXPECT_LT(f.meanError, f.meanSigma) << d;
  }
}

TEST(ObstaclePerceptor, NoObstaclePointsOnAnEmptyField) {
  const EmptyFieldFigures f = measureEmptyField(12);
  EXPECT_EQ(f.obstaclePoints, 0);
  EXPECT_GT(f.scanlines, 50 * f.frames);
}

}  // namespace
