#pragma once

#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace fovea {

/// An IPv4 address and port.
struct UdpEndpoint {
  sockaddr_in address{};
  /// Parses a dotted IPv4 address; throws std::invalid_argument naming `what` if it is not one.
  static UdpEndpoint parse(const std::string& what, const std::string& text, int port);
  std::string str() const;
};

/// A non-blocking IPv4 UDP socket for the robot's own protocols (team messages, GameController).
/// SO_REUSEADDR and SO_REUSEPORT are set because every robot of a simulation binds the same port
/// on one host; with `broadcast`, SO_BROADCAST too. Closed on destruction.
class UdpSocket {
 public:
  /// Binds; throws std::invalid_argument with the system's reason on failure.
  UdpSocket(const UdpEndpoint& local, bool broadcast);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  /// The next waiting datagram's true length (which may exceed `capacity`: the rest is cut off,
  /// so a caller detects oversized datagrams by a length above its limit), or nothing when none
  /// is waiting. `from`, if given, receives the sender.
  std::optional<std::size_t> receive(std::uint8_t* buffer, std::size_t capacity, UdpEndpoint* from = nullptr);
  /// True if the whole datagram was handed to the network.
  bool send(const UdpEndpoint& to, const std::uint8_t* bytes, std::size_t size);

 private:
  int fd_ = -1;
};

}  // namespace fovea
