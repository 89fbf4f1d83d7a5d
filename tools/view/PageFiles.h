#pragma once

#include <string_view>

namespace fovea::view {

/// One file of the viewer's page, compiled into the program so that a build tree and an
/// installed fovea serve the same page without finding files at run time.
struct PageFile {
  std::string_view content;
  const char* contentType;
};

/// The page file at `path` (relative to tools/view/page, e.g. "index.html"), or nullptr.
const PageFile* pageFile(std::string_view path);

}  // namespace fovea::view
