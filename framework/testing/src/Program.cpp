#include "fovea/testing/Program.h"

#include <stdlib.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace fovea::testing {

TemporaryDirectory::TemporaryDirectory(const std::string& tag) {
  std::string pattern = (std::filesystem::temp_directory_path() / (tag + "-XXXXXX")).string();
  if (!::mkdtemp(pattern.data())) {
    throw std::system_error(errno, std::generic_category(), "cannot create a temporary directory " + pattern);
  }
  path_ = pattern;
}

TemporaryDirectory::~TemporaryDirectory() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

ProgramResult runProgram(const std::string& command, const std::filesystem::path& directory) {
  const TemporaryDirectory scratch("fovea-program");
  const std::string out = (scratch / "out").string();
  const std::string err = (scratch / "err").string();
  std::string line = "(" + command + ") >'" + out + "' 2>'" + err + "'";
  if (!directory.empty()) line = "cd '" + directory.string() + "' && " + line;
  const int raw = std::system(line.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, readFile(out), readFile(err)};
}

}  // namespace fovea::testing
