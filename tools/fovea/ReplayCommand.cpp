// fovea replay: feed a recorded log back through a pipeline, so that any module can be re-run on
// recorded data, and optionally compare the pipeline's outputs with the recorded ones.
#include <fstream>
#include <iostream>
#include <set>

#include "Cli.h"
#include "SimulatorPlatform.h"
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
    LogReader reader = [&] {
      try {
        return LogReader(o->file);
      } catch (const std::runtime_error& e) {
        throw InputError(e.what());
      }
    }();
    LogFrame frame;
    const bool any = reader.next(frame);
    if (!any) throw InputError(reader.problem().empty() ? o->file + ": the log has no frames" : reader.problem());

    const auto config = loadConfig(o->config, pipelineSchema());
    auto registry = makeRegistry(&config);
    std::set<std::string> computed;
    for (const auto& [rep, module] : config.providers)
      if (module.node.Scalar() != "off") computed.insert(rep);

    const PlatformSpec simulator = simulatorPlatformSpec();
    PlatformSpec platform;
    platform.restrictedTo = simulator.restrictedTo;
    std::vector<std::string> fed;
    for (const auto& e : frame.entries) {
      if (computed.count(e.name)) continue;
      const TypeOps* type = nullptr;
      for (const auto& d : simulator.provides)
        if (d.type->name == e.type) type = d.type;
      if (!type) type = registry->findType(e.type);
      if (!type) throw InputError(o->file + ": no loaded module knows the type '" + e.type + "' of '" + e.name + "'");
      platform.provides.push_back({e.name, type});
      fed.push_back(e.name);
    }
    Pipeline pipeline(config, *registry, platform);
    std::unique_ptr<LogWriter> rerecord;
    std::vector<std::string> names;
    for (const auto& e : frame.entries) names.push_back(e.name);
    if (!o->log.empty()) rerecord = std::make_unique<LogWriter>(o->log);

    std::uint64_t frames = 0;
    std::uint64_t compared = 0;
    do {
      for (const auto& e : frame.entries) {
        if (computed.count(e.name)) continue;
        Blackboard::Entry* target = pipeline.blackboard().find(e.name);
        if (!target) throw InputError(o->file + ": frame of cycle " + std::to_string(frame.cycle) + " has '" + e.name + "', the first frame had not");
        try {
          restore(e, *target);
        } catch (const std::runtime_error& error) {
          throw InputError(o->file + ": cycle " + std::to_string(frame.cycle) + ": " + error.what());
        }
      }
      pipeline.runCycle();
      if (o->compare) {
        for (const auto& e : frame.entries) {
          if (!computed.count(e.name)) continue;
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
      if (rerecord) rerecord->write(frame.cycle, pipeline.blackboard(), names);
      ++frames;
    } while (reader.next(frame));

    printTimingTable(pipeline, std::cout);
    nlohmann::json summary = timingJson(pipeline);
    summary["metrics"] = metricsOf(pipeline);
    std::cout << "replayed " << frames << " frames; fed from the log: " << join(fed, ", ") << "\n";
    if (o->compare) std::cout << "compared " << compared << " recorded outputs: all identical\n";
    if (!o->out.empty()) {
      std::filesystem::create_directories(o->out);
      std::ofstream(std::filesystem::path(o->out) / "summary.json") << summary.dump(2) << "\n";
    }
    if (!reader.problem().empty()) throw InputError(reader.problem());
  });
}

}  // namespace fovea::cli
