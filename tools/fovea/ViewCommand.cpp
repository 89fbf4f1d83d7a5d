// fovea view: a recorded log in the live viewer, played at its recorded pace, with a time slider.
#include <iostream>

#include "Cli.h"
#include "LiveView.h"
#include "LogReplay.h"

namespace fovea::cli {

void addViewCommand(CLI::App& app) {
  struct Options {
    std::string file;
    std::string config;
    std::string port;
    ViewFlags viewFlags;
  };
  auto o = std::make_shared<Options>();
  auto* cmd =
      app.add_subcommand("view", "Show a log recorded with `fovea run --log` in the live viewer (docs/viewer.md)");
  cmd->add_option("log", o->file, "log file")->required();
  cmd->add_option("--config", o->config,
                  "pipeline file (YAML) to recompute what it provides; without it, the recording alone");
  cmd->add_option("--port", o->port, "port of the viewer (default 8600; 0 picks a free port)");
  addViewFlags(*cmd, o->viewFlags);
  cmd->footer(
      "Serves until interrupted (Ctrl-C). The slider seeks to any recorded cycle: forward by replaying the frames\n"
      "in between, backward by replaying from the start, so that stateful modules see what they saw in the run.");
  cmd->callback([o] {
    std::uint64_t first = 0;
    std::uint64_t last = 0;
    {
      LogReader scan = [&] {
        try {
          return LogReader(o->file);
        } catch (const std::runtime_error& e) {
          throw InputError(e.what());
        }
      }();
      LogFrame frame;
      for (bool any = false; scan.next(frame); any = true) {
        if (!any) first = frame.cycle;
        last = frame.cycle;
      }
      if (!scan.problem().empty()) std::cerr << "warning: " << scan.problem() << "; showing the frames before it\n";
    }
    auto start = [&] {
      auto replay = std::make_unique<LogReplay>(o->file, o->config);
      replay->pipeline().setRealtime(true);
      return replay;
    };
    auto replay = start();
    LiveView view(serverOptions(o->viewFlags, o->port), {std::filesystem::path(o->file).stem().string()}, std::cout,
                  o->viewFlags.nice);
    view.setSeekRange(first, last);
    for (;;) {
      replay->runFrame();
      const std::uint64_t cycle = replay->frame().cycle;
      const auto seek = view.afterCycle(cycle, {&replay->pipeline()}, cycle == last);
      if (seek) {
        if (*seek <= cycle) {
          replay = start();
        } else {
          replay->next();
        }
        replay->pipeline().setRealtime(false);
        while (replay->frame().cycle < *seek) {
          replay->runFrame();
          replay->next();
        }
        replay->pipeline().setRealtime(true);
        continue;
      }
      if (!replay->next()) throw InputError(replay->problem());
    }
  });
}

}  // namespace fovea::cli
