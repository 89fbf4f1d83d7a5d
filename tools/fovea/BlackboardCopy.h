#pragma once

#include <map>
#include <string>

#include "fovea/Blackboard.h"
#include "fovea/Pipeline.h"

namespace fovea::cli {

/// A deep copy of a pipeline's blackboard after a cycle, with who provided each entry: what the
/// live viewer draws and reports from on its own thread while the pipeline runs on. The figures
/// read it as they read a Pipeline (blackboard(), providerOf()).
class BlackboardCopy {
 public:
  /// Copies every entry. Images (cv::Mat, which share their pixels on assignment while the
  /// platform renders into the same buffer next cycle) are cloned if `images`, else left empty.
  BlackboardCopy(const Pipeline& pipeline, bool images);

  const Blackboard& blackboard() const { return board_; }
  /// The module that provided `name` in the copied cycle, or "" (platform or nobody).
  std::string providerOf(const std::string& name) const;

 private:
  Blackboard board_;
  std::map<std::string, std::string> providers_;
};

}  // namespace fovea::cli
