#include "ViewServer.h"

#include <atomic>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "PageFiles.h"

namespace fovea::view {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

/// Replies waiting for a client beyond this many are dropped: a page that sends commands faster
/// than it reads must not grow the server's memory.
constexpr std::size_t kMaxReplies = 32;
/// Largest message a page may send, bytes: commands are a few dozen.
constexpr std::size_t kMaxMessage = 64 * 1024;
constexpr auto kHttpTimeout = std::chrono::seconds(30);

void putLittle(std::string& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
}

nlohmann::json errorMessage(const std::string& text) { return {{"type", "error"}, {"message", text}}; }

}  // namespace

std::string imageMessage(std::uint8_t kind, int robot, const std::string& name, int width, int height,
                         std::uint64_t cycle, const std::string& payload) {
  std::string out;
  out.reserve(16 + name.size() + payload.size());
  putLittle(out, kind, 1);
  putLittle(out, static_cast<std::uint64_t>(robot), 1);
  putLittle(out, name.size(), 2);
  putLittle(out, static_cast<std::uint64_t>(width), 4);
  putLittle(out, static_cast<std::uint64_t>(height), 4);
  putLittle(out, cycle & 0xFFFFFFFFu, 4);
  out += name;
  out += payload;
  return out;
}

bool isLoopback(const std::string& address) {
  boost::system::error_code error;
  const auto a = net::ip::make_address(address, error);
  if (error) throw std::runtime_error("'" + address + "' is not an IP address");
  return a.is_loopback();
}

class Session;

struct ViewServer::Impl {
  ServerOptions options;
  net::io_context io;
  tcp::acceptor acceptor{io};
  std::thread thread;

  std::mutex mutex;  // guards newest, commands, picked
  std::condition_variable commandArrived;
  std::shared_ptr<const Frame> newest;
  std::vector<Command> commands;
  std::map<std::uint64_t, int> picked;  // client -> robot

  std::vector<std::weak_ptr<Session>> sessions;  // io thread only
  std::atomic<std::size_t> connected{0};
  std::atomic<std::uint64_t> stalled{0};
  std::uint64_t nextClient = 1;  // io thread only

  std::shared_ptr<const Frame> newestFrame() {
    std::lock_guard lock(mutex);
    return newest;
  }
  void accept();
  void pumpAll();
  /// Checks a client's text message; returns the error to send back, or "" if it was queued.
  std::string receive(std::uint64_t client, const std::string& text);
};

/// One WebSocket client. Lives on the io thread; sends one message at a time: queued replies
/// first, then the newest frame it has not had.
class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, ViewServer::Impl& server, std::uint64_t id)
      : ws_(std::move(socket)), server_(server), id_(id), watchdog_(ws_.get_executor()) {}

  std::uint64_t id() const { return id_; }

  void start(http::request<http::string_body> request) {
    ws_.read_message_max(kMaxMessage);
    // A client that neither reads nor answers pings is stalled however few frames the run makes:
    // Beast pings after half the idle time without data from the client and times the connection
    // out after the whole. Browsers and WebSocket libraries answer pings while they read.
    websocket::stream_base::timeout timeout = websocket::stream_base::timeout::suggested(beast::role_type::server);
    timeout.idle_timeout = server_.options.stallTimeout;
    timeout.keep_alive_pings = true;
    ws_.set_option(timeout);
    ws_.async_accept(request, [self = shared_from_this()](beast::error_code error) {
      if (error) return;
      ++self->server_.connected;
      self->open_ = true;
      self->read();
      self->watch();
      self->pump();
    });
  }

  void queueReply(std::string text) {
    if (replies_.size() >= kMaxReplies) return;
    replies_.push_back(std::move(text));
    pump();
  }

  void pump() {
    if (!open_ || writing_) return;
    if (outbox_.empty()) {
      if (!replies_.empty()) {
        outbox_.push_back({std::move(replies_.front()), true});
        replies_.pop_front();
      } else {
        auto frame = server_.newestFrame();
        if (!frame || frame == sent_) return;
        sent_ = frame;
        outbox_.push_back({frame->state, true});
        int robot = 0;
        {
          std::lock_guard lock(server_.mutex);
          auto it = server_.picked.find(id_);
          if (it != server_.picked.end()) robot = it->second;
        }
        for (const Frame::Image& image : frame->images)
          if (image.robot == robot) outbox_.push_back({image.message, false});
      }
    }
    writing_ = true;
    writeStart_ = std::chrono::steady_clock::now();
    ws_.text(outbox_.front().second);
    ws_.async_write(net::buffer(outbox_.front().first),
                    [self = shared_from_this()](beast::error_code error, std::size_t) {
                      self->writing_ = false;
                      if (error) return self->fail(error);
                      self->outbox_.pop_front();
                      self->pump();
                    });
  }

 private:
  void read() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code error, std::size_t) {
      if (error == websocket::error::message_too_big) {
        self->queueReply(errorMessage("message too large (at most 65536 bytes)").dump());
        return;  // Beast closes the connection after this error.
      }
      if (error) return self->fail(error);
      std::string reply;
      if (!self->ws_.got_text()) {
        reply = "binary messages are not understood: send JSON text";
      } else {
        reply = self->server_.receive(self->id_, beast::buffers_to_string(self->buffer_.data()));
      }
      self->buffer_.consume(self->buffer_.size());
      if (!reply.empty()) self->queueReply(errorMessage(reply).dump());
      self->read();
    });
  }

  /// Every quarter second: a send pending longer than the stall timeout cuts the client off.
  void watch() {
    watchdog_.expires_after(std::chrono::milliseconds(250));
    watchdog_.async_wait([self = shared_from_this()](beast::error_code error) {
      if (error || !self->open_) return;
      if (self->writing_ && std::chrono::steady_clock::now() - self->writeStart_ > self->server_.options.stallTimeout) {
        ++self->server_.stalled;
        self->close();
        return;
      }
      self->watch();
    });
  }

  /// Beast's idle timeout closes the socket and reports `timeout` to one pending operation only,
  /// the read or, where a frame's send is blocked by a client that does not read, the write.
  void fail(beast::error_code error) {
    if (error == beast::error::timeout) ++server_.stalled;
    close();
  }

  void close() {
    if (!open_) return;
    open_ = false;
    --server_.connected;
    {
      std::lock_guard lock(server_.mutex);
      server_.picked.erase(id_);
    }
    watchdog_.cancel();
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().shutdown(tcp::socket::shutdown_both, ignored);
    beast::get_lowest_layer(ws_).socket().close(ignored);
  }

  websocket::stream<beast::tcp_stream> ws_;
  ViewServer::Impl& server_;
  std::uint64_t id_;
  net::steady_timer watchdog_;
  beast::flat_buffer buffer_;
  bool open_ = false;
  bool writing_ = false;
  std::chrono::steady_clock::time_point writeStart_;
  std::shared_ptr<const Frame> sent_;
  std::deque<std::string> replies_;
  std::deque<std::pair<std::string, bool>> outbox_;  // message, is text
};

