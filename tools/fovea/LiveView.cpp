#include "LiveView.h"

#include <sys/resource.h>
#include <unistd.h>

#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>

#include "BlackboardCopy.h"
#include "Figures.h"
#include "GazeFigures.h"
#include "fovea/Statistics.h"
#include "representations/modeling/BallModel.h"
#include "representations/modeling/ObstacleList.h"
#include "representations/modeling/RobotPose.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/GroundTruth.h"

namespace fovea::cli {

namespace {

/// s between frames while running: a page redraws about ten times a second, and drawing and
/// encoding a frame takes a few tens of milliseconds of the viewer's thread.
constexpr std::int64_t kFrameInterval = 100'000'000;  // ns
/// px per m of the whole-field figures: half the --snapshots scale, so that a frame of six
/// figures encodes in a few tens of milliseconds and fits a browser window two abreast.
constexpr double kViewScale = 50.0;
/// zlib level 1: the figures are flat colours and compress well even at the fastest level.
const std::vector<int> kPngOptions = {cv::IMWRITE_PNG_COMPRESSION, 1};
constexpr auto kPausedPoll = std::chrono::milliseconds(100);

template <class T>
const T* entry(const BlackboardCopy& copy, const std::string& name, bool needsProvider) {
  const Blackboard::Entry* e = copy.blackboard().find(name);
  if (!e || e->type->name != RepresentationTraits<T>::name) return nullptr;
  if (needsProvider && copy.providerOf(name).empty()) return nullptr;
  return static_cast<const T*>(e->data.get());
}

nlohmann::json metricsOf(const BlackboardCopy& copy) {
  const Blackboard::Entry* e = copy.blackboard().find("EvaluationMetrics");
  if (!e || copy.providerOf("EvaluationMetrics").empty()) return nlohmann::json::object();
  std::stringstream text;
  e->type->saveJson(e->data.get(), text);
  return nlohmann::json::parse(text.str()).at("EvaluationMetrics");
}

nlohmann::json timingOf(const Pipeline& pipeline) {
  nlohmann::json modules = nlohmann::json::array();
  for (const auto& m : pipeline.moduleTimings())
    modules.push_back({{"name", m.name}, {"mean", m.time.mean()}, {"max", m.time.max()}});
  return {{"budget", pipeline.cycleTime()},
          {"cycles", pipeline.cycles()},
          {"overruns", pipeline.overruns()},
          {"cycle", {{"mean", pipeline.cycleTimes().mean()}, {"max", pipeline.cycleTimes().max()}}},
          {"modules", modules}};
}

}  // namespace

void addViewFlags(CLI::App& command, ViewFlags& flags) {
  command
      .add_option("--bind", flags.bind,
                  "address the viewer listens on (anything but loopback is reachable from other hosts)")
      ->capture_default_str();
  command.add_flag("--allow-control", flags.allowControl,
                   "let the viewer's page change module parameters (recorded in --log)");
  command
      .add_option("--view-nice", flags.nice,
                  "niceness of the viewer's drawing thread: 19 gives the cognition cycle a shared core first, "
                  "but on a saturated machine the page then gets few frames; 0 shares the core evenly")
      ->capture_default_str()
      ->check(CLI::Range(0, 19));
}

view::ServerOptions serverOptions(const ViewFlags& flags, const std::string& port) {
  view::ServerOptions options;
  options.bind = flags.bind;
  options.allowControl = flags.allowControl;
  if (!port.empty()) {
    std::size_t used = 0;
    unsigned long number = 0;
    try {
      number = std::stoul(port, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != port.size() || number > 65535)
      throw CLI::ValidationError("--view", "port must be a number from 0 to 65535, got '" + port + "'");
    options.port = static_cast<unsigned short>(number);
  }
  return options;
}

struct LiveView::Snapshot {
  std::uint64_t cycle = 0;
  nlohmann::json header;  ///< the state's fields other than robots and metrics
  struct Robot {
    std::string name;
    std::unique_ptr<BlackboardCopy> copy;
    nlohmann::json timing;
  };
  std::vector<Robot> robots;
  std::set<int> drawn;  ///< robots whose figures go into the frame
};

LiveView::LiveView(view::ServerOptions options, std::vector<std::string> robots, std::ostream& out, int nice)
    : robots_(std::move(robots)), allowControl_(options.allowControl), nice_(nice) {
  const bool loopback = view::isLoopback(options.bind);
  options.commands = {"pause", "play", "step", "seek"};
  server_ = std::make_unique<view::ViewServer>(options);
  if (!loopback) {
    std::cerr << "warning: the viewer listens on " << options.bind
              << ", which other hosts can reach; it has no authentication"
              << (options.allowControl ? ", and --allow-control lets anyone who reaches it change parameters" : "")
              << "\n";
  }
  out_ = &out;
  out << "viewer: " << server_->url() << (allowControl_ ? " (parameter changes allowed)" : "") << std::endl;
  encoder_ = std::thread([this] { encode(); });
}

LiveView::~LiveView() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  encoder_.join();
  if (const std::uint64_t cut = server_->stalledClients()) {
    *out_ << "viewer: " << cut << (cut == 1 ? " client" : " clients") << " cut off for not reading\n";
  }
}

void LiveView::setSeekRange(std::uint64_t first, std::uint64_t last) { seekRange_ = {first, last}; }

std::optional<std::uint64_t> LiveView::afterCycle(std::uint64_t cycle, const std::vector<Pipeline*>& pipelines,
                                                  bool atEnd) {
  bool force = forceNext_;
  forceNext_ = false;
  if (step_) {
    step_ = false;
    paused_ = true;
    force = true;
  }
  auto handleAll = [&](std::chrono::milliseconds wait) -> std::optional<std::uint64_t> {
    std::optional<std::uint64_t> seek;
    for (const view::Command& c : server_->takeCommands(wait))
      if (auto target = handle(c, pipelines, atEnd)) seek = target;
    if (seek) forceNext_ = true;
    return seek;
  };
  if (auto seek = handleAll(std::chrono::milliseconds(0))) return seek;
  if (force || dirty_ || atEnd != atEnd_ || steadyNanoseconds() - lastPublish_ >= kFrameInterval)
    publish(cycle, pipelines, force || dirty_ || atEnd != atEnd_, atEnd);
  while ((paused_ || atEnd) && !step_) {
    if (auto seek = handleAll(kPausedPoll)) return seek;
    // A page that connected, picked another robot or changed the state meanwhile gets a frame
    // of this cycle.
    const bool wantsImages = server_->clients() > 0 && server_->pickedRobots() != drawn_;
    if (dirty_ || wantsImages) publish(cycle, pipelines, true, atEnd);
  }
  return std::nullopt;
}

void LiveView::publish(std::uint64_t cycle, const std::vector<Pipeline*>& pipelines, bool force, bool atEnd) {
  std::unique_lock lock(mutex_);
  if (busy_ && !force) return;  // the viewer's thread is still on the last frame: drop this one
  wake_.wait(lock, [&] { return !busy_; });
  auto snapshot = std::make_unique<Snapshot>();
  snapshot->cycle = cycle;
  const bool images = server_->clients() > 0;
  if (images) snapshot->drawn = server_->pickedRobots();
  snapshot->header = {{"cycle", cycle}, {"paused", paused_ || atEnd}, {"atEnd", atEnd}, {"control", allowControl_}};
  snapshot->header["seek"] =
      seekRange_ ? nlohmann::json{{"first", seekRange_->first}, {"last", seekRange_->second}} : nlohmann::json();
  for (std::size_t i = 0; i < pipelines.size(); ++i) {
    const bool draw = snapshot->drawn.count(static_cast<int>(i)) != 0;
    snapshot->robots.push_back(
        {robots_.at(i), std::make_unique<BlackboardCopy>(*pipelines[i], draw), timingOf(*pipelines[i])});
  }
  drawn_ = snapshot->drawn;
  pending_ = std::move(snapshot);
  busy_ = true;
  dirty_ = false;
  atEnd_ = atEnd;
  lastPublish_ = steadyNanoseconds();
  lock.unlock();
  wake_.notify_all();
}

std::optional<std::uint64_t> LiveView::handle(const view::Command& command, const std::vector<Pipeline*>& pipelines,
                                              bool atEnd) {
  const nlohmann::json& m = command.message;
  const std::string type = m.at("type");
  auto error = [&](const std::string& text) { server_->reply(command.client, {{"type", "error"}, {"message", text}}); };
  if (type == "pause") {
    paused_ = true;
    dirty_ = true;
  } else if (type == "play") {
    paused_ = false;
    dirty_ = true;
  } else if (type == "step") {
    if (atEnd) return error("step: the log has no more frames"), std::nullopt;
    if (!paused_) return error("step: pause first"), std::nullopt;
    step_ = true;
  } else if (type == "seek") {
    if (!seekRange_) return error("seek: only a log (fovea view LOG) has a time line"), std::nullopt;
    if (!m.contains("cycle") || !m["cycle"].is_number_unsigned() ||
        m["cycle"].get<std::uint64_t>() < seekRange_->first || m["cycle"].get<std::uint64_t>() > seekRange_->second) {
      error("seek: \"cycle\" must be a whole number from " + std::to_string(seekRange_->first) + " to " +
            std::to_string(seekRange_->second));
      return std::nullopt;
    }
    return m["cycle"].get<std::uint64_t>();
  } else if (type == "set") {
    std::size_t robot = 0;
    if (m.contains("robot")) {
      if (!m["robot"].is_number_unsigned() || m["robot"].get<std::size_t>() >= pipelines.size()) {
        return error("set: \"robot\" must be a robot index below " + std::to_string(pipelines.size())), std::nullopt;
      }
      robot = m["robot"].get<std::size_t>();
    }
    const std::string module = m.at("module");
    const std::string parameter = m.at("parameter");
    const std::string text = m.at("value");
    YAML::Node value;
    try {
      value = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      return error("parameter '" + module + "." + parameter + "': the value is not YAML: " + e.msg), std::nullopt;
    }
    try {
      pipelines[robot]->setParameter(module, parameter, value);
    } catch (const ConfigError& e) {
      return error(e.what()), std::nullopt;
    }
    if (robot == 0) logEntries_.push_back(logEntryOf({module, parameter, text}));
    server_->reply(command.client,
                   {{"type", "ok"}, {"message", module + "." + parameter + " = " + text + " on " + robots_[robot]}});
  }
  return std::nullopt;
}

void LiveView::encode() {
  // The viewer is best effort: where it shares a core with the cognition cycle, the cycle gets the
  // core first (at the default nice 19 against 0, a CFS weight of 15 against 1024).
  ::setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), nice_);
  for (;;) {
    std::unique_ptr<Snapshot> snapshot;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || pending_; });
      if (stop_) return;
      snapshot = std::move(pending_);
    }
    auto frame = std::make_shared<view::Frame>();
    nlohmann::json state = snapshot->header;
    state["robots"] = nlohmann::json::array();
    for (std::size_t i = 0; i < snapshot->robots.size(); ++i) {
      const Snapshot::Robot& r = snapshot->robots[i];
      const BlackboardCopy& copy = *r.copy;
      nlohmann::json robot = {{"name", r.name}, {"timing", r.timing}, {"metrics", metricsOf(copy)}};
      robot["pose"] = nullptr;
      if (const auto* pose = entry<RobotPose>(copy, "RobotPose", true)) {
        robot["pose"] = {{"x", pose->x},
                         {"y", pose->y},
                         {"theta", pose->theta},
                         {"valid", pose->valid},
                         {"validity", pose->validity}};
      }
      robot["truePose"] = nullptr;
      if (const auto* truth = entry<GroundTruth>(copy, "GroundTruth", false)) {
        robot["truePose"] = {{"x", truth->robotPose.x}, {"y", truth->robotPose.y}, {"theta", truth->robotPose.theta}};
      }
      robot["ball"] = nullptr;
      if (const auto* ball = entry<BallModel>(copy, "BallModel", true)) {
        robot["ball"] = {
            {"x", ball->position.x()}, {"y", ball->position.y()}, {"valid", ball->valid}, {"everSeen", ball->everSeen}};
      }
      robot["obstacles"] = nullptr;
      if (const auto* obstacles = entry<ObstacleList>(copy, "ObstacleList", true))
        robot["obstacles"] = obstacles->obstacles.size();
      if (i == 0) {
        if (const auto* info = entry<FrameInfo>(copy, "FrameInfo", false)) state["time"] = info->time;
        state["metrics"] = robot["metrics"];
      }
      state["robots"].push_back(std::move(robot));

      if (!snapshot->drawn.count(static_cast<int>(i))) continue;
      std::vector<Figure> figures = viewFigures(copy, snapshot->cycle, kViewScale);
      if (cv::Mat entropy = entropyFigure(copy); !entropy.empty()) figures.push_back({"EntropyMap", entropy});
      for (const Figure& f : figures) {
        std::vector<std::uint8_t> png;
        cv::imencode(".png", f.image, png, kPngOptions);
        frame->images.push_back({static_cast<int>(i), view::imageMessage(view::kPngImage, static_cast<int>(i), f.name,
                                                                         f.image.cols, f.image.rows, snapshot->cycle,
                                                                         std::string(png.begin(), png.end()))});
      }
    }
    if (!state.contains("time")) state["time"] = nullptr;
    if (!state.contains("metrics")) state["metrics"] = nlohmann::json::object();
    frame->state = state.dump();
    server_->publish(std::move(frame));
    {
      std::lock_guard lock(mutex_);
      busy_ = false;
    }
    wake_.notify_all();
  }
}

}  // namespace fovea::cli
