#include <gtest/gtest.h>

#include "fovea/Statistics.h"

TEST(DurationStatistics, MeanMaxExactPercentilesWithinOnePercent) {
  fovea::DurationStatistics s;
  for (int i = 1; i <= 1000; ++i) s.add(i * 1000);  // 1 us .. 1 ms
  EXPECT_EQ(s.count(), 1000u);
  EXPECT_DOUBLE_EQ(s.mean(), 500.5e-6);
  EXPECT_DOUBLE_EQ(s.max(), 1e-3);
  EXPECT_NEAR(s.percentile(0.5), 500e-6, 500e-6 * 0.011);
  EXPECT_NEAR(s.percentile(0.99), 990e-6, 990e-6 * 0.011);
  EXPECT_LE(s.percentile(1.0), s.max());
}

TEST(DurationStatistics, EmptyIsZero) {
  fovea::DurationStatistics s;
  EXPECT_EQ(s.mean(), 0.0);
  EXPECT_EQ(s.percentile(0.5), 0.0);
}