namespace {

/// One HTTP connection: files and /api/state, until it asks to become a WebSocket.
class HttpConnection : public std::enable_shared_from_this<HttpConnection> {
 public:
  HttpConnection(tcp::socket socket, ViewServer::Impl& server) : stream_(std::move(socket)), server_(server) {}

  void read() {
    request_ = {};
    stream_.expires_after(kHttpTimeout);
    http::async_read(stream_, buffer_, request_, [self = shared_from_this()](beast::error_code error, std::size_t) {
      if (error) return;
      self->answer();
    });
  }

 private:
  void answer() {
    if (websocket::is_upgrade(request_)) {
      if (request_.target() != "/ws") return respond(http::status::not_found, "text/plain", "WebSocket is at /ws\n");
      stream_.expires_never();
      auto session = std::make_shared<Session>(stream_.release_socket(), server_, server_.nextClient++);
      server_.sessions.push_back(session);
      session->start(std::move(request_));
      return;
    }
    if (request_.method() != http::verb::get && request_.method() != http::verb::head) {
      return respond(http::status::method_not_allowed, "text/plain", "only GET\n");
    }
    std::string target(request_.target());
    if (const auto query = target.find('?'); query != std::string::npos) target.resize(query);
    if (target == "/api/state") {
      auto frame = server_.newestFrame();
      return respond(http::status::ok, "application/json", frame ? frame->state : std::string("{}"));
    }
    if (target == "/") target = "/index.html";
    if (const PageFile* file = pageFile(target.substr(1)))
      return respond(http::status::ok, file->contentType, std::string(file->content));
    respond(http::status::not_found, "text/plain", "not found: " + target + "\n");
  }

  void respond(http::status status, const std::string& type, std::string body) {
    auto response = std::make_shared<http::response<http::string_body>>(status, request_.version());
    response->set(http::field::content_type, type);
    response->set(http::field::cache_control, "no-store");
    response->keep_alive(request_.keep_alive());
    if (request_.method() != http::verb::head) response->body() = std::move(body);
    response->prepare_payload();
    http::async_write(stream_, *response, [self = shared_from_this(), response](beast::error_code error, std::size_t) {
      if (error || !response->keep_alive()) {
        beast::error_code ignored;
        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
        return;
      }
      self->read();
    });
  }

  beast::tcp_stream stream_;
  ViewServer::Impl& server_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> request_;
};

}  // namespace

