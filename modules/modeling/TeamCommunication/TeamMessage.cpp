#include "TeamMessage.h"

#include <google/protobuf/util/json_util.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "robocup_humanoid.pb.h"

namespace {

namespace pb = robocup::humanoid;

void toProto(const Eigen::Vector3d& v, pb::fvec3& out) {
  out.set_x(static_cast<float>(v.x()));
  out.set_y(static_cast<float>(v.y()));
  out.set_z(static_cast<float>(v.z()));
}
// The standard's fmat3 holds column vectors.
void toProto(const Eigen::Matrix3d& m, pb::fmat3& out) {
  toProto(m.col(0), *out.mutable_x());
  toProto(m.col(1), *out.mutable_y());
  toProto(m.col(2), *out.mutable_z());
}
Eigen::Vector3d fromProto(const pb::fvec3& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Matrix3d fromProto(const pb::fmat3& m) {
  Eigen::Matrix3d out;
  out.col(0) = fromProto(m.x());
  out.col(1) = fromProto(m.y());
  out.col(2) = fromProto(m.z());
  return out;
}

bool covarianceOk(const Eigen::MatrixXd& c) { return c.allFinite() && (c.diagonal().array() >= 0.0).all(); }

std::string tooLarge(std::size_t size) {
  return "team message has " + std::to_string(size) + " bytes, more than the " + std::to_string(TeamMessage::kMaxSize) +
         "-byte limit";
}

bool parse(std::span<const std::uint8_t> bytes, pb::Message& out) {
  return out.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()));
}

constexpr const char* kNotAMessage = "not a robocup.humanoid.Message (protobuf parse failed)";

}  // namespace

std::vector<std::uint8_t> encodeTeamMessage(const TeamMessage& m) {
  pb::Message msg;
  const double seconds = std::floor(m.timestamp);
  msg.mutable_timestamp()->set_seconds(static_cast<std::int64_t>(seconds));
  msg.mutable_timestamp()->set_nanos(static_cast<std::int32_t>((m.timestamp - seconds) * 1e9));
  msg.set_state(static_cast<pb::State>(m.state));
  auto& robot = *msg.mutable_current_pose();
  robot.set_player_id(static_cast<std::uint32_t>(m.playerNumber));
  robot.set_team(static_cast<pb::Team>(m.team));
  if (m.hasPose) {
    toProto(m.pose, *robot.mutable_position());
    toProto(m.poseCovariance, *robot.mutable_covariance());
  }
  if (m.hasBall) {
    auto& ball = *msg.mutable_ball();
    toProto(Eigen::Vector3d(m.ballPosition.x(), m.ballPosition.y(), 0.0), *ball.mutable_position());
    toProto(Eigen::Vector3d(m.ballVelocity.x(), m.ballVelocity.y(), 0.0), *ball.mutable_velocity());
    Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
    c.topLeftCorner<2, 2>() = m.ballCovariance;
    toProto(c, *ball.mutable_covariance());
  }
  if (m.timeToBall >= 0.0) msg.set_time_to_ball(static_cast<float>(m.timeToBall));
  for (const TeamMessage::Other& o : m.others) {
    auto& other = *msg.add_others();
    other.set_player_id(static_cast<std::uint32_t>(o.playerNumber));
    other.set_team(static_cast<pb::Team>(o.team));
    auto& position = *other.mutable_position();
    position.set_x(static_cast<float>(o.position.x()));
    position.set_y(static_cast<float>(o.position.y()));
    // Only the (x, y) columns: proto3 leaves zero floats and the absent theta column off the wire.
    auto& covariance = *other.mutable_covariance();
    toProto(Eigen::Vector3d(o.covariance(0, 0), o.covariance(1, 0), 0.0), *covariance.mutable_x());
    toProto(Eigen::Vector3d(o.covariance(0, 1), o.covariance(1, 1), 0.0), *covariance.mutable_y());
  }
  std::vector<std::uint8_t> out(msg.ByteSizeLong());
  if (out.size() > TeamMessage::kMaxSize) throw std::length_error(tooLarge(out.size()));
  msg.SerializeToArray(out.data(), static_cast<int>(out.size()));
  return out;
}

std::vector<std::uint8_t> encodeTeamMessageWithinLimit(const TeamMessage& m, std::size_t* sentOthers) {
  TeamMessage trimmed = m;
  for (;;) {
    try {
      auto bytes = encodeTeamMessage(trimmed);
      if (sentOthers) *sentOthers = trimmed.others.size();
      return bytes;
    } catch (const std::length_error&) {
      if (trimmed.others.empty()) throw;
      trimmed.others.pop_back();
    }
  }
}

