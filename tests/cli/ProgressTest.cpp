// The progress line's text and how it is drawn on a terminal (the program draws it only there;
// ReportOutputTest checks that it stays silent otherwise).
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>

#include "Progress.h"

namespace {

using fovea::cli::formatDuration;
using fovea::cli::formatProgress;
using fovea::cli::ProgressLine;
using fovea::cli::ProgressState;

TEST(Progress, LineOfARun) {
  // 900 of 1818 cycles of 33 ms in 20 s: 45 cycles/s, 1.5x real time, 918 cycles = 20.4 s left.
  EXPECT_EQ(formatProgress({900, 1818, 29.7, 20.0, 0, 0}),
            "cycle 900/1818 (49 %) | 29.7 s simulated | 45 cycles/s, 1.5x real time | 20 s left");
}

TEST(Progress, LineOfAnExperimentCountsRuns) {
  EXPECT_EQ(formatProgress({5400, 21600, 178.2, 60.0, 2, 6}),
            "runs 2/6 | cycle 5400/21600 (25 %) | 178.2 s simulated | 90 cycles/s, 3.0x real time | 3 min 00 s left");
}

TEST(Progress, NoRateBeforeTimeHasPassedAndNoTimeLeftAtTheEnd) {
  EXPECT_EQ(formatProgress({3, 1818, 0.1, 0.1, 0, 0}), "cycle 3/1818 (0 %) | 0.1 s simulated");
  EXPECT_EQ(formatProgress({0, 10, 0.0, 5.0, 0, 3}), "runs 0/3 | cycle 0/10 (0 %) | 0.0 s simulated");
  EXPECT_EQ(formatProgress({1818, 1818, 60.0, 24.0, 0, 0}),
            "cycle 1818/1818 (100 %) | 60.0 s simulated | 76 cycles/s, 2.5x real time");
}

TEST(Progress, Durations) {
  EXPECT_EQ(formatDuration(0.4), "0 s");
  EXPECT_EQ(formatDuration(59.4), "59 s");
  EXPECT_EQ(formatDuration(125.0), "2 min 05 s");
  EXPECT_EQ(formatDuration(7620.0), "2 h 07 min");
  EXPECT_EQ(formatDuration(-3.0), "0 s");
}

TEST(ProgressLine, RedrawsInPlaceAtMostOncePerInterval) {
  std::ostringstream out;
  ProgressLine line(out, true, 3600.0);
  line.update({1, 10, 0.033, 0.0, 0, 0});
  EXPECT_EQ(out.str(), "\rcycle 1/10 (10 %) | 0.0 s simulated\x1b[K");
  line.update({2, 10, 0.066, 0.0, 0, 0});
  EXPECT_EQ(out.str(), "\rcycle 1/10 (10 %) | 0.0 s simulated\x1b[K") << "within the interval";
  out.str("");
  line.update({3, 10, 0.099, 0.0, 0, 0}, true);
  EXPECT_EQ(out.str(), "\rcycle 3/10 (30 %) | 0.1 s simulated\x1b[K");
}

TEST(ProgressLine, MessagesGoAboveTheLine) {
  std::ostringstream out;
  ProgressLine line(out, true);
  line.update({3, 10, 0.099, 0.0, 0, 0});
  out.str("");
  line.above([&] { out << "warning: slow\n"; });
  EXPECT_EQ(out.str(), "\r\x1b[Kwarning: slow\n\rcycle 3/10 (30 %) | 0.1 s simulated\x1b[K");
  out.str("");
  line.finish();
  EXPECT_EQ(out.str(), "\r\x1b[K") << "the line is erased, the results start on a clean line";
  out.str("");
  line.finish();
  EXPECT_EQ(out.str(), "");
}

TEST(ProgressLine, DisabledWritesNothing) {
  std::ostringstream out;
  {
    ProgressLine line(out, false);
    line.update({1, 10, 0.033, 1.0, 0, 0}, true);
    line.above([&] { out << "warning: slow\n"; });
  }
  EXPECT_EQ(out.str(), "warning: slow\n");
}

}  // namespace
