// BallPerceptor on rendered images: the ball against its true position.

#include <gtest/gtest.h>

#include "VisionMeasures.h"

namespace {

TEST(BallPerceptor, BallFoundUpToTheFieldLength) {
  for (const double d : {0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0}) {
    const BallFigures f = measureBall(d, 10);
    EXPECT_GE(f.detections, 9) << d;
    // Mostly the joint noise (0.005 rad) projected, (h^2 + d^2) / h * 0.005 per sigma, plus about a
    // pixel of centre bias far away.
    EXPECT_LT(f.meanError, 0.02 + 3.0 * (0.3 + d * d) / 0.55 * 0.005) << d;
  }
}

TEST(BallPerceptor, NoBallOnAnEmptyField) {
  const EmptyFieldFigures f = measureEmptyField(12);
  EXPECT_EQ(f.ballDetections, 0);
}

}  // namespace
