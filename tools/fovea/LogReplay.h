#pragma once

#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "fovea/Log.h"
#include "fovea/Pipeline.h"
#include "fovea/Registry.h"

namespace fovea::cli {

/// A pipeline run on a log recorded with `fovea run --log` (fovea replay, fovea view). Recorded
/// representations that the configuration provides are recomputed by their modules, all others
/// are fed from the log; recorded parameter changes are applied before the cycle they belong to.
class LogReplay {
 public:
  /// Reads the log's first frame, then loads `config` (no file: an empty pipeline that only shows
  /// the recording) and builds its pipeline. Throws InputError for a log that cannot be read, has
  /// no frames or holds a type no loaded module knows; ConfigError for the configuration.
  LogReplay(const std::filesystem::path& log, const std::filesystem::path& config);

  /// Feeds the current frame into the pipeline and runs one cycle.
  void runFrame();
  /// Reads the next frame; false at the end of the log or at a bad frame (see problem()).
  bool next();

  Pipeline& pipeline() { return *pipeline_; }
  const LogFrame& frame() const { return frame_; }
  /// Names of the recorded representations, in the order of the first frame.
  const std::vector<std::string>& recorded() const { return recorded_; }
  const std::vector<std::string>& fed() const { return fed_; }
  bool computed(const std::string& name) const { return computed_.count(name) != 0; }
  /// Why the log ended early (truncated or corrupt frame), "" after a clean end.
  const std::string& problem() const { return reader_->problem(); }
  /// The parameter changes of the current frame, as recorded.
  std::vector<LogEntry> changes() const;

 private:
  std::filesystem::path file_;
  std::unique_ptr<LogReader> reader_;
  LogFrame frame_;
  PipelineConfig config_;
  std::unique_ptr<Registry> registry_;
  std::unique_ptr<Pipeline> pipeline_;
  std::set<std::string> computed_;
  std::vector<std::string> recorded_;
  std::vector<std::string> fed_;
};

}  // namespace fovea::cli
