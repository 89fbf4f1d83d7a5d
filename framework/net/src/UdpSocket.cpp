#include "fovea/net/UdpSocket.h"

#include <arpa/inet.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace fovea {

UdpEndpoint UdpEndpoint::parse(const std::string& what, const std::string& text, int port) {
  if (port < 0 || port > 65535) throw std::invalid_argument(what + " port " + std::to_string(port) + " is not in 0-65535");
  UdpEndpoint e;
  e.address.sin_family = AF_INET;
  e.address.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::inet_pton(AF_INET, text.c_str(), &e.address.sin_addr) != 1) {
    throw std::invalid_argument(what + " '" + text + "' is not an IPv4 address");
  }
  return e;
}

std::string UdpEndpoint::str() const {
  char text[INET_ADDRSTRLEN] = {};
  ::inet_ntop(AF_INET, &address.sin_addr, text, sizeof text);
  return std::string(text) + ":" + std::to_string(ntohs(address.sin_port));
}

UdpSocket::UdpSocket(const UdpEndpoint& local, bool broadcast) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::invalid_argument(std::string("cannot open a UDP socket: ") + std::strerror(errno));
  const int on = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEPORT, &on, sizeof on);
  if (broadcast) ::setsockopt(fd_, SOL_SOCKET, SO_BROADCAST, &on, sizeof on);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local.address), sizeof local.address) != 0) {
    const std::string reason = std::strerror(errno);
    ::close(fd_);
    throw std::invalid_argument("cannot bind UDP " + local.str() + ": " + reason);
  }
}

UdpSocket::~UdpSocket() { ::close(fd_); }

std::optional<std::size_t> UdpSocket::receive(std::uint8_t* buffer, std::size_t capacity, UdpEndpoint* from) {
  sockaddr_in sender{};
  socklen_t length = sizeof sender;
  const ssize_t n = ::recvfrom(fd_, buffer, capacity, MSG_TRUNC, reinterpret_cast<sockaddr*>(&sender), &length);
  if (n < 0) return std::nullopt;  // EAGAIN when drained; other errors are transient for UDP
  if (from) from->address = sender;
  return static_cast<std::size_t>(n);
}

bool UdpSocket::send(const UdpEndpoint& to, const std::uint8_t* bytes, std::size_t size) {
  return ::sendto(fd_, bytes, size, 0, reinterpret_cast<const sockaddr*>(&to.address), sizeof to.address) ==
         static_cast<ssize_t>(size);
}

}  // namespace fovea
