// Monte-Carlo self-localization with matured sensor resetting and ancestry clusters (paper V-A), on
// goal posts, poles and the field lines.
//
// Motion. Every particle moves by the cycle's odometry delta (the difference of two accumulated
// OdometryData poses) with Gaussian noise scaled as the robot file says the odometry drifts
// (RobotDescription::noise: a share of the distance walked and of the angle turned, plus heading
// noise per metre), plus a small floor per cycle: a finite particle set needs some diffusion to
// follow an odometry error its sampled noise did not happen to contain.
//
// Sensor model. Goal posts are identified by colour and side (a post of unknown side may be
// either post of its goal), poles by their bands bottom up (a partial band sequence may be any
// pole that contains it). A post or pole at bearing b and distance d is compared with what the
// particle predicts for each landmark it may be; the best one counts. The bearing and distance
// deviations come from the percept's covariance (its lateral and radial spread), widened to at
// least minBearingDeviation and minDistanceDeviation + relativeDistanceDeviation * d, because
// the percept's covariance only models the camera's angular noise, not misdetections. Percepts
// within mergeBearing of each other that may be the same landmark count once (the one with the
// better distance, identified as what both may be). The likelihood of one observation is
// outlierLikelihood + (1 - outlierLikelihood) * exp(-m^2 / 2) with m the Mahalanobis distance,
// so that one false percept cannot wipe out a correct set.
//
// Field lines (LinePercept, docs/localization.md). The line model comes from the field file
// (FieldDimensions' lines and marks, the centre circle's diameter; fieldFeatures, in
// representations/platform/FieldFeatures.h, derives the L, T and X intersections and their
// orientations). A seen segment's two ends are compared with each model
// line (their offset across it and how far they lie beyond its ends) and with the centre circle
// (a short arc may be fitted straight); an intersection with the model intersections of its type
// only (position and orientation, an X's orientation modulo a quarter turn); the circle with the
// centre mark; a mark with the nearest mark. Every line feature's covariance is its projection's
// plus minLineDeviation squared; the best match counts, with the same outlier floor. Segments
// shorter than minSegmentLength are left out. How well the set explains a cycle (the reset
// criterion) is the smaller of two geometric means, over the posts and poles and over the line
// features, so that many line features, which the mirrored pose explains as well, cannot outvote
// a post of the wrong colour; on a field whose halves look alike the posts tell the mirror apart no
// better than the lines, and one false post must not make a set look lost whose lines all fit:
// there it is the geometric mean over all observations.
//
// Sensor resetting with maturing. Every cycle with observations, a few candidate poses are
// generated from them, each generator whose features were seen equally likely: from two
// different posts or poles seen together (the heading from the direction between them, the
// position from the first), from one a pose on the circle of its measured distance with a random
// heading; from one L or T intersection taken as a random model intersection of its type (it
// carries a heading); from two intersections taken as a model pair of their types at the seen
// distance; from the centre circle with a segment through its centre (the halfway line; heading
// up to a half turn). A candidate remembers which landmarks later observations matched: every
// cycle it is checked against the observations, those within consistencyGate sigmas add their
// landmark; more than inconsistentShare of them outside, or one post or pole outside, discards it. Once later cycles
// have added maturingLandmarks different landmarks it is mature: the landmarks it was made from do not count, so a
// candidate made from two landmarks at once matures like any other. When the set stops explaining the observations (the
// smoothed mean likelihood falls below resetLikelihood), mature candidates replace the lowest-weight particles, up to
// maxResetShare of the set, each with a new ancestry id; RobotPose::resets lists them. With `maturing: false` (the
// ablation) the candidates generated this cycle enter the set at once, as plain sensor resetting does, and the pool
// keeps nothing.
//
// Symmetry. On a field whose halves look alike (goals of one colour, no poles) every candidate
// has a twin, its half turn about the centre mark, that explains the same observations. With
// symmetryFromEstimate the twin nearer last cycle's estimate is kept: the estimate goes back to
// the known start placement (startPose), as teams resolve the symmetry from where the robot was
// put on the field. What the lines cannot see decides between the twins (MirrorCheck.h): in the
// GameController's initial and set every robot stands in its own half, and during play the
// ball seen, put into the field frame by the estimate, must agree with the ball the teammates send
// (TeammateData); when it agrees only mirrored, in mirrorEvidence messages in a row, every
// particle and candidate is turned about the centre mark. The own ball is this image's percept,
// not the ball filter's, which after a kidnap keeps the ball where it was on the field. Both inputs are USES: without a
// GameController or teammates the check simply has nothing to go on.
//
// Estimate. Low-variance resampling (when the effective sample size falls below
// resampleThreshold * N) copies the ancestry id with the particle; repeated copies of one sample
// are jittered by resampleJitter / resampleHeadingJitter so that a cluster can widen to its
// posterior. The ancestry id with the largest
// total weight is the cluster the pose is taken from: its weighted mean (circular mean for theta)
// and 3x3 covariance (theta deviations wrapped around the mean), with the eigen decomposition of
// the position block. Validity is the cluster's share of the weight times how recently the set
// explained the observations (1 right after, 0 after observationTimeout seconds).
//
// Bad input: observations with a non-finite or non-positive distance, non-finite bearing or
// covariance are skipped; a non-finite odometry pose is ignored (the next finite one continues);
// an odometry jump above maxOdometryStep per cycle (a reset of the odometry frame) is not applied.

