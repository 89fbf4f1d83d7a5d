#pragma once

#include <CLI/CLI.hpp>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "ViewServer.h"
#include "fovea/Log.h"
#include "fovea/Pipeline.h"

namespace fovea::cli {

/// The viewer's options that `fovea run --view` and `fovea view` share.
struct ViewFlags {
  std::string bind = "127.0.0.1";
  bool allowControl = false;
  int nice = 19;  ///< niceness of the thread that draws and encodes the frames
};
/// Adds --bind, --allow-control and --view-nice to a command.
void addViewFlags(CLI::App& command, ViewFlags& flags);
/// The server's options from the flags and a port given as text ("" is the default port 8600);
/// throws CLI::ValidationError for a port that is not a number from 0 to 65535.
view::ServerOptions serverOptions(const ViewFlags& flags, const std::string& port);

/// The live viewer of a run or a log (docs/viewer.md): its server, and a thread that turns copies
/// of the pipelines' blackboards into frames (state JSON, PNG figures). The run calls afterCycle()
/// after every cycle; that copies the blackboards only when a frame is due and the previous one is
/// done, so the cycle never waits for drawing, encoding or a client.
class LiveView {
 public:
  /// Starts the server; prints its URL to `out`, and a warning to standard error when it is bound
  /// to an address other than loopback. `robots` names the pipelines afterCycle() passes.
  /// `nice`: the niceness (0-19) of the thread that draws and encodes frames.
  LiveView(view::ServerOptions options, std::vector<std::string> robots, std::ostream& out, int nice = 19);
  ~LiveView();
  LiveView(const LiveView&) = delete;
  LiveView& operator=(const LiveView&) = delete;

  /// For a log: the cycles of its first and last frame, which the page's time slider spans and
  /// "seek" commands may ask for.
  void setSeekRange(std::uint64_t first, std::uint64_t last);

  /// After a cycle of `pipelines` (one per robot, in the order of the constructor's names):
  /// applies the pages' commands, publishes a frame when one is due, and waits while the page has
  /// paused the run (or, with `atEnd`, at the end of a log). Returns a cycle a page asked to seek
  /// to (logs only).
  std::optional<std::uint64_t> afterCycle(std::uint64_t cycle, const std::vector<Pipeline*>& pipelines,
                                          bool atEnd = false);

  /// The first robot's parameter changes since the last call, for its next log frame.
  std::vector<LogEntry> takeLogEntries() { return std::exchange(logEntries_, {}); }

  view::ViewServer& server() { return *server_; }

 private:
  struct Snapshot;
  /// Hands copies of the blackboards to the viewer's thread; drops the cycle if that thread is
  /// still busy, unless `force` (the page asked for this cycle), which waits for it.
  void publish(std::uint64_t cycle, const std::vector<Pipeline*>& pipelines, bool force, bool atEnd);
  /// Applies one command; returns a seek target if it asked for one.
  std::optional<std::uint64_t> handle(const view::Command& command, const std::vector<Pipeline*>& pipelines,
                                      bool atEnd);
  void encode();

  std::vector<std::string> robots_;
  std::ostream* out_ = nullptr;
  bool allowControl_;
  int nice_;
  std::unique_ptr<view::ViewServer> server_;
  bool paused_ = false;
  bool step_ = false;  ///< run one cycle, then pause again
  std::optional<std::pair<std::uint64_t, std::uint64_t>> seekRange_;
  bool dirty_ = false;            ///< the page changed the state (paused, playing) since the last frame
  bool forceNext_ = false;        ///< publish the next cycle whatever the time (after a seek)
  bool atEnd_ = false;            ///< the last frame was published at the end of a log
  std::set<int> drawn_;           ///< robots whose figures the last frame has
  std::int64_t lastPublish_ = 0;  ///< steadyNanoseconds()
  std::vector<LogEntry> logEntries_;

  std::mutex mutex_;  // guards pending_, busy_, stop_
  std::condition_variable wake_;
  std::unique_ptr<Snapshot> pending_;
  bool busy_ = false;
  bool stop_ = false;
  std::thread encoder_;
};

}  // namespace fovea::cli
