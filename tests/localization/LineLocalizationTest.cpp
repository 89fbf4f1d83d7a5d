// Line-based self-localization (docs/localization.md): the line sensor model against geometry,
// maturing, and SelfLocator on synthetic LinePercepts drawn from the 2024 field's features
// (FieldFeatures.h, tested in tests/field).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "CandidatePool.h"
#include "FieldLoader.h"
#include "MirrorCheck.h"
#include "SensorModel.h"
#include "SimulatedWorld.h"
#include "SimulatorPlatform.h"
#include "fovea/math/Angle.h"
#include "fovea/math/Pose2.h"
#include "fovea/testing/Harness.h"
#include "representations/modeling/GameState.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/TeammateData.h"
#include "representations/perception/BallPercept.h"
#include "representations/perception/LandmarkPercept.h"
#include "representations/perception/LinePercept.h"
#include "representations/platform/CameraImage.h"
#include "representations/platform/FieldFeatures.h"
#include "representations/platform/HeadJointRequest.h"
#include "representations/platform/WalkRequest.h"

using Type = LineIntersection::Type;

namespace {

const FieldDimensions& field2024() {
  static const FieldDimensions field = fovea::loadField("configs/fields/kidsize-2024.yaml");
  return field;
}

/// What a robot at `pose` sees of the field model in a wedge of +-`halfAngle` rad, 0.3 to
/// `range` m ahead: the visible part of every line, every intersection with its orientation, the
/// circle if its centre is in view, the marks; positions with Gaussian noise of `sigma` m.
LinePercept synthetic(const FieldFeatures& model, const fovea::Pose2& pose, std::mt19937_64& rng, double sigma = 0.02,
                      double halfAngle = 0.7, double range = 3.5) {
  std::normal_distribution<double> noise(0.0, 1.0);
  const fovea::Pose2 inverse = pose.inverse();
  const auto visible = [&](const Eigen::Vector2d& rel) {
    return rel.norm() > 0.3 && rel.norm() < range && std::abs(std::atan2(rel.y(), rel.x())) < halfAngle;
  };
  const auto jitter = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(p.x() + sigma * noise(rng), p.y() + sigma * noise(rng));
  };
  const auto covariance = [&](const Eigen::Vector2d& p) {
    const double s = sigma * (1.0 + 0.5 * p.norm());
    return Eigen::Matrix2d(s * s * Eigen::Matrix2d::Identity());
  };
  LinePercept percept;
  for (const FieldLine& line : model.lines) {
    // The visible interval of a straight line in a convex wedge: first and last visible sample.
    std::vector<Eigen::Vector2d> seen;
    const int steps = static_cast<int>((line.to - line.from).norm() / 0.02);
    for (int k = 0; k <= steps; ++k) {
      const Eigen::Vector2d rel = inverse * (line.from + (line.to - line.from) * (k / static_cast<double>(steps)));
      if (visible(rel)) seen.push_back(rel);
    }
    if (seen.size() < 10) continue;
    LineSegment s;
    s.from = jitter(seen.front());
    s.to = jitter(seen.back());
    s.fromCovariance = covariance(s.from);
    s.toCovariance = covariance(s.to);
    percept.segments.push_back(s);
  }
  for (const FieldIntersection& x : model.intersections) {
    const Eigen::Vector2d rel = inverse * x.position;
    if (!visible(rel)) continue;
    LineIntersection i;
    i.type = x.type;
    i.position = jitter(rel);
    i.covariance = covariance(rel);
    i.orientation = fovea::normalizeAngle(x.orientation - pose.theta + 0.03 * noise(rng));
    percept.intersections.push_back(i);
  }
  const Eigen::Vector2d centre = inverse * model.circleCentre;
  if (visible(centre)) {
    percept.circle.seen = true;
    percept.circle.centre = jitter(centre);
    percept.circle.radius = model.circleRadius;
    percept.circle.covariance = covariance(centre);
  }
  return percept;
}

}  // namespace