#include <Eigen/Core>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

#include "CandidatePool.h"
#include "ClusterEstimate.h"
#include "MirrorCheck.h"
#include "Particle.h"
#include "Random.h"
#include "SelfLocatorParameters.h"
#include "SensorModel.h"
#include "fovea/Module.h"
#include "fovea/math/Angle.h"
#include "fovea/math/Pose2.h"
#include "representations/modeling/GameState.h"
#include "representations/modeling/RobotPose.h"
#include "representations/modeling/TeammateData.h"
#include "representations/perception/BallPercept.h"
#include "representations/perception/LandmarkPercept.h"
#include "representations/perception/LinePercept.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FieldFeatures.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/OdometryData.h"
#include "representations/platform/RobotDescription.h"

using self_locator::Particle;

class SelfLocator : public fovea::Module<SelfLocatorParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&SelfLocator::odometry_)
        .require(&SelfLocator::percept_)
        .require(&SelfLocator::lines_)
        .require(&SelfLocator::field_)
        .require(&SelfLocator::robot_)
        .require(&SelfLocator::frame_)
        .use(&SelfLocator::ball_)
        .use(&SelfLocator::team_)
        .use(&SelfLocator::game_);
    d.provide(&SelfLocator::pose_);
    d.parameter("particleCount", &Params::particleCount, "samples in the set").range(10, 5000);
    d.parameter("seed", &Params::seed, "seed of the filter's random generator").range(0, 2147483647);
    d.parameter("maturing", &Params::maturing,
                "let samples from observations mature before they enter the set (false: the ablation)");
    d.parameter("maturingLandmarks", &Params::maturingLandmarks,
                "different landmarks a candidate must incorporate to mature")
        .range(1, 6);
    d.parameter("candidatePoolSize", &Params::candidatePoolSize, "maturing candidates kept at most").range(1, 1000);
    d.parameter("candidatesPerCycle", &Params::candidatesPerCycle, "candidates generated per cycle with observations")
        .range(0, 100);
    d.parameter("candidateTimeout", &Params::candidateTimeout, "age at which an unused candidate is dropped")
        .withUnit("s")
        .range(0.1, 60.0);
    d.parameter("consistencyGate", &Params::consistencyGate,
                "Mahalanobis distance within which an observation confirms a candidate")
        .range(0.5, 10.0);
    d.parameter("resetLikelihood", &Params::resetLikelihood,
                "smoothed mean observation likelihood below which samples are replaced")
        .range(0.0, 1.0);
    d.parameter("maxResetShare", &Params::maxResetShare, "share of the set replaced per cycle at most").range(0.0, 1.0);
    d.parameter("likelihoodSmoothing", &Params::likelihoodSmoothing,
                "weight of the newest mean likelihood in its running average")
        .range(0.001, 1.0);
    d.parameter("outlierLikelihood", &Params::outlierLikelihood, "likelihood floor of one observation (false percepts)")
        .range(0.0, 0.9);
    d.parameter("minBearingDeviation", &Params::minBearingDeviation, "smallest bearing deviation assumed")
        .withUnit("rad")
        .range(0.001, 1.0);
    d.parameter("minDistanceDeviation", &Params::minDistanceDeviation, "smallest distance deviation assumed")
        .withUnit("m")
        .range(0.001, 5.0);
    d.parameter("relativeDistanceDeviation", &Params::relativeDistanceDeviation,
                "distance deviation assumed per m of distance")
        .range(0.0, 1.0);
    d.parameter("mergeBearing", &Params::mergeBearing,
                "bearing difference within which percepts that may be the same landmark count once")
        .withUnit("rad")
        .range(0.0, 1.0);
    d.parameter("minLineDeviation", &Params::minLineDeviation,
                "deviation added to every line feature's projection covariance (fit error, line width)")
        .withUnit("m")
        .range(0.001, 1.0);
    d.parameter("intersectionOrientationDeviation", &Params::intersectionOrientationDeviation,
                "deviation of a seen intersection's orientation")
        .withUnit("rad")
        .range(0.01, 3.2);
    d.parameter("minSegmentLength", &Params::minSegmentLength, "segments shorter than this are not used")
        .withUnit("m")
        .range(0.0, 5.0);
    d.parameter("inconsistentShare", &Params::inconsistentShare,
                "share of a cycle's observations beyond consistencyGate at which a candidate is dropped")
        .range(0.0, 1.0);
    d.parameter("symmetryFromEstimate", &Params::symmetryFromEstimate,
                "on a field whose halves look alike, make reset candidates on the estimate's half");
    d.parameter("translationNoise", &Params::translationNoise, "motion noise floor per cycle")
        .withUnit("m")
        .range(0.0, 0.1);
    d.parameter("rotationNoise", &Params::rotationNoise, "heading noise floor per cycle")
        .withUnit("rad")
        .range(0.0, 0.5);
    d.parameter("maxOdometryStep", &Params::maxOdometryStep, "odometry change per cycle above which it is not applied")
        .withUnit("m")
        .range(0.01, 10.0);
    d.parameter("resampleThreshold", &Params::resampleThreshold,
                "effective sample size share below which the set is resampled")
        .range(0.0, 1.0);
    d.parameter("resampleJitter", &Params::resampleJitter, "position noise added to each repeated copy of a sample")
        .withUnit("m")
        .range(0.0, 1.0);
    d.parameter("resampleHeadingJitter", &Params::resampleHeadingJitter,
                "heading noise added to each repeated copy of a sample")
        .withUnit("rad")
        .range(0.0, 1.0);
    d.parameter("startPose", &Params::startPose,
                "known start pose [x, y, theta] (m, m, rad); empty: global localization");
    d.parameter("startDeviation", &Params::startDeviation,
                "standard deviations [x, y, theta] (m, m, rad) around startPose");
    d.parameter("ownHalfFromGameState", &Params::ownHalfFromGameState,
                "on a field whose halves look alike, take the mirror image of an estimate in the opponent half "
                "during the GameController's initial and set");
    d.parameter("ownHalfMargin", &Params::ownHalfMargin,
                "depth in the opponent half beyond which an estimate in initial or set is mirrored")
        .withUnit("m")
        .range(0.0, 10.0);
    d.parameter("teamBallCheck", &Params::teamBallCheck,
                "on a field whose halves look alike, mirror the estimate when the own ball agrees with the "
                "teammates' only mirrored");
    d.parameter("teamBallGate", &Params::teamBallGate,
                "Mahalanobis distance within which the own and a teammate's ball agree")
        .range(0.5, 10.0);
    d.parameter("teamBallDeviation", &Params::teamBallDeviation,
                "deviation added to both balls' (message delay, pose errors)")
        .withUnit("m")
        .range(0.0, 5.0);
    d.parameter("teamBallMaxAge", &Params::teamBallMaxAge, "oldest teammate message compared with the ball seen")
        .withUnit("s")
        .range(0.0, 10.0);
    d.parameter("teamBallMaxSpeed", &Params::teamBallMaxSpeed,
                "speed of a teammate's ball above which it is not compared")
        .withUnit("m/s")
        .range(0.0, 20.0);
    d.parameter("mirrorEvidence", &Params::mirrorEvidence,
                "teammate messages in a row whose ball agrees only mirrored before the estimate is mirrored")
        .range(1, 100);
    d.parameter("observationTimeout", &Params::observationTimeout,
                "time without supporting observations at which validity reaches 0")
        .withUnit("s")
        .range(0.1, 600.0);
    d.parameter("minValidity", &Params::minValidity, "validity above which the pose is valid").range(0.0, 1.0);
    d.parameter("maxPositionDeviation", &Params::maxPositionDeviation, "largest position deviation of a valid pose")
        .withUnit("m")
        .range(0.01, 10.0);
    d.parameter("maxHeadingDeviation", &Params::maxHeadingDeviation, "largest heading deviation of a valid pose")
        .withUnit("rad")
        .range(0.01, 4.0);
  }

  void initialize() override {
    if (!params.startPose.empty() && params.startPose.size() != 3)
      throw std::invalid_argument("startPose must be [x, y, theta] or empty");
    if (params.startDeviation.size() != 3) throw std::invalid_argument("startDeviation must be [x, y, theta]");
    for (const double s : params.startDeviation)
      if (!(s >= 0.0 && std::isfinite(s)))
        throw std::invalid_argument("startDeviation must be finite and non-negative");
    for (const double v : params.startPose)
      if (!std::isfinite(v)) throw std::invalid_argument("startPose must be finite");
    random_.seed(static_cast<std::uint64_t>(params.seed));
  }

  void update() override {
    const FieldDimensions& field = *field_;
    const FrameInfo& frame = *frame_;
    sensor_.setField(field);
    if (particles_.empty()) initializeParticles(field);

    move(odometry_->pose, robot_->noise);
    // A dropped frame hands the cycle the previous image again: its percepts carry that image's
    // time and were weighed already, so only the motion update runs.
    if (!lastImageTime_ || percept_->time > *lastImageTime_) {
      lastImageTime_ = percept_->time;
      sensor_.collect(*percept_, *lines_, field, params);
    } else {
      sensor_.collect(LandmarkPercept{}, LinePercept{}, field, params);
    }
    pose_->resets.clear();
    if (!sensor_.empty()) {
      weigh(field, frame.time);
      pool_.mature(sensor_, params);
      pool_.generate(sensor_, field, frame.time, random_, params, lastEstimate_);
      resetFromCandidates(field, pose_->resets);
      resampleIfNeeded();
    }
    pool_.dropOld(frame.time, params.candidateTimeout);
    estimate(frame.time, *pose_);
    if (halvesLookAlike(field) &&
        mirror_.update(fovea::Pose2(pose_->x, pose_->y, pose_->theta), pose_->valid,
                       ball_.provided() ? &*ball_ : nullptr, team_.provided() ? &*team_ : nullptr,
                       game_.provided() ? &*game_ : nullptr, params)) {
      for (Particle& p : particles_) p.pose = self_locator::mirrored(p.pose);
      for (self_locator::Candidate& c : pool_.candidates()) c.pose = self_locator::mirrored(c.pose);
      estimate(frame.time, *pose_);
    }
    lastEstimate_ = fovea::Pose2(pose_->x, pose_->y, pose_->theta);
  }

 private:
  // --- setup -----------------------------------------------------------------------------------

  void initializeParticles(const FieldDimensions& field) {
    particles_.resize(static_cast<std::size_t>(params.particleCount));
    const double w = 1.0 / static_cast<double>(particles_.size());
    if (!params.startPose.empty()) {
      // One known hypothesis: one ancestry.
      const std::uint64_t id = nextAncestry_++;
      for (Particle& p : particles_) {
        p.pose = fovea::Pose2(params.startPose[0] + gauss(params.startDeviation[0]),
                              params.startPose[1] + gauss(params.startDeviation[1]),
                              fovea::normalizeAngle(params.startPose[2] + gauss(params.startDeviation[2])));
        p.weight = w;
        p.ancestry = id;
      }
      lastSupport_ = 0.0;
      meanLikelihood_ = params.resetLikelihood;
      lastEstimate_ = fovea::Pose2(params.startPose[0], params.startPose[1], params.startPose[2]);
    } else {
      // Anywhere on the playing field: every sample its own hypothesis.
      for (Particle& p : particles_) {
        p.pose = fovea::Pose2(random_.uniform(-0.5 * field.length, 0.5 * field.length),
                              random_.uniform(-0.5 * field.width, 0.5 * field.width), random_.uniformAngle());
        p.weight = w;
        p.ancestry = nextAncestry_++;
      }
      lastSupport_.reset();
      meanLikelihood_ = 0.0;
    }
  }

  // --- motion ----------------------------------------------------------------------------------

  void move(const fovea::Pose2& odometry, const RobotDescription::Noise& noise) {
    if (!std::isfinite(odometry.x) || !std::isfinite(odometry.y) || !std::isfinite(odometry.theta)) return;
    if (!lastOdometry_) {
      lastOdometry_ = odometry;
      return;
    }
    const fovea::Pose2 delta = lastOdometry_->inverse() * odometry;
    lastOdometry_ = odometry;
    const double distance = delta.translation().norm();
    if (distance > params.maxOdometryStep) return;
    const double sigmaT = noise.odometryTranslation * distance + params.translationNoise;
    const double sigmaR = noise.odometryRotation * std::abs(delta.theta) + noise.odometryRotationPerMetre * distance +
                          params.rotationNoise;
    auto noisy = [&] {
      return fovea::Pose2(delta.x + gauss(sigmaT), delta.y + gauss(sigmaT), delta.theta + gauss(sigmaR));
    };
    for (Particle& p : particles_) p.pose = p.pose * noisy();
    for (self_locator::Candidate& c : pool_.candidates()) c.pose = c.pose * noisy();
  }

  // --- filter steps ----------------------------------------------------------------------------

  void weigh(const FieldDimensions& field, double now) {
    double sum = 0.0;
    double meanLikelihood = 0.0;
    for (Particle& p : particles_) {
      const auto [l, perObservation] = sensor_.likelihood(p.pose, field, params.outlierLikelihood);
      meanLikelihood += p.weight * perObservation;
      p.weight *= l;
      sum += p.weight;
    }
    meanLikelihood_ += params.likelihoodSmoothing * (meanLikelihood - meanLikelihood_);
    if (meanLikelihood_ >= params.resetLikelihood) lastSupport_ = now;
    const double uniform = 1.0 / static_cast<double>(particles_.size());
    for (Particle& p : particles_) p.weight = sum > 0.0 && std::isfinite(sum) ? p.weight / sum : uniform;
  }

  void resetFromCandidates(const FieldDimensions& field, std::vector<Eigen::Vector3d>& resets) {
    std::vector<self_locator::Candidate>& candidates = pool_.candidates();
    const double deficit = std::clamp(1.0 - meanLikelihood_ / std::max(params.resetLikelihood, 1e-9), 0.0, 1.0);
    const double expected = params.maxResetShare * deficit * static_cast<double>(particles_.size());
    int count = static_cast<int>(expected + random_.uniform(0.0, 1.0));
    if (count <= 0) {
      if (!params.maturing) candidates.clear();
      return;
    }
    const int required = params.maturing ? params.maturingLandmarks : 0;
    // Candidates with the most landmarks first, the youngest among equals.
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const self_locator::Candidate& l, const self_locator::Candidate& r) {
                       return std::popcount(l.landmarks) > std::popcount(r.landmarks);
                     });
    std::vector<std::size_t> order(particles_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t l, std::size_t r) { return particles_[l].weight < particles_[r].weight; });
    const double prior = 1.0 / static_cast<double>(particles_.size());
    std::size_t replaced = 0;
    auto it = candidates.begin();
    while (it != candidates.end() && count > 0 && replaced < order.size()) {
      if (std::popcount(it->landmarks) < required) {
        ++it;
        continue;
      }
      Particle& p = particles_[order[replaced++]];
      p.pose = it->pose;
      p.weight = prior * sensor_.likelihood(p.pose, field, params.outlierLikelihood).first;
      p.ancestry = nextAncestry_++;
      resets.emplace_back(p.pose.x, p.pose.y, p.pose.theta);
      it = candidates.erase(it);
      --count;
    }
    if (!params.maturing) candidates.clear();
    if (replaced > 0) normalize();
  }

  void normalize() {
    double sum = 0.0;
    for (const Particle& p : particles_) sum += p.weight;
    const double uniform = 1.0 / static_cast<double>(particles_.size());
    for (Particle& p : particles_) p.weight = sum > 0.0 && std::isfinite(sum) ? p.weight / sum : uniform;
  }

  void resampleIfNeeded() {
    double squares = 0.0;
    for (const Particle& p : particles_) squares += p.weight * p.weight;
    const double n = static_cast<double>(particles_.size());
    if (squares > 0.0 && 1.0 / squares >= params.resampleThreshold * n) return;
    // Low-variance (systematic) resampling: one random offset, N equally spaced pointers.
    std::vector<Particle> next;
    next.reserve(particles_.size());
    const double step = 1.0 / n;
    double pointer = random_.uniform(0.0, step);
    double cumulative = particles_[0].weight;
    std::size_t i = 0;
    std::size_t previous = particles_.size();
    for (std::size_t k = 0; k < particles_.size(); ++k) {
      while (pointer > cumulative && i + 1 < particles_.size()) cumulative += particles_[++i].weight;
      next.push_back(particles_[i]);
      Particle& p = next.back();
      p.weight = step;
      if (i == previous) {
        // A second copy of the same sample adds nothing unless it moves a little: without this
        // jitter a cluster grown from one injected sample stays as narrow as the motion noise.
        p.pose = fovea::Pose2(p.pose.x + gauss(params.resampleJitter), p.pose.y + gauss(params.resampleJitter),
                              fovea::normalizeAngle(p.pose.theta + gauss(params.resampleHeadingJitter)));
      }
      previous = i;
      pointer += step;
    }
    particles_ = std::move(next);
  }

  void estimate(double now, RobotPose& pose) const {
    const double recency =
        lastSupport_ ? std::clamp(1.0 - (now - *lastSupport_) / params.observationTimeout, 0.0, 1.0) : 0.0;
    self_locator::estimateClusterPose(particles_, recency, params, pose);
  }

  double gauss(double sigma) { return random_.gauss(sigma); }

  fovea::In<OdometryData> odometry_;
  fovea::In<LandmarkPercept> percept_;
  fovea::In<LinePercept> lines_;
  fovea::In<FieldDimensions> field_;
  fovea::In<RobotDescription> robot_;
  fovea::In<FrameInfo> frame_;
  fovea::In<BallPercept> ball_;   ///< the ball in this image, robot frame
  fovea::In<TeammateData> team_;  ///< the teammates' balls
  fovea::In<GameState> game_;     ///< which half the robot stands in before play
  fovea::Out<RobotPose> pose_;

  Random random_;
  self_locator::SensorModel sensor_;
  self_locator::CandidatePool pool_;
  self_locator::MirrorCheck mirror_;
  std::vector<Particle> particles_;
  std::optional<fovea::Pose2> lastOdometry_;
  std::optional<fovea::Pose2> lastEstimate_;  ///< last cycle's pose, or the known start pose
  std::optional<double> lastSupport_;         ///< s, last cycle whose observations the set explained
  std::optional<double> lastImageTime_;       ///< s, image time of the last percepts weighed
  double meanLikelihood_ = 0.0;               ///< running average of the set's per-observation likelihood
  std::uint64_t nextAncestry_ = 0;
};

FOVEA_MODULE(SelfLocator,
             "Monte-Carlo localization on goal posts, poles and field lines with matured sensor resetting and ancestry "
             "clusters")
