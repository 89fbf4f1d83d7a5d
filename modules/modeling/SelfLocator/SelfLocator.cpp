// Monte-Carlo self-localization with matured sensor resetting and ancestry clusters (paper V-A).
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
// Sensor resetting with maturing. Every cycle with observations, a few candidate poses are
// generated from them: from two different landmarks seen together the pose follows (the
// heading from the direction between them, the position from the first), from one landmark a
// pose on the circle of its measured distance with a random heading. A candidate remembers which
// landmarks it has incorporated; later observations move it by odometry like a particle and are
// checked against it: an observation within consistencyGate sigmas adds its landmark, one outside
// discards the candidate. Once a candidate has incorporated maturingLandmarks different
// landmarks it is mature. When the set stops explaining the observations (the smoothed mean
// likelihood falls below resetLikelihood), mature candidates replace the lowest-weight particles,
// up to maxResetShare of the set, each with a new ancestry id. With `maturing: false` (the
// ablation) the candidates generated this cycle enter the set at once, as plain sensor resetting
// does, and the pool keeps nothing.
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

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "fovea/Module.h"
#include "fovea/math/Angle.h"
#include "fovea/math/Pose2.h"
#include "representations/modeling/RobotPose.h"
#include "representations/perception/LandmarkPercept.h"
#include "representations/platform/FieldDimensions.h"
#include "representations/platform/FrameInfo.h"
#include "representations/platform/OdometryData.h"
#include "representations/platform/RobotDescription.h"

struct SelfLocatorParameters {
  int particleCount = 150;
  int seed = 1;
  bool maturing = true;
  int maturingLandmarks = 2;
  int candidatePoolSize = 40;
  int candidatesPerCycle = 4;
  double candidateTimeout = 6.0;        ///< s
  double consistencyGate = 3.0;         ///< Mahalanobis distance
  double resetLikelihood = 0.3;
  double maxResetShare = 0.1;
  double likelihoodSmoothing = 0.1;
  double outlierLikelihood = 0.05;
  double minBearingDeviation = 0.05;       ///< rad
  double minDistanceDeviation = 0.1;       ///< m
  double relativeDistanceDeviation = 0.1;  ///< share of the distance
  double mergeBearing = 0.1;               ///< rad
  double translationNoise = 0.002;         ///< m per cycle
  double rotationNoise = 0.004;            ///< rad per cycle
  double maxOdometryStep = 0.5;            ///< m per cycle
  double resampleThreshold = 0.5;
  double resampleJitter = 0.02;         ///< m
  double resampleHeadingJitter = 0.01;  ///< rad
  std::vector<double> startPose;                         ///< x m, y m, theta rad; empty: unknown
  std::vector<double> startDeviation = {0.2, 0.2, 0.2};  ///< m, m, rad
  double observationTimeout = 5.0;                       ///< s
  double minValidity = 0.5;
  double maxPositionDeviation = 0.5;  ///< m
  double maxHeadingDeviation = 0.5;   ///< rad
};

namespace {

constexpr int kMaxCandidateIds = 4;  // a white post of unknown side may be any of four
constexpr int kMaxLandmarks = 32;    // landmark sets are bit masks
constexpr int kGenerationAttempts = 8;

struct Landmark {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // m, field frame
};

/// One post or pole seen this cycle, with the field landmarks it may be.
struct Observation {
  std::array<int, kMaxCandidateIds> ids{};
  int idCount = 0;
  double bearing = 0.0;   // rad
  double distance = 0.0;  // m
  double bearingSigma = 0.0;
  double distanceSigma = 0.0;
};

struct Particle {
  fovea::Pose2 pose;
  double weight = 0.0;
  std::uint64_t ancestry = 0;
};

struct Candidate {
  fovea::Pose2 pose;
  std::uint32_t landmarks = 0;  // bit per incorporated landmark
  double born = 0.0;            // s
};

bool contains(const std::vector<std::string>& sequence, const std::vector<std::string>& part) {
  if (part.empty() || part.size() > sequence.size()) return false;
  return std::search(sequence.begin(), sequence.end(), part.begin(), part.end()) != sequence.end();
}

}  // namespace