TEST(LineLocalization, FeaturesFitTheTruePoseBetterThanAShiftedOne) {
  const FieldDimensions& field = field2024();
  self_locator::SensorModel sensor;
  sensor.setField(field);
  std::mt19937_64 rng(3);
  const fovea::Pose2 truth(2.8, 1.6, 0.4);
  const LinePercept percept = synthetic(sensor.fieldModel(), truth, rng, 0.01);
  ASSERT_GE(percept.segments.size(), 2u);
  ASSERT_GE(percept.intersections.size(), 1u);
  SelfLocatorParameters params;
  sensor.collect(LandmarkPercept{}, percept, field, params);
  const double atTruth = sensor.likelihood(truth, field, params.outlierLikelihood).second;
  EXPECT_GT(atTruth, 0.5);
  for (const fovea::Pose2& off :
       {fovea::Pose2(0.2, 0.0, 0.0), fovea::Pose2(0.0, 0.2, 0.0), fovea::Pose2(0.0, 0.0, 0.1)}) {
    EXPECT_LT(sensor.likelihood(truth * off, field, params.outlierLikelihood).second, 0.5 * atTruth);
  }
  // Every segment matches a line (or the circle) within a few sigma at the true pose.
  for (const self_locator::SegmentObservation& s : sensor.segments()) EXPECT_LT(sensor.bestMatch(truth, s).second, 9.0);
}

namespace {

/// A goal post percept at `bearing` rad and `distance` m, side unknown.
GoalPostPercept postAt(const std::string& colour, double bearing, double distance) {
  GoalPostPercept post;
  post.colour = colour;
  post.observation.bearing = bearing;
  post.observation.distance = distance;
  post.observation.position = distance * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
  post.observation.covariance = 0.01 * Eigen::Matrix2d::Identity();
  post.observation.footVisible = true;
  return post;
}

}  // namespace

TEST(LineLocalization, AFalseWhitePostDoesNotMakeTheSetLookLost) {
  // Seen in the localization-2024 experiment with the head on the ball: a white "post" 0.95 m
  // away where the field has none (by its place, a piece of the centre circle), beside segments that fit.
  // On a field whose goals are alike the post cannot tell the halves apart, so it is one
  // observation among the others: the true pose still explains the cycle (support above
  // resetLikelihood), where the post's veto made it look lost (0.05) and reset onto a pose 5 m away.
  const FieldDimensions& field = field2024();
  self_locator::SensorModel sensor;
  sensor.setField(field);
  std::mt19937_64 rng(5);
  const fovea::Pose2 truth(2.8, 1.6, 0.4);
  const LinePercept lines = synthetic(sensor.fieldModel(), truth, rng, 0.01);
  ASSERT_GE(lines.segments.size() + lines.intersections.size(), 3u);
  LandmarkPercept percept;
  percept.goalPosts.push_back(postAt("white", 0.5, 0.95));
  SelfLocatorParameters params;
  sensor.collect(percept, lines, field, params);
  ASSERT_EQ(sensor.observations().size(), 1u);
  EXPECT_GT(sensor.bestMatch(truth, sensor.observations()[0]).second, 100.0);  // no post explains it
  const double support = sensor.likelihood(truth, field, params.outlierLikelihood).second;
  EXPECT_GT(support, params.resetLikelihood);
  // Without the post the same lines explain the cycle better still.
  sensor.collect(LandmarkPercept{}, lines, field, params);
  EXPECT_GT(sensor.likelihood(truth, field, params.outlierLikelihood).second, support);
}

TEST(LineLocalization, APostOfTheWrongColourStillVetoesOnAColouredField) {
  // On the 2011 field the posts tell the halves apart and the lines do not: a post that only the
  // mirrored pose explains keeps the true pose's support at the outlier floor, however many lines fit.
  const FieldDimensions field = fovea::loadField("configs/fields/kidsize-2011.yaml");
  ASSERT_FALSE(halvesLookAlike(field));
  self_locator::SensorModel sensor;
  sensor.setField(field);
  std::mt19937_64 rng(5);
  const fovea::Pose2 truth(1.0, 0.5, 0.0);
  const LinePercept lines = synthetic(sensor.fieldModel(), truth, rng, 0.01);
  ASSERT_GE(lines.segments.size(), 2u);
  // The own goal's left post (behind the robot) seen ahead: where the opponent's right post is mirrored.
  const FieldGoal& own = field.goals[0].leftPost.x() < 0.0 ? field.goals[0] : field.goals[1];
  const fovea::Pose2 mirror = self_locator::mirrored(truth);
  const Eigen::Vector2d rel = mirror.inverse() * own.leftPost;
  LandmarkPercept percept;
  percept.goalPosts.push_back(postAt(own.colour, std::atan2(rel.y(), rel.x()), rel.norm()));
  SelfLocatorParameters params;
  sensor.collect(percept, lines, field, params);
  ASSERT_EQ(sensor.observations().size(), 1u);
  EXPECT_LT(sensor.likelihood(truth, field, params.outlierLikelihood).second, 1.5 * params.outlierLikelihood);
}