void ViewServer::Impl::accept() {
  acceptor.async_accept([this](beast::error_code error, tcp::socket socket) {
    if (error) return;  // the acceptor was closed
    std::make_shared<HttpConnection>(std::move(socket), *this)->read();
    accept();
  });
}

void ViewServer::Impl::pumpAll() {
  std::erase_if(sessions, [](const std::weak_ptr<Session>& s) { return s.expired(); });
  for (const auto& weak : sessions)
    if (auto s = weak.lock()) s->pump();
}

std::string ViewServer::Impl::receive(std::uint64_t client, const std::string& text) {
  nlohmann::json message;
  try {
    message = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error&) {
    return "malformed message: not JSON";
  }
  if (!message.is_object() || !message.contains("type") || !message["type"].is_string()) {
    return "malformed message: expected a JSON object with a string \"type\"";
  }
  const std::string type = message["type"];
  if (type == "robot") {
    if (!message.contains("robot") || !message["robot"].is_number_integer() || message["robot"].get<int>() < 0) {
      return "\"robot\" needs a robot index \"robot\" (0, 1, ...)";
    }
    std::lock_guard lock(mutex);
    picked[client] = message["robot"].get<int>();
    return "";
  }
  if (type == "set") {
    if (!options.allowControl) return "read-only viewer: parameter changes need --allow-control";
    for (const char* key : {"module", "parameter", "value"}) {
      if (!message.contains(key) || !message[key].is_string()) {
        return std::string("\"set\" needs the strings \"module\", \"parameter\" and \"value\" (YAML text); \"") + key +
               "\" is missing or not a string";
      }
    }
  } else if (!options.commands.count(type)) {
    std::string known = "robot";
    for (const auto& c : options.commands) known += ", " + c;
    if (options.allowControl) known += ", set";
    return "unknown message type '" + type + "' (known: " + known + ")";
  }
  {
    std::lock_guard lock(mutex);
    commands.push_back({client, std::move(message)});
  }
  commandArrived.notify_all();
  return "";
}

ViewServer::ViewServer(ServerOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  const ServerOptions& o = impl_->options;
  boost::system::error_code error;
  const auto address = net::ip::make_address(o.bind, error);
  if (error) throw std::runtime_error("--bind " + o.bind + ": not an IP address");
  const tcp::endpoint endpoint(address, o.port);
  auto fail = [&](const char* what) {
    throw std::runtime_error("cannot " + std::string(what) + " " + o.bind + ":" + std::to_string(o.port) + ": " +
                             error.message());
  };
  impl_->acceptor.open(endpoint.protocol(), error);
  if (error) fail("open");
  impl_->acceptor.set_option(net::socket_base::reuse_address(true), error);
  impl_->acceptor.bind(endpoint, error);
  if (error) fail("listen on");
  impl_->acceptor.listen(net::socket_base::max_listen_connections, error);
  if (error) fail("listen on");
  impl_->accept();
  impl_->thread = std::thread([impl = impl_.get()] { impl->io.run(); });
}

ViewServer::~ViewServer() {
  impl_->io.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

unsigned short ViewServer::port() const { return impl_->acceptor.local_endpoint().port(); }

std::string ViewServer::url() const {
  const auto address = impl_->acceptor.local_endpoint().address();
  const std::string host = address.is_v6() ? "[" + address.to_string() + "]" : address.to_string();
  return "http://" + host + ":" + std::to_string(port()) + "/";
}

std::size_t ViewServer::clients() const { return impl_->connected.load(); }
std::uint64_t ViewServer::stalledClients() const { return impl_->stalled.load(); }

std::set<int> ViewServer::pickedRobots() const {
  std::set<int> robots;
  std::lock_guard lock(impl_->mutex);
  for (const auto& [client, robot] : impl_->picked) robots.insert(robot);
  if (impl_->connected.load() > impl_->picked.size()) robots.insert(0);
  return robots;
}

void ViewServer::publish(std::shared_ptr<const Frame> frame) {
  {
    std::lock_guard lock(impl_->mutex);
    impl_->newest = std::move(frame);
  }
  net::post(impl_->io, [impl = impl_.get()] { impl->pumpAll(); });
}

std::vector<Command> ViewServer::takeCommands(std::chrono::milliseconds timeout) {
  std::unique_lock lock(impl_->mutex);
  if (impl_->commands.empty() && timeout.count() > 0) {
    impl_->commandArrived.wait_for(lock, timeout, [&] { return !impl_->commands.empty(); });
  }
  return std::exchange(impl_->commands, {});
}

void ViewServer::reply(std::uint64_t client, const nlohmann::json& message) {
  net::post(impl_->io, [impl = impl_.get(), client, text = message.dump()] {
    for (const auto& weak : impl->sessions)
      if (auto s = weak.lock(); s && s->id() == client) s->queueReply(text);
  });
}

}  // namespace fovea::view
