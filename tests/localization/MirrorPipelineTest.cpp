// The mirror kidnap end to end (MirrorRun.h): vision, team messages over loopback and SelfLocator's
// teammate ball check on three robots; label `long` (three full pipelines on rendered images).

#include <gtest/gtest.h>

#include "MirrorRun.h"

TEST(MirrorPipeline, TeammatesBallRecoversAMirroredRobotWithinFiveSeconds) {
  const mirror_run::Figures f = mirror_run::measure(true, 1, 0);
  ASSERT_TRUE(f.recovery.has_value());
  EXPECT_LT(*f.recovery, 5.0);
  EXPECT_EQ(f.flips, 1);
  EXPECT_EQ(f.falseFlips, 0);
  EXPECT_LT(f.trackingRmse, 0.1);
}

TEST(MirrorPipeline, WithoutTheCheckNothingFlipsAndNothingRecovers) {
  const mirror_run::Figures f = mirror_run::measure(false, 1, 0);
  EXPECT_FALSE(f.recovery.has_value());
  EXPECT_EQ(f.flips, 0);
  EXPECT_LT(f.trackingRmse, 0.1);
}