TEST(LineLocalization, AnIntersectionOfTheWrongTypeIsNotMatched) {
  const FieldDimensions& field = field2024();
  self_locator::SensorModel sensor;
  sensor.setField(field);
  const fovea::Pose2 truth(3.5, 2.5, -0.75 * std::numbers::pi);  // 0.7 m before the opponent's left corner
  // The corner (4.5, 3.0) seen where it is, once as the L it is and once reported as a T or an X.
  for (const Type type : {Type::L, Type::T, Type::X}) {
    LinePercept percept;
    LineIntersection x;
    x.type = type;
    x.position = truth.inverse() * Eigen::Vector2d(4.5, 3.0);
    x.covariance = 0.0004 * Eigen::Matrix2d::Identity();
    x.orientation = fovea::normalizeAngle(-0.75 * std::numbers::pi - truth.theta);
    percept.intersections.push_back(x);
    SelfLocatorParameters params;
    sensor.collect(LandmarkPercept{}, percept, field, params);
    ASSERT_EQ(sensor.points().size(), 1u);
    const auto [id, error] = sensor.bestMatch(truth, sensor.points()[0]);
    if (type == Type::L) {
      EXPECT_LT(error, 1.0);
      const FieldIntersection& m =
          sensor.fieldModel().intersections[static_cast<std::size_t>(id - sensor.intersectionId(0))];
      EXPECT_LT((m.position - Eigen::Vector2d(4.5, 3.0)).norm(), 1e-6);
    } else {
      // The nearest T (the goal area's, 1.5 m away) or no X at all: far outside any gate.
      EXPECT_GT(error, 100.0) << "type " << static_cast<int>(type);
    }
  }
}

TEST(LineLocalization, ACandidateFromOneObservationDoesNotMature) {
  const FieldDimensions& field = field2024();
  self_locator::SensorModel sensor;
  sensor.setField(field);
  std::mt19937_64 rng(5);
  SelfLocatorParameters params;
  Random random;
  random.seed(1);
  self_locator::CandidatePool pool;
  // Two intersections in one image: candidates made from the pair (and from each) are not mature
  // on their own, however many landmarks they were made from.
  const fovea::Pose2 truth(3.2, 2.2, 0.6);
  sensor.collect(LandmarkPercept{}, synthetic(sensor.fieldModel(), truth, rng), field, params);
  ASSERT_GE(sensor.points().size(), 2u);
  pool.mature(sensor, params);
  pool.generate(sensor, field, 0.0, random, params, truth);
  ASSERT_FALSE(pool.candidates().empty());
  for (const self_locator::Candidate& c : pool.candidates()) EXPECT_EQ(c.landmarks, 0u);
  // A later image of the same place confirms the right candidates with its landmarks, and drops
  // those that contradict it.
  sensor.collect(LandmarkPercept{}, synthetic(sensor.fieldModel(), truth, rng), field, params);
  pool.mature(sensor, params);
  int mature = 0;
  for (const self_locator::Candidate& c : pool.candidates()) {
    if (std::popcount(c.landmarks) < params.maturingLandmarks) continue;
    ++mature;
    EXPECT_LT((c.pose.translation() - truth.translation()).norm(), 0.3);
  }
  EXPECT_GT(mature, 0);
}

