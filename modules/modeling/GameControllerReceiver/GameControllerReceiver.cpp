#include <memory>
#include <stdexcept>
#include <string>

#include "GameControllerPacket.h"
#include "GameControllerPacketV12.h"
#include "GameControllerReturnPacket.h"
#include "GameControllerStateUpdate.h"
#include "fovea/Module.h"
#include "fovea/net/UdpSocket.h"
#include "representations/modeling/BallModel.h"
#include "representations/modeling/GameState.h"
#include "representations/modeling/RobotPose.h"
#include "representations/platform/FrameInfo.h"

struct GameControllerReceiverParameters {
  int teamNumber = 1;
  int playerNumber = 1;
  std::string bindAddress = "0.0.0.0";
  int port = 3838;
  int returnPort = 3939;
  double returnInterval = 1.0;  ///< s
  double timeout = 2.0;         ///< s
};

class GameControllerReceiver : public fovea::Module<GameControllerReceiverParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&GameControllerReceiver::frame_)
        .use(&GameControllerReceiver::pose_)
        .use(&GameControllerReceiver::ball_)
        .provide(&GameControllerReceiver::stateOut_);
    d.parameter("teamNumber", &Params::teamNumber, "own team number as the GameController knows it").range(0, 255);
    d.parameter("playerNumber", &Params::playerNumber, "own player number (1-based)").range(1, 20);
    d.parameter("bindAddress", &Params::bindAddress,
                "IPv4 address to receive on: 0.0.0.0 on a robot, 127.255.255.255 for loopback broadcasts");
    d.parameter("port", &Params::port, "UDP port of GameController data packets").range(1, 65535);
    d.parameter("returnPort", &Params::returnPort, "UDP port of the GameController's return packets").range(1, 65535);
    d.parameter("returnInterval", &Params::returnInterval, "time between return packets (the rules ask for 0.5-2 Hz)")
        .withUnit("s")
        .range(0.5, 2.0);
    d.parameter("timeout", &Params::timeout,
                "time without a valid packet after which the GameController counts as gone")
        .withUnit("s")
        .range(0.1, 60.0);
  }

 protected:
  void initialize() override {
    // Several robots of one simulation listen to the same broadcasts on one host.
    socket_ = std::make_unique<fovea::UdpSocket>(
        fovea::UdpEndpoint::parse("bindAddress", params.bindAddress, params.port), false);
    state_.teamNumber = params.teamNumber;
    state_.playerNumber = params.playerNumber;
  }

  void update() override {
    const double now = frame_->time;
    receive(now);
    state_.connected = state_.timeOfLastPacket >= 0.0 && now - state_.timeOfLastPacket <= params.timeout;
    if (state_.connected && (lastReturn_ < 0.0 || now - lastReturn_ >= params.returnInterval)) {
      sendReturn();
      lastReturn_ = now;
    }
    *stateOut_ = state_;
  }

 private:
  fovea::In<FrameInfo> frame_;
  fovea::In<RobotPose> pose_;
  fovea::In<BallModel> ball_;
  fovea::Out<GameState> stateOut_;

  // The GameController sends at most 5 Hz; a bounded drain keeps a flood from stalling the cycle.
  static constexpr int kMaxDatagramsPerCycle = 64;
  // Larger than any valid packet so that an oversized datagram is recognised by its size.
  static constexpr std::size_t kBufferSize = 2048;

  void receive(double now) {
    std::uint8_t buffer[kBufferSize];
    for (int i = 0; i < kMaxDatagramsPerCycle; ++i) {
      fovea::UdpEndpoint from;
      const auto n = socket_->receive(buffer, sizeof buffer, &from);
      if (!n) return;
      const std::size_t size = *n;
      const std::span<const std::uint8_t> bytes(buffer, std::min(size, kBufferSize));
      if (size > kBufferSize) {
        reject("GameController packet has " + std::to_string(size) +
               " bytes, expected 198 (version 19) or 688 (version 12)");
        continue;
      }
      const auto result = applyGameControllerDatagram(bytes, params.teamNumber, params.playerNumber, state_);
      if (const auto* error = std::get_if<std::string>(&result)) {
        reject(*error);
        continue;
      }
      version_ = std::get<int>(result);
      ++state_.packetsReceived;
      state_.timeOfLastPacket = now;
      gameController_ = from;
      gameController_.address.sin_port = htons(static_cast<std::uint16_t>(params.returnPort));
    }
  }

  void reject(const std::string& reason) {
    ++state_.packetsRejected;
    state_.lastRejectReason = reason;
  }

  void sendReturn() {
    if (version_ == GameControllerPacketV12::kVersion) {
      // The older GameController only wants to hear that the robot is alive.
      const auto bytes = buildGameControllerReturnPacketV2({static_cast<std::uint8_t>(params.teamNumber),
                                                            static_cast<std::uint8_t>(params.playerNumber),
                                                            GameControllerReturnPacketV2::alive});
      socket_->send(gameController_, bytes.data(), bytes.size());
      return;
    }
    const auto& pose = *pose_;
    const auto& ball = *ball_;
    GameControllerReturnPacket r;
    r.playerNumber = static_cast<std::uint8_t>(params.playerNumber);
    r.teamNumber = static_cast<std::uint8_t>(params.teamNumber);
    // The wire speaks millimetres; the blackboard metres.
    r.pose = {static_cast<float>(pose.x * 1000.0), static_cast<float>(pose.y * 1000.0), static_cast<float>(pose.theta)};
    r.ballAge = ball.everSeen ? static_cast<float>(ball.timeSinceLastSeen) : -1.0F;
    r.ball = {static_cast<float>(ball.relativePosition.x() * 1000.0),
              static_cast<float>(ball.relativePosition.y() * 1000.0)};
    const auto bytes = buildGameControllerReturnPacket(r);
    // A lost return packet is harmless; the next one follows within returnInterval.
    socket_->send(gameController_, bytes.data(), bytes.size());
  }

  std::unique_ptr<fovea::UdpSocket> socket_;
  GameState state_;
  fovea::UdpEndpoint gameController_;
  double lastReturn_ = -1.0;
  int version_ = GameControllerPacket::kVersion;  ///< of the last accepted packet; the return speaks it
};

FOVEA_MODULE(GameControllerReceiver,
             "GameController receiver over UDP: Humanoid League v19 (v4 return packets) and the older v12 (v2 returns)")
