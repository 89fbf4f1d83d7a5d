#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace fovea::view {

/// One published cycle: the state as JSON text (what GET /api/state returns) and the images as
/// binary WebSocket messages, each made by imageMessage().
struct Frame {
  std::string state;
  struct Image {
    int robot = 0;  ///< index of the robot it shows; a client receives only its picked robot's
    std::string message;
  };
  std::vector<Image> images;
};

/// The binary message of one image (docs/viewer.md): a 16-byte little-endian header (u8 kind,
/// u8 robot, u16 name length, u32 width, u32 height, u32 cycle), the name (UTF-8), then the
/// payload (for kind 1, a PNG file).
std::string imageMessage(std::uint8_t kind, int robot, const std::string& name, int width, int height,
                         std::uint64_t cycle, const std::string& payload);
inline constexpr std::uint8_t kPngImage = 1;

/// A page's message the run acts on between cycles: a JSON object whose "type" is one of
/// ServerOptions::commands, with the id of the client that sent it (for reply()).
struct Command {
  std::uint64_t client = 0;
  nlohmann::json message;
};

struct ServerOptions {
  std::string bind = "127.0.0.1";
  unsigned short port = 8600;  ///< 0: the kernel picks a free port
  /// Whether "set" commands (parameter changes) pass; without it they get an error frame.
  bool allowControl = false;
  /// A client whose send has not completed for this long, or that has sent nothing (not even the
  /// answer to a ping) for this long, is disconnected.
  std::chrono::milliseconds stallTimeout{3000};
  /// The command types the run understands besides "set" and the server's own "robot".
  std::set<std::string> commands = {"pause", "play", "step"};
};

/// The viewer's HTTP and WebSocket server on a thread of its own. GET / and the page's files
/// (embedded in the program), GET /api/state (the newest frame's state), and /ws: every client
/// is sent the newest frame when it can take one (frames published meanwhile are dropped, so a
/// slow client only sees fewer frames and the publisher never waits); a client that does not
/// read for ServerOptions::stallTimeout is cut off. Messages from clients are checked here; a
/// malformed one gets an error frame and goes no further.
class ViewServer {
 public:
  /// Listens at once; throws std::runtime_error naming the address if it cannot.
  explicit ViewServer(ServerOptions options);
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  unsigned short port() const;
  std::string url() const;
  /// WebSocket clients connected now.
  std::size_t clients() const;
  /// Clients cut off so far for not reading.
  std::uint64_t stalledClients() const;
  /// The robots some client has picked (index 0 for a client that picked none).
  std::set<int> pickedRobots() const;

  /// Makes `frame` the newest; returns at once.
  void publish(std::shared_ptr<const Frame> frame);
  /// Commands received since the last call, oldest first; waits up to `timeout` for the first.
  std::vector<Command> takeCommands(std::chrono::milliseconds timeout = std::chrono::milliseconds(0));
  /// Sends a JSON text message to one client (dropped if it is gone or has too many unsent).
  void reply(std::uint64_t client, const nlohmann::json& message);

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// True if `address` (IPv4 or IPv6 text) is a loopback address; throws std::runtime_error if it
/// is not an address.
bool isLoopback(const std::string& address);

}  // namespace fovea::view
