// The fovea command line: list modules, check and run pipelines.
#include <iostream>

#include "Cli.h"

int main(int argc, char** argv) {
  CLI::App app{"fovea: a plugin-based cognition framework for humanoid soccer robots"};
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success; 1 invalid input (configuration, scenario, log or packet; one line on standard\n"
      "error); 2 bad command line; 3 a module failed while running.\n"
      "Plugins are searched in <dir of fovea>/../lib/fovea/plugins, then FOVEA_PLUGIN_PATH (colon-separated),\n"
      "then the configuration's pluginPath.");
  fovea::cli::addModulesCommand(app);
  fovea::cli::addCheckCommand(app);
  fovea::cli::addRunCommand(app);
  fovea::cli::addInspectCommand(app);
  fovea::cli::addExperimentCommand(app);
  fovea::cli::addReplayCommand(app);
  fovea::cli::addViewCommand(app);
  fovea::cli::addPerceiveCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return fovea::cli::kUsage;
  } catch (const fovea::ConfigError& e) {
    std::cerr << e.what() << '\n';
    return fovea::cli::kInvalidInput;
  } catch (const fovea::cli::InputError& e) {
    std::cerr << e.what() << '\n';
    return fovea::cli::kInvalidInput;
  } catch (const std::exception& e) {
    std::cerr << e.what() << '\n';
    return fovea::cli::kRuntimeFailure;
  }
  return fovea::cli::kOk;
}
