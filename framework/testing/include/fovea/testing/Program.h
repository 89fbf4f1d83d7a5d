#pragma once

// Running a program as a user types it (the fovea command line) and the scratch directories such
// tests write to.

#include <filesystem>
#include <string>

namespace fovea::testing {

/// A directory of its own under the system's temporary directory, removed with everything in it
/// when this object goes.
class TemporaryDirectory {
 public:
  explicit TemporaryDirectory(const std::string& tag = "fovea-test");
  ~TemporaryDirectory();
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

struct ProgramResult {
  int status = -1;  ///< exit status; -1 if the program did not exit normally
  std::string out;  ///< standard output
  std::string err;  ///< standard error
};

/// Runs `command` with /bin/sh in `directory` (the current one if empty) and captures its exit
/// status and both output streams.
ProgramResult runProgram(const std::string& command, const std::filesystem::path& directory = {});

/// The contents of a file, "" if it cannot be read.
std::string readFile(const std::filesystem::path& file);

}  // namespace fovea::testing
