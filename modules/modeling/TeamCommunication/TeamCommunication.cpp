// Sends the robot's pose, ball and detected obstacles as the league's standard message and keeps
// the teammates' latest messages as TeammateData.
//
// Obstacles (`others`): the ObstacleList entries the robot's own camera supports, i.e. whose
// bounding box holds a cell that VisionObstacleLayer holds as occupied (p > 0.5) and observed
// within the last `reportAge`. The message carries no time per obstacle, so a receiver takes a
// report as seen when the message came: an obstacle the camera left seconds ago (its cells still
// above 0.5 while they fade) would reach teammates as news, where it may have walked on. Obstacles
// that are only in the list through the static layer (field posts every robot knows), the
// teammate layer (teammates report themselves) or the shared layer (a teammate's report) are not
// sent back: echoing a teammate's report would keep it alive by the two robots repeating it to
// each other after the obstacle moved away. Without a VisionObstacleLayer provider every listed
// obstacle is sent. Positions are in the field frame; the covariance is the obstacle's own plus
// the sender's pose uncertainty carried to the obstacle (position block plus the heading variance
// times the squared lever arm across the line of sight). Team and player number are unknown (0):
// the vision of fovea cannot tell robots apart. Nearest obstacles go first, and the farthest are
// dropped if the message would exceed the league's 512 bytes.

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "TeamMessage.h"
#include "fovea/Module.h"
#include "fovea/net/UdpSocket.h"
#include "representations/behavior/TimeToBall.h"
#include "representations/modeling/BallModel.h"
#include "representations/modeling/GameState.h"
#include "representations/modeling/ObstacleList.h"
#include "representations/modeling/OccupancyLayer.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/TeammateData.h"
#include "representations/platform/FrameInfo.h"

struct TeamCommunicationParameters {
  int playerNumber = 1;
  int teamNumber = 1;
  int port = 0;  ///< 0: 10000 + teamNumber
  std::string bindAddress = "0.0.0.0";
  std::string destinationAddress = "255.255.255.255";
  std::string teamColour = "unknown";
  double sendInterval = 0.5;     ///< s
  double teammateTimeout = 2.0;  ///< s
  bool sendObstacles = true;
  double reportAge = 0.5;  ///< s
};