namespace {

/// SelfLocator alone on the simulator's platform on the 2024 localization scene, the test writing
/// LandmarkPercept (empty: white posts are left out) and a synthetic LinePercept of the true pose;
/// and, for the symmetry, the own BallPercept (the ball at `ball`, seen from the true pose), a
/// teammate's message every 0.5 s with the ball at `teammateBall` (none while empty) and `game`.
class SyntheticLineRig {
 public:
  explicit SyntheticLineRig(const std::map<std::string, YAML::Node>& parameters)
      : world_(fovea::SimulatedWorld::fromFiles("configs/scenarios/localization-2024.yaml", 1)),
        harness_("SelfLocator", parameters,
                 fovea::testing::Platform(fovea::simulatorPlatformSpec())
                     .provide<LandmarkPercept>()
                     .provide<LinePercept>()
                     .provide<BallPercept>()
                     .provide<TeammateData>()
                     .provide<GameState>()),
        model_(fieldFeatures(world_->field())) {}

  std::optional<Eigen::Vector2d> ball;
  std::optional<Eigen::Vector2d> teammateBall;
  GameState game;

  /// Carries the robot to `to`, odometry unaware.
  void kidnap(const fovea::Pose2& to) { world_->setRobotPose(0, to); }
  fovea::Pose2 truth() const { return world_->robotPose(0); }

  void step(double turnRate) {
    fovea::Blackboard& bb = harness_.blackboard();
    world_->fillInputs(0, bb);
    truth_ = world_->robotPose(0);
    bb.get<LandmarkPercept>() = LandmarkPercept{};
    bb.get<LinePercept>() = synthetic(model_, truth_, rng_);
    // Percepts of a new image every cycle (SelfLocator weighs an image's percepts once).
    bb.get<LandmarkPercept>().time = bb.get<LinePercept>().time = bb.get<CameraImage>().timestamp;
    BallPercept& own = bb.get<BallPercept>();
    own = BallPercept{};
    if (ball) {
      own.seen = true;
      own.position = truth_.inverse() * *ball;
      own.covariance = 0.01 * Eigen::Matrix2d::Identity();
    }
    const double now = world_->time();
    TeammateData& team = bb.get<TeammateData>();
    if (teammateBall && now - lastMessage_ >= 0.5) {
      lastMessage_ = now;
      TeammateData::Teammate t;
      t.playerNumber = 1;
      t.state = TeammateData::State::unpenalised;
      t.ballKnown = true;
      t.ballPosition = *teammateBall;
      t.ballCovariance = 0.01 * Eigen::Matrix2d::Identity();
      t.timeOfLastMessage = now;
      team.teammates = {t};
    }
    for (TeammateData::Teammate& t : team.teammates) t.age = now - t.timeOfLastMessage;
    bb.get<GameState>() = game;
    harness_.cycle();
    WalkRequest walk;
    walk.mode = WalkRequest::Mode::velocity;
    walk.vx = 0.15;
    walk.vtheta = turnRate;
    world_->applyRequests(0, HeadJointRequest{}, walk);
    world_->step(0.033);
  }

  const RobotPose& pose() const { return harness_.get<RobotPose>(); }
  double positionError() const { return std::hypot(pose().x - truth_.x, pose().y - truth_.y); }
  double headingError() const { return std::abs(fovea::angleDifference(pose().theta, truth_.theta)); }

 private:
  std::unique_ptr<fovea::SimulatedWorld> world_;
  fovea::testing::ModuleHarness harness_;
  FieldFeatures model_;
  fovea::Pose2 truth_;
  std::mt19937_64 rng_{11};
  double lastMessage_ = -1.0;  ///< s, the teammate's last message
};

}  // namespace

TEST(LineLocalization, SelfLocatorConvergesOnLinesFromAWrongStart) {
  // Placed 0.4 m and 0.25 rad off its true start (-3, -2, 0.588): the lines pull it in.
  SyntheticLineRig rig(
      {{"startPose", YAML::Load("[-2.7, -2.25, 0.34]")}, {"startDeviation", YAML::Load("[0.3, 0.3, 0.3]")}});
  double position = 0.0;
  double heading = 0.0;
  int n = 0;
  for (int k = 0; k < 300; ++k) {
    rig.step(0.2);
    if (k >= 150) {
      position += rig.positionError() * rig.positionError();
      heading += rig.headingError() * rig.headingError();
      ++n;
    }
  }
  EXPECT_LT(std::sqrt(position / n), 0.05);
  EXPECT_LT(std::sqrt(heading / n), 0.03);
  EXPECT_TRUE(rig.pose().valid);
}

