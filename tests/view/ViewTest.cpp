// `fovea run --view` and `fovea view` end to end: the server, its frames and its answers.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "ViewClient.h"
#include "fovea/Log.h"

namespace {

using fovea::testing::TemporaryDirectory;
using fovea::viewtest::Background;
using fovea::viewtest::httpGet;
using fovea::viewtest::WsClient;
using nlohmann::json;

const std::string kFovea = FOVEA_EXECUTABLE;
/// The Fig. 2 scene's full pipeline with its three cognition robots, paced in real time so that
/// a test has time to talk to it.
const std::string kLive = kFovea + " run configs/paper.yaml --realtime --cycles 1800 --view 0";

unsigned short portOf(Background& run) {
  return static_cast<unsigned short>(std::stoi(run.await(R"(viewer: http://127\.0\.0\.1:(\d+)/)")));
}

json stateOf(unsigned short port) { return json::parse(httpGet(port, "/api/state")); }

/// /api/state once the run has published its first frame.
json firstState(unsigned short port) {
  for (int i = 0; i < 200; ++i) {
    json state = stateOf(port);
    if (state.contains("cycle")) return state;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  throw std::runtime_error("no state");
}

/// Listening TCP sockets on `port` from /proc/net/tcp and tcp6, as "address:port" in hex.
std::vector<std::string> listeners(unsigned short port) {
  std::vector<std::string> found;
  char hexPort[8];
  std::snprintf(hexPort, sizeof hexPort, "%04X", port);
  for (const char* table : {"/proc/net/tcp", "/proc/net/tcp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string slot, local, remote, state;
      fields >> slot >> local >> remote >> state;
      if (state == "0A" && local.size() > 5 && local.substr(local.size() - 4) == hexPort) found.push_back(local);
    }
  }
  return found;
}

TEST(View, ListensOnLoopbackOnlyByDefault) {
  TemporaryDirectory dir("fovea-view");
  Background run(kLive, dir, "run");
  const unsigned short port = portOf(run);
  // 0100007F:port is 127.0.0.1 in /proc/net/tcp's byte order; nothing on tcp6 or any other address.
  char expected[16];
  std::snprintf(expected, sizeof expected, "0100007F:%04X", port);
  EXPECT_EQ(listeners(port), std::vector<std::string>{expected});
  const fovea::testing::ProgramResult ss = fovea::testing::runProgram("ss -ltn");
  if (ss.status == 0) {
    EXPECT_NE(ss.out.find("127.0.0.1:" + std::to_string(port) + " "), std::string::npos) << ss.out;
    EXPECT_EQ(ss.out.find("0.0.0.0:" + std::to_string(port) + " "), std::string::npos) << ss.out;
  }
  EXPECT_EQ(run.err().find("warning: the viewer listens"), std::string::npos);
}

TEST(View, AnyOtherAddressIsWarnedAbout) {
  TemporaryDirectory dir("fovea-view");
  Background run(kFovea + " run configs/paper.yaml --realtime --cycles 1800 --view 0 --bind 0.0.0.0", dir, "run");
  run.await(R"(viewer: (http://0\.0\.0\.0:\d+/))");
  EXPECT_NE(run.err().find("warning: the viewer listens on 0.0.0.0, which other hosts can reach"), std::string::npos)
      << run.err();
}

TEST(View, ApiStateDescribesTheRun) {
  TemporaryDirectory dir("fovea-view");
  Background run(kLive, dir, "run");
  const unsigned short port = portOf(run);
  firstState(port);
  WsClient client(port);
  client.send(R"({"type":"pause"})");
  json state;
  for (int i = 0; i < 100; ++i) {
    state = json::parse(client.readText(""));
    if (state["paused"]) break;
  }
  ASSERT_TRUE(state["paused"]);
  // Paused: the run stands still and /api/state reports the same cycle as the page.
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  const json api = stateOf(port);
  EXPECT_EQ(api["cycle"], state["cycle"]);
  EXPECT_EQ(stateOf(port)["cycle"], state["cycle"]);
  // FrameInfo's time of that cycle.
  EXPECT_NEAR(api["time"].get<double>(), api["cycle"].get<double>() * 0.033, 1e-9);
  // The Fig. 2 scene's cognition robots, each with the pipeline's modules timed, the
  // self-localization close to the truth from the placed start, and the ball filter's estimate.
  ASSERT_EQ(api["robots"].size(), 3u);
  std::vector<std::string> names;
  for (const json& r : api["robots"]) names.push_back(r["name"]);
  EXPECT_EQ(names, (std::vector<std::string>{"self", "keeper", "defender"}));
  const json& self = api["robots"][0];
  EXPECT_EQ(self["timing"]["modules"].size(), 21u);  // the modules of configs/paper.yaml
  EXPECT_EQ(self["timing"]["cycles"], api["cycle"].get<std::uint64_t>() + 1);
  EXPECT_DOUBLE_EQ(self["timing"]["budget"], 0.033);
  const double dx = self["pose"]["x"].get<double>() - self["truePose"]["x"].get<double>();
  const double dy = self["pose"]["y"].get<double>() - self["truePose"]["y"].get<double>();
  EXPECT_LT(std::hypot(dx, dy), 0.3);
  EXPECT_TRUE(self["ball"].contains("valid"));
  EXPECT_TRUE(api["metrics"].contains("cycles"));
  EXPECT_EQ(api["metrics"], self["metrics"]);
  EXPECT_FALSE(api["control"]);
  EXPECT_TRUE(api["seek"].is_null());
}

TEST(View, FramesCarryTheFiguresOfThePickedRobot) {
  TemporaryDirectory dir("fovea-view");
  Background run(kLive, dir, "run");
  const unsigned short port = portOf(run);
  WsClient client(port);
  auto figures = [&](int robot) {
    std::set<std::string> names;
    for (int i = 0; i < 400 && names.size() < 8; ++i) {
      const WsClient::Message m = client.read();
      if (m.text) continue;
      // The 16-byte header: kind, robot, name length, width, height, cycle.
      EXPECT_EQ(m.data[0], 1);
      if (m.data[1] != robot) continue;
      const std::size_t length = static_cast<unsigned char>(m.data[2]) | static_cast<unsigned char>(m.data[3]) << 8;
      EXPECT_EQ(m.data.substr(16 + length, 8), std::string("\x89PNG\r\n\x1a\n"));
      names.insert(m.data.substr(16, length));
    }
    return names;
  };
  const std::set<std::string> all = {
      "camera",      "vision",    "top", "VisionObstacleLayer", "StaticObstacleLayer", "TeammateObstacleLayer",
      "ObstacleMap", "EntropyMap"};
  EXPECT_EQ(figures(0), all);
  client.send(R"({"type":"robot","robot":2})");
  EXPECT_EQ(figures(2), all);
}

TEST(View, MalformedMessagesGetAnErrorFrameAndNothingElse) {
  TemporaryDirectory dir("fovea-view");
  Background run(kLive, dir, "run");
  const unsigned short port = portOf(run);
  WsClient client(port);
  const std::pair<std::string, std::string> cases[] = {
      {"not json", "malformed message: not JSON"},
      {"[1, 2]", "malformed message: expected a JSON object with a string \"type\""},
      {R"({"type": 3})", "malformed message: expected a JSON object with a string \"type\""},
      {R"({"type":"fly"})", "unknown message type 'fly' (known: robot, pause, play, seek, step)"},
      {R"({"type":"robot","robot":"x"})", "\"robot\" needs a robot index \"robot\" (0, 1, ...)"},
      {R"({"type":"seek","cycle":3})", "seek: only a log (fovea view LOG) has a time line"},
      {R"({"type":"step"})", "step: pause first"},
      {R"({"type":"set","module":"ObstacleMapFusion","parameter":"minCells","value":"2"})",
       "read-only viewer: parameter changes need --allow-control"},
  };
  for (const auto& [message, error] : cases) {
    client.send(message);
    EXPECT_EQ(json::parse(client.readText("error")), (json{{"type", "error"}, {"message", error}})) << message;
  }
  client.sendBinary("\x01\x02");
  EXPECT_EQ(json::parse(client.readText("error"))["message"], "binary messages are not understood: send JSON text");
  // The run goes on, not paused, and the connection still gets frames.
  const json before = json::parse(client.readText(""));
  const json after = json::parse(client.readText(""));
  EXPECT_FALSE(after["paused"]);
  EXPECT_GT(after["cycle"], before["cycle"]);
}

TEST(View, ParameterChangesAreValidatedAsInYamlAndLogged) {
  TemporaryDirectory dir("fovea-view");
  const std::string log = (dir / "run.log").string();
  Background run(kFovea + " run configs/paper.yaml --realtime --cycles 90 --view 0 --allow-control --log " + log, dir,
                 "run");
  const unsigned short port = portOf(run);
  WsClient client(port);
  // The same value in a configuration overlay: `fovea check` says what is wrong with it.
  std::ofstream(dir / "bad.yaml") << "extends: " << std::filesystem::absolute("configs/paper.yaml").string()
                                  << "\nparameters:\n  ObstacleMapFusion: {obstacleThreshold: 1.5}\n";
  const auto check = fovea::testing::runProgram(kFovea + " check " + (dir / "bad.yaml").string());
  ASSERT_NE(check.status, 0);
  const std::string expected = "parameter 'ObstacleMapFusion.obstacleThreshold' value 1.5 is out of range [0.5, 1]";
  ASSERT_NE(check.err.find(expected), std::string::npos) << check.err;

  const std::pair<std::string, std::string> refused[] = {
      {R"({"type":"set","module":"ObstacleMapFusion","parameter":"obstacleThreshold","value":"1.5"})", expected},
      {R"({"type":"set","module":"ObstacleMapFusion","parameter":"obstacleThreshold","value":"high"})",
       "parameter 'ObstacleMapFusion.obstacleThreshold' expects a finite number, got 'high'"},
      {R"({"type":"set","module":"ObstacleMapFusion","parameter":"obstacleTreshold","value":"0.7"})",
       "unknown parameter 'obstacleTreshold' of module 'ObstacleMapFusion' (did you mean 'obstacleThreshold'?)"},
      {R"({"type":"set","module":"ObstacleMapFushion","parameter":"minCells","value":"2"})",
       "parameters for unknown module 'ObstacleMapFushion' (did you mean 'ObstacleMapFusion'?)"},
  };
  for (const auto& [message, error] : refused) {
    client.send(message);
    EXPECT_EQ(json::parse(client.readText("error"))["message"], error) << message;
  }
  client.send(R"({"type":"set","module":"ObstacleMapFusion","parameter":"obstacleThreshold","value":"0.75"})");
  EXPECT_EQ(json::parse(client.readText("ok"))["message"], "ObstacleMapFusion.obstacleThreshold = 0.75 on self");
  ASSERT_EQ(run.wait(std::chrono::seconds(60)), 0) << run.err();

  // Exactly one change in the log, in one frame, as the YAML the page sent.
  fovea::LogReader reader(log);
  fovea::LogFrame frame;
  int changes = 0;
  while (reader.next(frame)) {
    for (const fovea::LogEntry& e : frame.entries) {
      if (auto change = fovea::parameterChangeOf(e)) {
        ++changes;
        EXPECT_EQ(change->module, "ObstacleMapFusion");
        EXPECT_EQ(change->parameter, "obstacleThreshold");
        EXPECT_EQ(change->value, "0.75");
      }
    }
  }
  EXPECT_EQ(changes, 1);
}

TEST(View, AStalledClientIsCutOffAndTheRunGoesOn) {
  // The stalled client never reads, so it never answers the server's pings: it is cut off after
  // the stall timeout however few frames the run makes (under the sanitizers, a handful).
  TemporaryDirectory dir("fovea-view");
  // --view-nice 0: the reader must get frames even where the test shares the machine's cores.
  Background run(kFovea + " run configs/paper.yaml --realtime --cycles 330 --view 0 --view-nice 0", dir, "run");
  const unsigned short port = portOf(run);
  fovea::viewtest::StalledClient stalled(port);
  {
    WsClient reader(port);
    // The reading client keeps getting newer frames while the other one stalls.
    std::uint64_t last = 0;
    int frames = 0;
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(8);
    while (std::chrono::steady_clock::now() < end) {
      const json state = json::parse(reader.readText(""));
      if (frames > 0) {
        EXPECT_GT(state["cycle"].get<std::uint64_t>(), last);
      }
      last = state["cycle"];
      ++frames;
    }
    // A few frames suffice: the reader stays connected for 8 s, longer than the stall timeout,
    // so answering pings keeps a reading client on however slowly the frames come.
    EXPECT_GE(frames, 3);
  }
  // 330 cycles take 11 s in Release (--realtime) and up to a minute under the sanitizers with the
  // suite running beside them (CI: more than 38 s).
  ASSERT_EQ(run.wait(std::chrono::seconds(180)), 0) << run.err();
  // One client, not two: the reader was not cut off.
  EXPECT_NE(run.out().find("viewer: 1 client cut off for not reading"), std::string::npos) << run.out();
}

}  // namespace