std::variant<TeamMessage, std::string> decodeTeamMessage(std::span<const std::uint8_t> bytes) {
  if (bytes.size() > TeamMessage::kMaxSize) return tooLarge(bytes.size());
  pb::Message msg;
  if (!parse(bytes, msg)) return std::string(kNotAMessage);
  if (!msg.has_current_pose()) return std::string("team message has no current_pose");
  // The range google.protobuf.Timestamp allows (years 1 to 9999); also keeps the conversion to
  // double seconds and back exact enough and free of overflow.
  const auto& stamp = msg.timestamp();
  if (stamp.seconds() < -62135596800 || stamp.seconds() > 253402300799 || stamp.nanos() < 0 ||
      stamp.nanos() > 999999999) {
    return std::string("team message has an invalid timestamp");
  }
  TeamMessage m;
  m.timestamp = static_cast<double>(msg.timestamp().seconds()) + msg.timestamp().nanos() * 1e-9;
  // proto3 enums are open: an unknown code from a newer sender reads as unknown, not as an error.
  m.state =
      msg.state() >= 0 && msg.state() <= 2 ? static_cast<TeamMessage::State>(msg.state()) : TeamMessage::State::unknown;
  const auto& robot = msg.current_pose();
  m.playerNumber = robot.player_id() > 255 ? 0 : static_cast<int>(robot.player_id());
  m.team = robot.team() >= 0 && robot.team() <= 2 ? static_cast<TeamMessage::Team>(robot.team())
                                                  : TeamMessage::Team::unknown;
  m.hasPose = robot.has_position();
  if (m.hasPose) {
    m.pose = fromProto(robot.position());
    m.poseCovariance = fromProto(robot.covariance());
    if (!m.pose.allFinite()) return std::string("team message has a non-finite current_pose.position");
    if (!covarianceOk(m.poseCovariance)) return std::string("team message has an invalid current_pose.covariance");
  }
  m.hasBall = msg.has_ball();
  if (m.hasBall) {
    const auto& ball = msg.ball();
    m.ballPosition = fromProto(ball.position()).head<2>();
    m.ballVelocity = fromProto(ball.velocity()).head<2>();
    m.ballCovariance = fromProto(ball.covariance()).topLeftCorner<2, 2>();
    if (!m.ballPosition.allFinite() || !m.ballVelocity.allFinite()) {
      return std::string("team message has a non-finite ball position or velocity");
    }
    if (!covarianceOk(m.ballCovariance)) return std::string("team message has an invalid ball.covariance");
  }
  if (msg.has_time_to_ball()) {
    if (!std::isfinite(msg.time_to_ball()) || msg.time_to_ball() < 0.0F)
      return std::string("team message has an invalid time_to_ball (must be finite and at least 0)");
    m.timeToBall = msg.time_to_ball();
  }
  m.others.reserve(static_cast<std::size_t>(msg.others_size()));
  for (int i = 0; i < msg.others_size(); ++i) {
    const pb::Robot& robot = msg.others(i);
    TeamMessage::Other o;
    o.playerNumber = robot.player_id() > 255 ? 0 : static_cast<int>(robot.player_id());
    o.team = robot.team() >= 0 && robot.team() <= 2 ? static_cast<TeamMessage::Team>(robot.team())
                                                    : TeamMessage::Team::unknown;
    // A robot without a position says nothing about where an obstacle is.
    if (!robot.has_position()) continue;
    o.position = fromProto(robot.position()).head<2>();
    o.covariance = fromProto(robot.covariance()).topLeftCorner<2, 2>();
    const std::string index = "others[" + std::to_string(i) + "]";
    if (!o.position.allFinite()) return "team message has a non-finite " + index + ".position";
    if (!covarianceOk(o.covariance)) return "team message has an invalid " + index + ".covariance";
    m.others.push_back(o);
  }
  return m;
}

std::string describeTeamMessage(const std::vector<std::uint8_t>& bytes, bool json) {
  if (bytes.size() > TeamMessage::kMaxSize) throw std::invalid_argument(tooLarge(bytes.size()));
  pb::Message msg;
  if (!parse(bytes, msg)) throw std::invalid_argument(kNotAMessage);
  if (json) {
    google::protobuf::util::JsonPrintOptions options;
    options.always_print_primitive_fields = true;
    options.preserve_proto_field_names = true;
    std::string text;
    if (!google::protobuf::util::MessageToJsonString(msg, &text, options).ok()) {
      throw std::invalid_argument("team message cannot be rendered as JSON");
    }
    // Re-indented so that both inspect commands print JSON the same way.
    return nlohmann::ordered_json::parse(text).dump(2) + "\n";
  }
  return "robocup.humanoid.Message, " + std::to_string(bytes.size()) + " bytes\n" + msg.DebugString();
}
