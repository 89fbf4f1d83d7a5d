// fovea replay: feed a recorded log back through a pipeline, so that any module can be re-run on
// recorded data, and optionally compare the pipeline's outputs with the recorded ones.
#include <fstream>
#include <iostream>
#include <sstream>

#include "Cli.h"
#include "LogReplay.h"
#include "fovea/Log.h"
#include "fovea/Text.h"

namespace fovea::cli {

void addReplayCommand(CLI::App& app) {
  struct Options {
    std::string file;
    std::string config;
    std::string out;
    std::string log;
    bool compare = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("replay", "Run a pipeline on a log recorded with `fovea run --log`");
  cmd->add_option("log", o->file, "log file")->required();
  cmd->add_option("--config", o->config, "pipeline file (YAML)")->required();
  cmd->add_option("--out", o->out, "directory for summary.json");
  cmd->add_option("--log", o->log, "record the same representations again, from the replay");
  cmd->add_flag("--compare", o->compare,
                "compare every recorded representation that the pipeline itself provides with the recording, byte for byte");
  cmd->footer(
      "Recorded representations that the configuration provides are recomputed by their modules; all others are\n"
      "fed from the log. Switch a provider `off` in an overlay to replay its recorded output instead.\n"
      "A truncated or corrupt log is reported with the byte offset; the intact frames before it are replayed\n"
      "and the exit code is 1.");
  cmd->callback([o] {
    LogReplay replay(o->file, o->config);
    Pipeline& pipeline = replay.pipeline();
    std::unique_ptr<LogWriter> rerecord;
    if (!o->log.empty()) rerecord = std::make_unique<LogWriter>(o->log);

    std::uint64_t frames = 0;
    std::uint64_t compared = 0;
    do {
      replay.runFrame();
      const LogFrame& frame = replay.frame();
      if (o->compare) {
        for (const auto& e : frame.entries) {
          if (!replay.computed(e.name)) continue;
          const Blackboard::Entry* mine = pipeline.blackboard().find(e.name);
          std::ostringstream bytes;
          mine->type->saveBinary(mine->data.get(), bytes);
          if (bytes.str() != e.payload) {
            throw InputError(o->file + ": cycle " + std::to_string(frame.cycle) + ": '" + e.name +
                             "' differs from the recording");
          }
          ++compared;
        }
      }
      if (rerecord) rerecord->write(frame.cycle, pipeline.blackboard(), replay.recorded(), replay.changes());
      ++frames;
    } while (replay.next());

    printTimingTable(pipeline, std::cout);
    nlohmann::json summary = timingJson(pipeline);
    summary["metrics"] = metricsOf(pipeline);
    std::cout << "replayed " << frames << " frames; fed from the log: " << join(replay.fed(), ", ") << "\n";
    if (o->compare) std::cout << "compared " << compared << " recorded outputs: all identical\n";
    if (!o->out.empty()) {
      std::filesystem::create_directories(o->out);
      std::ofstream(std::filesystem::path(o->out) / "summary.json") << summary.dump(2) << "\n";
    }
    if (!replay.problem().empty()) throw InputError(replay.problem());
  });
}

}  // namespace fovea::cli
