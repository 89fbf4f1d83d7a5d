#pragma once

// What the viewer tests drive the viewer with: a program in the background, an HTTP GET and a
// WebSocket client (Boost.Beast, as the server), and a client that connects and never reads.

#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <filesystem>
#include <optional>
#include <regex>
#include <stdexcept>
#include <string>
#include <thread>

#include "fovea/testing/Program.h"

namespace fovea::viewtest {

namespace beast = boost::beast;
namespace net = boost::asio;
using tcp = net::ip::tcp;

/// A command run by /bin/sh in the background, its output going to files; killed (SIGTERM) when
/// this object goes unless it has exited.
class Background {
 public:
  Background(const std::string& command, const fovea::testing::TemporaryDirectory& dir, const std::string& tag)
      : out_(dir / (tag + ".out")), err_(dir / (tag + ".err")) {
    pid_ = ::fork();
    if (pid_ == 0) {
      ::setpgid(0, 0);
      const std::string line = "exec " + command + " >'" + out_.string() + "' 2>'" + err_.string() + "'";
      ::execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
  }
  ~Background() { stop(); }
  Background(const Background&) = delete;
  Background& operator=(const Background&) = delete;

  /// The first match of `pattern`'s group 1 in standard output or error, waiting up to `timeout`.
  std::string await(const std::string& pattern, std::chrono::seconds timeout = std::chrono::seconds(30),
                    bool inErr = false) {
    const std::regex re(pattern);
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      std::smatch m;
      const std::string text = fovea::testing::readFile(inErr ? err_ : out_);
      if (std::regex_search(text, m, re)) return m[1];
      if (exited()) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    throw std::runtime_error("no '" + pattern + "' in the output of the program; it wrote:\n" +
                             fovea::testing::readFile(out_) + fovea::testing::readFile(err_));
  }
  /// Waits for the program to end; its exit status, or -1 if it did not end within `timeout`.
  int wait(std::chrono::seconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      if (exited()) return status_;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return -1;
  }
  void stop() {
    if (pid_ <= 0 || exited()) return;
    ::kill(-pid_, SIGTERM);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  std::string out() const { return fovea::testing::readFile(out_); }
  std::string err() const { return fovea::testing::readFile(err_); }

 private:
  bool exited() {
    if (pid_ <= 0) return true;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) != pid_) return false;
    status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    pid_ = -1;
    return true;
  }
  std::filesystem::path out_;
  std::filesystem::path err_;
  pid_t pid_ = -1;
  int status_ = -1;
};

/// The body of GET http://127.0.0.1:port/target.
inline std::string httpGet(unsigned short port, const std::string& target) {
  net::io_context io;
  beast::tcp_stream stream(io);
  stream.expires_after(std::chrono::seconds(10));
  stream.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
  beast::http::request<beast::http::empty_body> request(beast::http::verb::get, target, 11);
  request.set(beast::http::field::host, "127.0.0.1");
  beast::http::write(stream, request);
  beast::flat_buffer buffer;
  beast::http::response<beast::http::string_body> response;
  beast::http::read(stream, buffer, response);
  return response.body();
}

/// A WebSocket client with a deadline on every read.
class WsClient {
 public:
  WsClient(unsigned short port, const std::string& target = "/ws", const std::string& host = "127.0.0.1") : ws_(io_) {
    beast::get_lowest_layer(ws_).expires_after(std::chrono::seconds(10));
    beast::get_lowest_layer(ws_).connect(tcp::endpoint(net::ip::make_address(host), port));
    ws_.handshake(host + ":" + std::to_string(port), target);
    ws_.read_message_max(64 * 1024 * 1024);
  }
  void send(const std::string& text) {
    beast::get_lowest_layer(ws_).expires_after(std::chrono::seconds(10));
    ws_.text(true);
    ws_.write(net::buffer(text));
  }
  void sendBinary(const std::string& bytes) {
    beast::get_lowest_layer(ws_).expires_after(std::chrono::seconds(10));
    ws_.binary(true);
    ws_.write(net::buffer(bytes));
  }
  struct Message {
    bool text = false;
    std::string data;
  };
  /// The next message; throws on a timeout or a closed connection.
  Message read(std::chrono::seconds timeout = std::chrono::seconds(10)) {
    beast::get_lowest_layer(ws_).expires_after(timeout);
    beast::flat_buffer buffer;
    ws_.read(buffer);
    return {ws_.got_text(), beast::buffers_to_string(buffer.data())};
  }
  /// The next text message whose "type" is `type` (states have no type: pass ""), skipping others.
  std::string readText(const std::string& type, std::chrono::seconds timeout = std::chrono::seconds(10)) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
      const Message m = read(timeout);
      if (!m.text) continue;
      const bool typed = m.data.find("\"type\"") != std::string::npos;
      if (type.empty() ? !typed : m.data.find("\"type\":\"" + type + "\"") != std::string::npos) return m.data;
    }
    throw std::runtime_error("no '" + type + "' message");
  }

 private:
  net::io_context io_;
  beast::websocket::stream<beast::tcp_stream> ws_;
};

/// A WebSocket client that completes the handshake and then never reads, with a small receive
/// buffer so that the server's sends back up soon.
class StalledClient {
 public:
  explicit StalledClient(unsigned short port) : socket_(io_) {
    socket_.open(tcp::v4());
    socket_.set_option(net::socket_base::receive_buffer_size(4096));
    socket_.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
    const std::string request =
        "GET /ws HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
        "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n";
    net::write(socket_, net::buffer(request));
  }

 private:
  net::io_context io_;
  tcp::socket socket_;
};

}  // namespace fovea::viewtest