namespace {

const Eigen::Vector2d kBall(-2.0, -0.8);  // m, in the own half: its mirror image lies 4.3 m away

/// Seconds after a kidnap onto the mirrored pose at 3 s until the estimate is back within 0.3 m
/// and 0.3 rad of the truth; `seconds` if it never is.
double mirrorRecovery(SyntheticLineRig& rig, double seconds) {
  double recovered = seconds;
  for (int k = 0; k * 0.033 < 3.0 + seconds; ++k) {
    if (k == static_cast<int>(3.0 / 0.033)) rig.kidnap(self_locator::mirrored(rig.truth()));
    rig.step(0.2);
    const double t = k * 0.033 - 3.0;
    if (t > 0.0 && recovered == seconds && rig.positionError() < 0.3 && rig.headingError() < 0.3) recovered = t;
  }
  return recovered;
}

std::map<std::string, YAML::Node> knownStart() {
  return {{"startPose", YAML::Load("[-3.0, -2.0, 0.588]")}, {"startDeviation", YAML::Load("[0.05, 0.05, 0.05]")}};
}

}  // namespace

// Carried onto its mirrored pose, the robot sees the same lines; its ball agrees with the one its
// teammate sends only mirrored, and three such messages (1.5 s) turn the estimate back.
TEST(MirrorCheck, TeammatesBallTurnsAMirroredEstimateBack) {
  SyntheticLineRig rig(knownStart());
  rig.ball = kBall;
  rig.teammateBall = kBall;
  const double recovery = mirrorRecovery(rig, 8.0);
  std::printf("mirror recovery with a teammate's ball: %.2f s\n", recovery);
  EXPECT_LT(recovery, 3.0);
  EXPECT_TRUE(rig.pose().valid);
}

// Without a teammate nothing tells the twins apart: the estimate stays mirrored (no flip from the
// lines or the own ball alone), and a robot that was never carried keeps its pose.
TEST(MirrorCheck, WithoutTeammatesNothingFlips) {
  SyntheticLineRig mirroredRig(knownStart());
  mirroredRig.ball = kBall;
  EXPECT_EQ(mirrorRecovery(mirroredRig, 8.0), 8.0);
  SyntheticLineRig tracked(knownStart());
  tracked.ball = kBall;
  for (int k = 0; k < 300; ++k) {
    tracked.step(0.2);
    ASSERT_LT(tracked.positionError(), 0.3) << "cycle " << k;
  }
}

// A teammate that agrees keeps the estimate; one message with the ball where the mirror image
// would see it (a bad message, a teammate itself mirrored) is not enough to flip, nor are two.
TEST(MirrorCheck, AgreeingTeammatesAndABadMessageDoNotFlip) {
  SyntheticLineRig rig(knownStart());
  rig.ball = kBall;
  rig.teammateBall = kBall;
  for (int k = 0; k < 450; ++k) {
    // From 5 s to 6 s the teammate sends the mirrored ball: two messages.
    rig.teammateBall = k * 0.033 >= 5.0 && k * 0.033 < 6.0 ? Eigen::Vector2d(-kBall) : kBall;
    rig.step(0.2);
    ASSERT_LT(rig.positionError(), 0.3) << "cycle " << k;
  }
}

// In the GameController's set every robot stands in its own half: an estimate started on the
// mirrored placement is turned round; without a GameController (not connected) it is not.
TEST(MirrorCheck, SetPutsTheEstimateIntoTheOwnHalf) {
  for (const bool connected : {true, false}) {
    std::map<std::string, YAML::Node> start = knownStart();
    start["startPose"] = YAML::Load("[3.0, 2.0, -2.554]");  // the true start's mirror image
    SyntheticLineRig rig(start);
    rig.game.state = GameState::State::set;
    rig.game.connected = connected;
    for (int k = 0; k < 30; ++k) rig.step(0.0);
    if (connected) {
      EXPECT_LT(rig.positionError(), 0.3);
      EXPECT_LT(rig.headingError(), 0.3);
    } else {
      EXPECT_GT(rig.positionError(), 3.0);
    }
  }
}
