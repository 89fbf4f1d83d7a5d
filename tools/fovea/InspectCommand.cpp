// fovea inspect: decode captured packets (raw bytes in a file) for debugging real games.
#include <fstream>
#include <iostream>
#include <iterator>

#include "Cli.h"
#include "GameControllerPacket.h"
#include "TeamMessage.h"

namespace fovea::cli {

namespace {

std::vector<std::uint8_t> readBytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file + ": cannot read file");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <class Describe>
void addPacketCommand(CLI::App* inspect, const std::string& name, const std::string& help, Describe describe) {
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto* cmd = inspect->add_subcommand(name, help);
  cmd->add_option("file", *file, "file holding the packet's raw bytes")->required();
  cmd->add_flag("--json", *json, "print as JSON");
  cmd->callback([file, json, describe] {
    try {
      std::cout << describe(readBytes(*file), *json) << "\n";
    } catch (const std::invalid_argument& e) {
      throw InputError(*file + ": " + e.what());
    }
  });
}

}  // namespace

void addInspectCommand(CLI::App& app) {
  auto* inspect = app.add_subcommand("inspect", "Decode a captured packet");
  inspect->require_subcommand(1);
  addPacketCommand(inspect, "gamecontroller",
                   "a RoboCup GameController packet ('RGme', version 19 or the Humanoid League's older 12)",
                   [](const std::vector<std::uint8_t>& b, bool json) { return describeGameControllerPacket(b, json); });
  addPacketCommand(inspect, "teammessage", "a RoboCup Humanoid League standard team message (protobuf)",
                   [](const std::vector<std::uint8_t>& b, bool json) { return describeTeamMessage(b, json); });
}

}  // namespace fovea::cli