class TeamCommunication : public fovea::Module<TeamCommunicationParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&TeamCommunication::frame_)
        .use(&TeamCommunication::pose_)
        .use(&TeamCommunication::ball_)
        .use(&TeamCommunication::gameState_)
        .use(&TeamCommunication::obstacles_)
        .use(&TeamCommunication::visionLayer_, "VisionObstacleLayer")
        .use(&TeamCommunication::timeToBall_)
        .provide(&TeamCommunication::teammateData_);
    d.parameter("playerNumber", &Params::playerNumber, "own player number (1-based); own messages are ignored")
        .range(1, 20);
    d.parameter("teamNumber", &Params::teamNumber, "own team number; sets the default port").range(0, 255);
    d.parameter("port", &Params::port, "UDP port of the team's messages, 0 for 10000 + teamNumber").range(0, 65535);
    d.parameter("bindAddress", &Params::bindAddress,
                "IPv4 address to receive on: 0.0.0.0 on a robot, 127.255.255.255 for loopback broadcasts");
    d.parameter("destinationAddress", &Params::destinationAddress,
                "IPv4 address messages go to: the team network's broadcast address, 127.255.255.255 in the simulator");
    d.parameter("teamColour", &Params::teamColour,
                "own jersey colour (unknown, blue, red); messages of the other colour count as foreign");
    d.parameter("sendInterval", &Params::sendInterval, "time between own messages").withUnit("s").range(0.05, 10.0);
    d.parameter("teammateTimeout", &Params::teammateTimeout, "a teammate silent this long is dropped")
        .withUnit("s")
        .range(0.1, 60.0);
    d.parameter("sendObstacles", &Params::sendObstacles,
                "send the obstacles the own camera supports as the standard's `others`");
    d.parameter("reportAge", &Params::reportAge,
                "an obstacle is sent if the own camera observed one of its occupied cells this recently "
                "(the default: one sendInterval, what happened since the last message)")
        .withUnit("s")
        .range(0.0, 10.0);
  }

 protected:
  void initialize() override {
    if (params.teamColour == "blue") {
      colour_ = TeamMessage::Team::blue;
    } else if (params.teamColour == "red") {
      colour_ = TeamMessage::Team::red;
    } else if (params.teamColour != "unknown") {
      throw std::invalid_argument("teamColour '" + params.teamColour + "' is not one of unknown, blue, red");
    }
    const int port = params.port != 0 ? params.port : 10000 + params.teamNumber;
    destination_ = fovea::UdpEndpoint::parse("destinationAddress", params.destinationAddress, port);
    // All robots of a simulation share one host and one port; broadcasts reach every socket.
    socket_ =
        std::make_unique<fovea::UdpSocket>(fovea::UdpEndpoint::parse("bindAddress", params.bindAddress, port), true);
  }

  void update() override {
    const double now = frame_->time;
    receive(now);
    for (auto it = teammates_.begin(); it != teammates_.end();) {
      it->second.age = now - it->second.timeOfLastMessage;
      it = it->second.age > params.teammateTimeout ? teammates_.erase(it) : std::next(it);
    }
    if (lastSend_ < 0.0 || now - lastSend_ >= params.sendInterval) {
      send(now);
      lastSend_ = now;
    }
    auto& out = *teammateData_;
    out = counters_;
    out.ownPlayerNumber = params.playerNumber;
    for (const auto& [number, mate] : teammates_) out.teammates.push_back(mate);
  }

 private:
  fovea::In<FrameInfo> frame_;
  fovea::In<RobotPose> pose_;
  fovea::In<BallModel> ball_;
  fovea::In<GameState> gameState_;
  fovea::In<ObstacleList> obstacles_;
  fovea::In<OccupancyLayer> visionLayer_;
  fovea::In<TimeToBall> timeToBall_;  ///< last cycle's: the role negotiation runs after this module
  fovea::Out<TeammateData> teammateData_;

  // Bounds the work per cycle even under a flood; what is left waits for the next cycle.
  static constexpr int kMaxDatagramsPerCycle = 256;
  static constexpr int kMaxPlayerNumber = 20;  ///< the GameController's players per team

  void receive(double now) {
    // One byte more than allowed, so that MSG_TRUNC's true length tells an oversized datagram.
    std::uint8_t buffer[TeamMessage::kMaxSize + 1];
    for (int i = 0; i < kMaxDatagramsPerCycle; ++i) {
      const auto n = socket_->receive(buffer, sizeof buffer);
      if (!n) return;
      if (*n > TeamMessage::kMaxSize) {
        ++counters_.droppedOversized;
        continue;
      }
      auto result = decodeTeamMessage(std::span<const std::uint8_t>(buffer, *n));
      if (std::holds_alternative<std::string>(result)) {
        ++counters_.droppedMalformed;
        continue;
      }
      accept(std::get<TeamMessage>(result), now);
    }
  }

  void accept(const TeamMessage& m, double now) {
    if (m.playerNumber == params.playerNumber) return;  // our own broadcast, looped back
    const bool otherColour =
        colour_ != TeamMessage::Team::unknown && m.team != TeamMessage::Team::unknown && m.team != colour_;
    if (m.playerNumber < 1 || m.playerNumber > kMaxPlayerNumber || otherColour) {
      ++counters_.droppedForeign;
      return;
    }
    ++counters_.packetsReceived;
    TeammateData::Teammate& t = teammates_[m.playerNumber];
    t.playerNumber = m.playerNumber;
    t.state = static_cast<TeammateData::State>(m.state);
    t.poseKnown = m.hasPose;
    t.x = m.pose.x();
    t.y = m.pose.y();
    t.theta = m.pose.z();
    t.poseCovariance = m.poseCovariance;
    t.ballKnown = m.hasBall;
    t.ballPosition = m.ballPosition;
    t.ballVelocity = m.ballVelocity;
    t.ballCovariance = m.ballCovariance;
    t.timeOfLastMessage = now;
    t.age = 0.0;
    t.timeToBall = m.timeToBall;
    t.obstacles.clear();
    for (const TeamMessage::Other& o : m.others) {
      t.obstacles.push_back({o.playerNumber, static_cast<std::uint8_t>(o.team), o.position, o.covariance});
    }
  }

  /// Whether the own camera supports obstacle `o`: a cell of its bounding box that the vision
  /// layer holds as occupied at `now` and observed within the last reportAge.
  bool seenByOwnCamera(const Obstacle& o, double now) const {
    if (!visionLayer_.provided()) return true;
    const OccupancyLayer& layer = *visionLayer_;
    if (layer.cells.size() != layer.geometry.cellCount() || layer.cells.empty()) return false;
    const fovea::GridGeometry& grid = layer.geometry;
    const double inset = 0.25 * grid.cellSize();
    const fovea::CellIndex low = grid.clamp(grid.cellOf(o.min + Eigen::Vector2d::Constant(inset)));
    const fovea::CellIndex high = grid.clamp(grid.cellOf(o.max - Eigen::Vector2d::Constant(inset)));
    for (int row = low.y(); row <= high.y(); ++row) {
      for (int column = low.x(); column <= high.x(); ++column) {
        const std::size_t i = grid.index(column, row);
        if (now - static_cast<double>(layer.cells[i].lastObserved) <= params.reportAge &&
            layer.probability(i, now) > 0.5)
          return true;
      }
    }
    return false;
  }

  void addObstacles(TeamMessage& m, double now) const {
    if (!params.sendObstacles || !obstacles_.provided() || !m.hasPose) return;
    const Eigen::Vector2d self = m.pose.head<2>();
    const Eigen::Matrix2d poseCovariance = m.poseCovariance.topLeftCorner<2, 2>();
    const double headingVariance = std::max(0.0, m.poseCovariance(2, 2));
    for (const Obstacle& o : obstacles_->obstacles) {
      if (!o.centroid.allFinite() || !seenByOwnCamera(o, now)) continue;
      const Eigen::Vector2d lever = o.centroid - self;
      const Eigen::Vector2d across(-lever.y(), lever.x());
      TeamMessage::Other other;
      other.position = o.centroid;
      other.covariance = o.covariance + poseCovariance + headingVariance * across * across.transpose();
      m.others.push_back(other);
    }
    std::stable_sort(m.others.begin(), m.others.end(), [&](const TeamMessage::Other& a, const TeamMessage::Other& b) {
      return (a.position - self).squaredNorm() < (b.position - self).squaredNorm();
    });
  }

  void send(double now) {
    TeamMessage m;
    m.timestamp = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    m.playerNumber = params.playerNumber;
    m.team = colour_;
    if (gameState_.provided()) {
      m.state = gameState_->penalised ? TeamMessage::State::penalised : TeamMessage::State::unpenalised;
    }
    if (pose_.provided()) {
      const auto& pose = *pose_;
      m.hasPose = true;
      m.pose = {pose.x, pose.y, pose.theta};
      m.poseCovariance = pose.covariance;
    }
    if (ball_.provided() && ball_->valid) {
      const auto& ball = *ball_;
      m.hasBall = true;
      m.ballPosition = ball.position;
      m.ballVelocity = ball.velocity;
      m.ballCovariance = ball.covariance.topLeftCorner<2, 2>();
    }
    if (timeToBall_.provided() && timeToBall_->valid) m.timeToBall = timeToBall_->negotiated;
    addObstacles(m, now);
    const auto bytes = encodeTeamMessageWithinLimit(m);
    // A lost message is harmless; the next one follows within sendInterval.
    if (socket_->send(destination_, bytes.data(), bytes.size())) ++counters_.packetsSent;
  }

  std::unique_ptr<fovea::UdpSocket> socket_;
  fovea::UdpEndpoint destination_;
  TeamMessage::Team colour_ = TeamMessage::Team::unknown;
  TeammateData counters_;  ///< counters only; the teammates are kept by number in teammates_
  std::map<int, TeammateData::Teammate> teammates_;
  double lastSend_ = -1.0;
};

FOVEA_MODULE(TeamCommunication, "Standard RoboCup Humanoid team messages (protobuf) over UDP")