class SelfLocator : public fovea::Module<SelfLocatorParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require<OdometryData>().require<LandmarkPercept>().require<FieldDimensions>().require<RobotDescription>().require<FrameInfo>();
    d.provide<RobotPose>();
    d.parameter("particleCount", &Params::particleCount, "samples in the set").range(10, 5000);
    d.parameter("seed", &Params::seed, "seed of the filter's random generator").range(0, 2147483647);
    d.parameter("maturing", &Params::maturing, "let samples from observations mature before they enter the set (false: the ablation)");
    d.parameter("maturingLandmarks", &Params::maturingLandmarks, "different landmarks a candidate must incorporate to mature").range(1, 6);
    d.parameter("candidatePoolSize", &Params::candidatePoolSize, "maturing candidates kept at most").range(1, 1000);
    d.parameter("candidatesPerCycle", &Params::candidatesPerCycle, "candidates generated per cycle with observations").range(0, 100);
    d.parameter("candidateTimeout", &Params::candidateTimeout, "age at which an unused candidate is dropped").withUnit("s").range(0.1, 60.0);
    d.parameter("consistencyGate", &Params::consistencyGate, "Mahalanobis distance within which an observation confirms a candidate").range(0.5, 10.0);
    d.parameter("resetLikelihood", &Params::resetLikelihood, "smoothed mean observation likelihood below which samples are replaced").range(0.0, 1.0);
    d.parameter("maxResetShare", &Params::maxResetShare, "share of the set replaced per cycle at most").range(0.0, 1.0);
    d.parameter("likelihoodSmoothing", &Params::likelihoodSmoothing, "weight of the newest mean likelihood in its running average").range(0.001, 1.0);
    d.parameter("outlierLikelihood", &Params::outlierLikelihood, "likelihood floor of one observation (false percepts)").range(0.0, 0.9);
    d.parameter("minBearingDeviation", &Params::minBearingDeviation, "smallest bearing deviation assumed").withUnit("rad").range(0.001, 1.0);
    d.parameter("minDistanceDeviation", &Params::minDistanceDeviation, "smallest distance deviation assumed").withUnit("m").range(0.001, 5.0);
    d.parameter("relativeDistanceDeviation", &Params::relativeDistanceDeviation, "distance deviation assumed per m of distance").range(0.0, 1.0);
    d.parameter("mergeBearing", &Params::mergeBearing, "bearing difference within which percepts that may be the same landmark count once").withUnit("rad").range(0.0, 1.0);
    d.parameter("translationNoise", &Params::translationNoise, "motion noise floor per cycle").withUnit("m").range(0.0, 0.1);
    d.parameter("rotationNoise", &Params::rotationNoise, "heading noise floor per cycle").withUnit("rad").range(0.0, 0.5);
    d.parameter("maxOdometryStep", &Params::maxOdometryStep, "odometry change per cycle above which it is not applied").withUnit("m").range(0.01, 10.0);
    d.parameter("resampleThreshold", &Params::resampleThreshold, "effective sample size share below which the set is resampled").range(0.0, 1.0);
    d.parameter("resampleJitter", &Params::resampleJitter, "position noise added to each repeated copy of a sample").withUnit("m").range(0.0, 1.0);
    d.parameter("resampleHeadingJitter", &Params::resampleHeadingJitter, "heading noise added to each repeated copy of a sample").withUnit("rad").range(0.0, 1.0);
    d.parameter("startPose", &Params::startPose, "known start pose [x, y, theta] (m, m, rad); empty: global localization");
    d.parameter("startDeviation", &Params::startDeviation, "standard deviations [x, y, theta] (m, m, rad) around startPose");
    d.parameter("observationTimeout", &Params::observationTimeout, "time without supporting observations at which validity reaches 0").withUnit("s").range(0.1, 600.0);
    d.parameter("minValidity", &Params::minValidity, "validity above which the pose is valid").range(0.0, 1.0);
    d.parameter("maxPositionDeviation", &Params::maxPositionDeviation, "largest position deviation of a valid pose").withUnit("m").range(0.01, 10.0);
    d.parameter("maxHeadingDeviation", &Params::maxHeadingDeviation, "largest heading deviation of a valid pose").withUnit("rad").range(0.01, 4.0);
  }

  void initialize() override {
    if (!params.startPose.empty() && params.startPose.size() != 3) throw std::invalid_argument("startPose must be [x, y, theta] or empty");
    if (params.startDeviation.size() != 3) throw std::invalid_argument("startDeviation must be [x, y, theta]");
    for (const double s : params.startDeviation)
      if (!(s >= 0.0 && std::isfinite(s))) throw std::invalid_argument("startDeviation must be finite and non-negative");
    for (const double v : params.startPose)
      if (!std::isfinite(v)) throw std::invalid_argument("startPose must be finite");
    rng_.seed(static_cast<std::uint64_t>(params.seed));
  }

  void update() override {
    const FieldDimensions& field = input<FieldDimensions>();
    const FrameInfo& frame = input<FrameInfo>();
    buildLandmarks(field);
    if (particles_.empty()) initializeParticles(field);

    move(input<OdometryData>().pose, input<RobotDescription>().noise);
    collectObservations(input<LandmarkPercept>());
    if (!observations_.empty()) {
      weigh(field, frame.time);
      matureCandidates();
      generateCandidates(field, frame.time);
      resetFromCandidates(field);
      resampleIfNeeded();
    }
    dropOldCandidates(frame.time);
    estimate(frame.time, output<RobotPose>());
  }

 private:
  // --- setup -----------------------------------------------------------------------------------

  void buildLandmarks(const FieldDimensions& field) {
    landmarks_.clear();
    for (const FieldGoal& g : field.goals) {
      landmarks_.push_back({g.leftPost});
      landmarks_.push_back({g.rightPost});
    }
    for (const FieldPole& p : field.poles) landmarks_.push_back({p.position});
    if (landmarks_.size() > static_cast<std::size_t>(kMaxLandmarks)) landmarks_.resize(kMaxLandmarks);
  }

  void initializeParticles(const FieldDimensions& field) {
    particles_.resize(static_cast<std::size_t>(params.particleCount));
    const double w = 1.0 / static_cast<double>(particles_.size());
    if (!params.startPose.empty()) {
      // One known hypothesis: one ancestry.
      const std::uint64_t id = nextAncestry_++;
      for (Particle& p : particles_) {
        p.pose = fovea::Pose2(params.startPose[0] + gauss(params.startDeviation[0]), params.startPose[1] + gauss(params.startDeviation[1]),
                              fovea::normalizeAngle(params.startPose[2] + gauss(params.startDeviation[2])));
        p.weight = w;
        p.ancestry = id;
      }
      lastSupport_ = 0.0;
      meanLikelihood_ = params.resetLikelihood;
    } else {
      // Anywhere on the playing field: every sample its own hypothesis.
      std::uniform_real_distribution<double> ux(-0.5 * field.length, 0.5 * field.length);
      std::uniform_real_distribution<double> uy(-0.5 * field.width, 0.5 * field.width);
      for (Particle& p : particles_) {
        p.pose = fovea::Pose2(ux(rng_), uy(rng_), uniformAngle());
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
    const double sigmaR = noise.odometryRotation * std::abs(delta.theta) + noise.odometryRotationPerMetre * distance + params.rotationNoise;
    auto noisy = [&] { return fovea::Pose2(delta.x + gauss(sigmaT), delta.y + gauss(sigmaT), delta.theta + gauss(sigmaR)); };
    for (Particle& p : particles_) p.pose = p.pose * noisy();
    for (Candidate& c : candidates_) c.pose = c.pose * noisy();
  }

  // --- observations ----------------------------------------------------------------------------

  void collectObservations(const LandmarkPercept& percept) {
    observations_.clear();
    const FieldDimensions& field = input<FieldDimensions>();
    for (const GoalPostPercept& post : percept.goalPosts) {
      Observation o;
      for (std::size_t g = 0; g < field.goals.size() && 2 * g + 1 < landmarks_.size(); ++g) {
        if (field.goals[g].colour != post.colour) continue;
        const int left = static_cast<int>(2 * g);
        if (post.side != GoalPostPercept::Side::right) addId(o, left);
        if (post.side != GoalPostPercept::Side::left) addId(o, left + 1);
      }
      addObservation(o, post.observation);
    }
    const std::size_t firstPole = 2 * field.goals.size();
    for (const PolePercept& pole : percept.poles) {
      Observation o;
      for (std::size_t p = 0; p < field.poles.size() && firstPole + p < landmarks_.size(); ++p) {
        if (pole.bands == field.poles[p].bands || (pole.bands.size() >= 2 && contains(field.poles[p].bands, pole.bands))) {
          addId(o, static_cast<int>(firstPole + p));
        }
      }
      addObservation(o, pole.observation);
    }
  }

  static void addId(Observation& o, int id) {
    if (o.idCount < kMaxCandidateIds) o.ids[o.idCount++] = id;
  }

  void addObservation(Observation& o, const LandmarkObservation& seen) {
    if (o.idCount == 0) return;
    if (!std::isfinite(seen.bearing) || !std::isfinite(seen.distance) || !(seen.distance > 0.0) || !seen.covariance.allFinite()) return;
    const Eigen::Vector2d radial(std::cos(seen.bearing), std::sin(seen.bearing));
    const Eigen::Vector2d lateral(-radial.y(), radial.x());
    const double radialVariance = std::max(0.0, radial.dot(seen.covariance * radial));
    const double lateralVariance = std::max(0.0, lateral.dot(seen.covariance * lateral));
    o.bearing = seen.bearing;
    o.distance = seen.distance;
    o.bearingSigma = std::max(params.minBearingDeviation, std::atan2(std::sqrt(lateralVariance), seen.distance));
    o.distanceSigma = std::max(params.minDistanceDeviation + params.relativeDistanceDeviation * seen.distance, std::sqrt(radialVariance));
    // One landmark reported several times in one image (a pole split into a full and a partial
    // band sequence) is one observation: counting it twice would square its likelihood.
    for (Observation& other : observations_) {
      if (std::abs(fovea::angleDifference(other.bearing, o.bearing)) > params.mergeBearing) continue;
      Observation common = o;
      common.idCount = 0;
      for (int i = 0; i < o.idCount; ++i)
        for (int j = 0; j < other.idCount; ++j)
          if (o.ids[i] == other.ids[j]) addId(common, o.ids[i]);
      if (common.idCount == 0) continue;
      if (other.distanceSigma < o.distanceSigma) {
        common.bearing = other.bearing;
        common.distance = other.distance;
        common.bearingSigma = other.bearingSigma;
        common.distanceSigma = other.distanceSigma;
      }
      other = common;
      return;
    }
    observations_.push_back(o);
  }

  /// Squared Mahalanobis distance of the observation from what `pose` predicts for landmark `id`.
  double squaredError(const fovea::Pose2& pose, const Observation& o, int id) const {
    const Eigen::Vector2d d = landmarks_[static_cast<std::size_t>(id)].position - pose.translation();
    const double c = std::cos(pose.theta);
    const double s = std::sin(pose.theta);
    const Eigen::Vector2d rel(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    const double eb = fovea::angleDifference(o.bearing, std::atan2(rel.y(), rel.x())) / o.bearingSigma;
    const double ed = (o.distance - rel.norm()) / o.distanceSigma;
    return eb * eb + ed * ed;
  }

  /// The best-matching landmark of the observation for `pose` and its squared error.
  std::pair<int, double> bestMatch(const fovea::Pose2& pose, const Observation& o) const {
    std::pair<int, double> best{o.ids[0], squaredError(pose, o, o.ids[0])};
    for (int k = 1; k < o.idCount; ++k) {
      const double e = squaredError(pose, o, o.ids[k]);
      if (e < best.second) best = {o.ids[k], e};
    }
    return best;
  }

  /// Likelihood of all observations, and their geometric mean (comparable across counts).
  std::pair<double, double> likelihood(const fovea::Pose2& pose, const FieldDimensions& field) const {
    double product = 1.0;
    for (const Observation& o : observations_) {
      product *= params.outlierLikelihood + (1.0 - params.outlierLikelihood) * std::exp(-0.5 * bestMatch(pose, o).second);
    }
    // The robot stands on the carpet: a sample beyond it explains nothing.
    if (std::abs(pose.x) > field.carpetHalfLength() || std::abs(pose.y) > field.carpetHalfWidth()) {
      product *= std::pow(params.outlierLikelihood, static_cast<double>(observations_.size()));
    }
    return {product, std::pow(product, 1.0 / static_cast<double>(observations_.size()))};
  }

  // --- filter steps ----------------------------------------------------------------------------

  void weigh(const FieldDimensions& field, double now) {
    double sum = 0.0;
    double meanLikelihood = 0.0;
    for (Particle& p : particles_) {
      const auto [l, perObservation] = likelihood(p.pose, field);
      meanLikelihood += p.weight * perObservation;
      p.weight *= l;
      sum += p.weight;
    }
    meanLikelihood_ += params.likelihoodSmoothing * (meanLikelihood - meanLikelihood_);
    if (meanLikelihood_ >= params.resetLikelihood) lastSupport_ = now;
    const double uniform = 1.0 / static_cast<double>(particles_.size());
    for (Particle& p : particles_) p.weight = sum > 0.0 && std::isfinite(sum) ? p.weight / sum : uniform;
  }

  void matureCandidates() {
    std::erase_if(candidates_, [&](Candidate& c) {
      for (const Observation& o : observations_) {
        const auto [id, error] = bestMatch(c.pose, o);
        if (error > params.consistencyGate * params.consistencyGate) return true;
        c.landmarks |= 1u << id;
      }
      return false;
    });
  }

  void generateCandidates(const FieldDimensions& field, double now) {
    if (!params.maturing) candidates_.clear();
    for (int k = 0; k < params.candidatesPerCycle; ++k) {
      for (int attempt = 0; attempt < kGenerationAttempts; ++attempt) {
        if (auto c = generate(field, now)) {
          if (static_cast<int>(candidates_.size()) >= params.candidatePoolSize) candidates_.erase(candidates_.begin());
          candidates_.push_back(*c);
          break;
        }
      }
    }
  }

  std::optional<Candidate> generate(const FieldDimensions& field, double now) {
    const std::size_t n = observations_.size();
    const Observation& a = observations_[uniformIndex(n)];
    const int idA = a.ids[uniformIndex(static_cast<std::size_t>(a.idCount))];
    const Eigen::Vector2d ma = sampleMeasurement(a);
    Candidate c;
    c.born = now;
    c.landmarks = 1u << idA;
    const Observation* b = nullptr;
    int idB = -1;
    if (n >= 2) {
      b = &observations_[uniformIndex(n)];
      idB = b->ids[uniformIndex(static_cast<std::size_t>(b->idCount))];
      if (idB == idA) b = nullptr;
    }
    const Eigen::Vector2d la = landmarks_[static_cast<std::size_t>(idA)].position;
    double theta = 0.0;
    if (b) {
      // Two landmarks fix the heading: the direction between them seen from the robot vs on the field.
      const Eigen::Vector2d seen = sampleMeasurement(*b) - ma;
      const Eigen::Vector2d known = landmarks_[static_cast<std::size_t>(idB)].position - la;
      const double spread = std::hypot(a.distanceSigma, b->distanceSigma);
      if (std::abs(seen.norm() - known.norm()) > params.consistencyGate * spread) return std::nullopt;  // misidentified
      theta = fovea::normalizeAngle(std::atan2(known.y(), known.x()) - std::atan2(seen.y(), seen.x()));
      c.landmarks |= 1u << idB;
    } else {
      theta = uniformAngle();
    }
    c.pose = fovea::Pose2(la - fovea::Pose2(0.0, 0.0, theta).rotation() * ma, theta);
    if (std::abs(c.pose.x) > field.carpetHalfLength() || std::abs(c.pose.y) > field.carpetHalfWidth()) return std::nullopt;
    return c;
  }

  Eigen::Vector2d sampleMeasurement(const Observation& o) {
    const double d = std::max(0.0, o.distance + gauss(o.distanceSigma));
    const double bearing = o.bearing + gauss(o.bearingSigma);
    return {d * std::cos(bearing), d * std::sin(bearing)};
  }

  void resetFromCandidates(const FieldDimensions& field) {
    const double deficit = std::clamp(1.0 - meanLikelihood_ / std::max(params.resetLikelihood, 1e-9), 0.0, 1.0);
    const double expected = params.maxResetShare * deficit * static_cast<double>(particles_.size());
    int count = static_cast<int>(expected + std::uniform_real_distribution<double>(0.0, 1.0)(rng_));
    if (count <= 0) {
      if (!params.maturing) candidates_.clear();
      return;
    }
    const int required = params.maturing ? params.maturingLandmarks : 1;
    // Candidates with the most landmarks first, the youngest among equals.
    std::stable_sort(candidates_.begin(), candidates_.end(), [](const Candidate& l, const Candidate& r) {
      return std::popcount(l.landmarks) > std::popcount(r.landmarks);
    });
    std::vector<std::size_t> order(particles_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t l, std::size_t r) { return particles_[l].weight < particles_[r].weight; });
    const double prior = 1.0 / static_cast<double>(particles_.size());
    std::size_t replaced = 0;
    auto it = candidates_.begin();
    while (it != candidates_.end() && count > 0 && replaced < order.size()) {
      if (std::popcount(it->landmarks) < required) {
        ++it;
        continue;
      }
      Particle& p = particles_[order[replaced++]];
      p.pose = it->pose;
      p.weight = prior * likelihood(p.pose, field).first;
      p.ancestry = nextAncestry_++;
      it = candidates_.erase(it);
      --count;
    }
    if (!params.maturing) candidates_.clear();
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
    double pointer = std::uniform_real_distribution<double>(0.0, step)(rng_);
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

  void dropOldCandidates(double now) {
    std::erase_if(candidates_, [&](const Candidate& c) { return now - c.born > params.candidateTimeout || now < c.born; });
  }

  // --- estimate --------------------------------------------------------------------------------

  void estimate(double now, RobotPose& pose) {
    // The ancestry holding the most weight; ids are few after resampling, so a sort is cheap.
    std::vector<std::pair<std::uint64_t, double>> totals;
    totals.reserve(particles_.size());
    for (const Particle& p : particles_) totals.emplace_back(p.ancestry, p.weight);
    std::sort(totals.begin(), totals.end());
    std::uint64_t best = totals.front().first;
    double bestWeight = 0.0;
    for (std::size_t i = 0; i < totals.size();) {
      double w = 0.0;
      std::size_t j = i;
      for (; j < totals.size() && totals[j].first == totals[i].first; ++j) w += totals[j].second;
      if (w > bestWeight) {
        bestWeight = w;
        best = totals[i].first;
      }
      i = j;
    }

    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    double sinSum = 0.0;
    double cosSum = 0.0;
    for (const Particle& p : particles_) {
      if (p.ancestry != best) continue;
      mean += p.weight * p.pose.translation();
      sinSum += p.weight * std::sin(p.pose.theta);
      cosSum += p.weight * std::cos(p.pose.theta);
    }
    if (!(bestWeight > 0.0)) return;
    mean /= bestWeight;
    const double theta = std::atan2(sinSum, cosSum);
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const Particle& p : particles_) {
      if (p.ancestry != best) continue;
      const Eigen::Vector3d e(p.pose.x - mean.x(), p.pose.y - mean.y(), fovea::angleDifference(p.pose.theta, theta));
      covariance += p.weight * e * e.transpose();
    }
    covariance /= bestWeight;
    // A cluster of copies of one sample has no spread; keep the covariance positive definite.
    covariance += Eigen::Vector3d(1e-6, 1e-6, 1e-6).asDiagonal();

    pose.x = mean.x();
    pose.y = mean.y();
    pose.theta = fovea::normalizeAngle(theta);
    pose.covariance = covariance;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(covariance.topLeftCorner<2, 2>());
    pose.positionEigenvalues = eigen.eigenvalues().reverse();
    pose.positionEigenvectors.col(0) = eigen.eigenvectors().col(1);
    pose.positionEigenvectors.col(1) = eigen.eigenvectors().col(0);
    const double recency = lastSupport_ ? std::clamp(1.0 - (now - *lastSupport_) / params.observationTimeout, 0.0, 1.0) : 0.0;
    pose.validity = std::clamp(bestWeight, 0.0, 1.0) * recency;
    pose.valid = pose.validity >= params.minValidity && std::sqrt(pose.positionEigenvalues.x()) <= params.maxPositionDeviation &&
                 std::sqrt(covariance(2, 2)) <= params.maxHeadingDeviation;
  }

  // --- random numbers --------------------------------------------------------------------------

  double gauss(double sigma) { return sigma > 0.0 ? std::normal_distribution<double>(0.0, sigma)(rng_) : 0.0; }
  double uniformAngle() { return std::uniform_real_distribution<double>(-std::numbers::pi, std::numbers::pi)(rng_); }
  std::size_t uniformIndex(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }

  std::mt19937_64 rng_;
  std::vector<Landmark> landmarks_;
  std::vector<Particle> particles_;
  std::vector<Candidate> candidates_;
  std::vector<Observation> observations_;
  std::optional<fovea::Pose2> lastOdometry_;
  std::optional<double> lastSupport_;  ///< s, last cycle whose observations the set explained
  double meanLikelihood_ = 0.0;        ///< running average of the set's per-observation likelihood
  std::uint64_t nextAncestry_ = 0;
};

FOVEA_MODULE(SelfLocator, "Monte-Carlo localization on goal posts and poles with matured sensor resetting and ancestry clusters")
