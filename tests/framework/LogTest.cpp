#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "TestRepresentations.h"
#include "fovea/Log.h"
#include "fovea/testing/Program.h"

namespace {

std::filesystem::path scratch(const std::string& name) {
  static const fovea::testing::TemporaryDirectory directory("fovea-log");
  return directory / name;
}

// Three frames of two entries each.
std::filesystem::path writeLog() {
  const auto file = scratch("three.log");
  fovea::Blackboard b;
  fovea::LogWriter log(file);
  for (int cycle = 0; cycle < 3; ++cycle) {
    b.add<Number>("Raw").value = cycle * 1.5;
    b.add<Text>("Message").text = "cycle " + std::to_string(cycle);
    log.write(static_cast<std::uint64_t>(cycle), b, {"Raw", "Message"});
  }
  return file;
}

std::vector<fovea::LogFrame> readAll(fovea::LogReader& reader) {
  std::vector<fovea::LogFrame> frames;
  fovea::LogFrame f;
  while (reader.next(f)) frames.push_back(f);
  return frames;
}

}  // namespace

TEST(Log, RoundTripsEveryEntryWithTypeAndVersion) {
  fovea::LogReader reader(writeLog());
  const auto frames = readAll(reader);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(reader.problem(), "");
  EXPECT_EQ(frames[2].cycle, 2u);
  ASSERT_EQ(frames[2].entries.size(), 2u);
  EXPECT_EQ(frames[2].entries[0].name, "Raw");
  EXPECT_EQ(frames[2].entries[0].type, "Number");
  EXPECT_EQ(frames[2].entries[0].version, 1u);

  fovea::Blackboard b;
  fovea::restore(frames[2].entries[0], b.add("Raw", fovea::typeOps<Number>()));
  fovea::restore(frames[2].entries[1], b.add("Message", fovea::typeOps<Text>()));
  EXPECT_EQ(b.get<Number>("Raw").value, 3.0);
  EXPECT_EQ(b.get<Text>("Message").text, "cycle 2");
}

TEST(Log, TruncatedLogKeepsItsIntactPrefixAndSaysWhere) {
  const auto file = writeLog();
  const auto size = std::filesystem::file_size(file);
  std::filesystem::resize_file(file, size - 5);
  fovea::LogReader reader(file);
  EXPECT_EQ(readAll(reader).size(), 2u);
  const auto frameSize = (size - 12) / 3;  // equal-sized frames after the 12-byte header
  EXPECT_EQ(reader.problem(), file.string() + ": truncated frame at byte " + std::to_string(12 + 2 * frameSize) +
                                  " (after 2 intact frames)");
}

TEST(Log, CorruptByteIsCaughtByTheChecksum) {
  const auto file = writeLog();
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(40);  // inside the first frame's entries
    f.put('\x7f');
  }
  fovea::LogReader reader(file);
  EXPECT_EQ(readAll(reader).size(), 0u);
  EXPECT_EQ(reader.problem(), file.string() + ": corrupt frame (checksum mismatch) at byte 12 (after 0 intact frames)");
}

TEST(Log, RejectsFilesThatAreNotLogs) {
  const auto file = scratch("not.log");
  std::ofstream(file) << "hello, world";
  try {
    fovea::LogReader reader(file);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), file.string() + ": not a fovea log (no FOVEALOG header)");
  }
  EXPECT_THROW(fovea::LogReader(scratch("absent.log")), std::runtime_error);
}

TEST(Log, RestoreRefusesAnotherTypeOrVersion) {
  fovea::LogReader reader(writeLog());
  fovea::LogFrame f;
  ASSERT_TRUE(reader.next(f));
  fovea::Blackboard b;
  try {
    fovea::restore(f.entries[0], b.add("Raw", fovea::typeOps<Text>()));
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "log entry 'Raw' is a 'Number', but the pipeline reads a 'Text'");
  }
  f.entries[0].version = 7;
  try {
    fovea::restore(f.entries[0], b.add("Number", fovea::typeOps<Number>()));
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "log entry 'Raw' has Number version 7, this fovea reads version 1");
  }
}
