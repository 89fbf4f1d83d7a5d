#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "fovea/Blackboard.h"

namespace fovea {

/// One representation as recorded: its blackboard name, type name and version, and its cereal
/// binary serialisation.
struct LogEntry {
  std::string name;
  std::string type;
  std::uint32_t version = 0;
  std::string payload;
};

/// The recorded representations of one cycle.
struct LogFrame {
  std::uint64_t cycle = 0;
  std::vector<LogEntry> entries;
};

/// A module parameter changed while the run was recorded (the viewer's --allow-control), kept in
/// the frame of the first cycle that ran with it as an entry named kParameterChange whose payload
/// is the change as a YAML map; a replay applies it before running that cycle.
struct ParameterChange {
  std::string module;
  std::string parameter;
  std::string value;  ///< YAML text
};
inline constexpr const char* kParameterChange = "@parameter";
LogEntry logEntryOf(const ParameterChange& change);
/// The change an entry records, or nothing if it is a representation. Throws std::runtime_error
/// for a kParameterChange entry that does not parse.
std::optional<ParameterChange> parameterChangeOf(const LogEntry& entry);

/// Writes a log: representations of one pipeline, cycle by cycle. The format (docs/log-format.md):
///   file:  "FOVEALOG" (8 bytes), u32 format version
///   frame: "FRM1" (4 bytes), u64 cycle, u64 size of the entry block, the entry block, u32 CRC-32
///          of the entry block
///   entry: u32 name length, name, u32 type length, type, u32 type version, u64 payload length,
///          payload (cereal binary)
/// All integers little-endian. Frames are flushed as written, so a crash loses at most one frame.
class LogWriter {
 public:
  static constexpr std::uint32_t kFormatVersion = 1;
  explicit LogWriter(const std::filesystem::path& file);
  /// Records the named entries of the blackboard (names that are absent are an error).
  /// `notes` (parameter changes) follow the representations in the frame.
  void write(std::uint64_t cycle, const Blackboard& blackboard, const std::vector<std::string>& names,
             const std::vector<LogEntry>& notes = {});
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::ofstream out_;
};

/// Reads a log frame by frame. A truncated or corrupt frame ends the log: next() returns false
/// and problem() says what is wrong and at which byte offset; the frames before it are intact.
class LogReader {
 public:
  /// Throws std::runtime_error if the file cannot be opened or is not a fovea log.
  explicit LogReader(const std::filesystem::path& file);
  bool next(LogFrame& frame);
  /// Empty after a clean end of file, else e.g. "truncated frame at byte 1234".
  const std::string& problem() const { return problem_; }
  std::uint64_t framesRead() const { return frames_; }

 private:
  bool fail(std::uint64_t offset, const std::string& what);
  std::filesystem::path file_;
  std::ifstream in_;
  std::string problem_;
  std::uint64_t frames_ = 0;
};

/// Loads a recorded entry into a blackboard entry of the same type; throws std::runtime_error
/// naming the entry on a type or version mismatch or a payload that does not parse.
void restore(const LogEntry& entry, Blackboard::Entry& target);

}  // namespace fovea
