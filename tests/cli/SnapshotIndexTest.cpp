// DIR/index.html of `fovea run --snapshots`: every figure labelled with its cycle, time and robot,
// a column only for the kinds a run wrote, and nothing fetched from elsewhere.
#include <gtest/gtest.h>

#include <string>

#include "Figures.h"

namespace {

using fovea::cli::SnapshotIndexInfo;
using fovea::cli::SnapshotRecord;

std::vector<SnapshotRecord> records() {
  return {{0, 0.0, "robot <1>", {{"camera", {"camera/camera_000000.png"}, {}}, {"top", {"top/top_000000.png"}, {}}}},
          {30,
           0.99,
           "robot <1>",
           {{"camera", {"camera/camera_000030.png"}, {}},
            {"gaze", {"gaze/gaze_000030.png"}, {"gaze/gaze_000030_a_occupancy.png"}},
            {"top", {"top/top_000030.png"}, {}}}}};
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(SnapshotIndex, LabelsEveryFigureWithCycleTimeAndRobot) {
  const std::string html =
      fovea::cli::snapshotIndexHtml(records(), {"configs/paper.yaml, seed 1", "run.avi", {"maps/fig4_a_vision.png"}});
  EXPECT_NE(html.find("<figcaption>camera_000030.png: cycle 30, t = 0.99 s, robot &lt;1&gt;</figcaption>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<figcaption>top_000000.png: cycle 0, t = 0.00 s, robot &lt;1&gt;</figcaption>"),
            std::string::npos);
  EXPECT_EQ(count(html, "<img "), 5u);
  EXPECT_EQ(count(html, "<figcaption>"), 5u);
  EXPECT_NE(html.find("<a href=\"gaze/gaze_000030_a_occupancy.png\">a_occupancy</a>"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"run.avi\">"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"maps/fig4_a_vision.png\">"), std::string::npos);
  EXPECT_NE(html.find("2 snapshots of robot &lt;1&gt;, cycles 0 to 30"), std::string::npos) << html;
  EXPECT_EQ(html.find("robot <1>"), std::string::npos) << "names are escaped";
}

TEST(SnapshotIndex, ColumnsOnlyForTheKindsWritten) {
  const std::string html = fovea::cli::snapshotIndexHtml(records(), {});
  for (const char* kind : {"camera", "gaze", "top"}) {
    EXPECT_NE(html.find(std::string("<th class=\"k-") + kind + "\">"), std::string::npos) << kind;
    EXPECT_NE(html.find(std::string("data-kind=\"") + kind + "\""), std::string::npos) << kind;
  }
  for (const char* kind : {"vision", "maps"}) EXPECT_EQ(html.find(std::string("k-") + kind), std::string::npos) << kind;
  // The first snapshot has no gaze figure: an empty cell keeps the columns aligned.
  EXPECT_EQ(count(html, "<td class=\"k-gaze\">"), 2u);
}

TEST(SnapshotIndex, IsSelfContained) {
  const std::string html = fovea::cli::snapshotIndexHtml(records(), {"x", "run.avi", {}});
  EXPECT_EQ(html.find("http"), std::string::npos);
  EXPECT_EQ(html.find("//"), std::string::npos) << "no protocol-relative address";
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("</html>"), std::string::npos);
}

}  // namespace
