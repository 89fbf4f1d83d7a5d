#pragma once

#include <vector>

/// The SelfLocator's parameters (declared and documented in SelfLocator.cpp), shared by the
/// filter, its sensor model and the candidate pool.
struct SelfLocatorParameters {
  int particleCount = 150;
  int seed = 1;
  bool maturing = true;
  int maturingLandmarks = 2;
  int candidatePoolSize = 40;
  int candidatesPerCycle = 4;
  double candidateTimeout = 6.0;  ///< s
  double consistencyGate = 3.0;   ///< Mahalanobis distance
  double resetLikelihood = 0.3;
  double maxResetShare = 0.1;
  double likelihoodSmoothing = 0.1;
  double outlierLikelihood = 0.05;
  double minBearingDeviation = 0.05;              ///< rad
  double minDistanceDeviation = 0.1;              ///< m
  double relativeDistanceDeviation = 0.1;         ///< share of the distance
  double mergeBearing = 0.1;                      ///< rad
  double minLineDeviation = 0.03;                 ///< m, added to every line feature's projection deviation
  double intersectionOrientationDeviation = 0.2;  ///< rad
  double minSegmentLength = 0.1;                  ///< m
  bool symmetryFromEstimate = true;
  double inconsistentShare = 0.34;  ///< share of a cycle's observations that may contradict a candidate
  double translationNoise = 0.002;  ///< m per cycle
  double rotationNoise = 0.004;     ///< rad per cycle
  double maxOdometryStep = 0.5;     ///< m per cycle
  double resampleThreshold = 0.5;
  double resampleJitter = 0.02;                          ///< m
  double resampleHeadingJitter = 0.01;                   ///< rad
  std::vector<double> startPose;                         ///< x m, y m, theta rad; empty: unknown
  std::vector<double> startDeviation = {0.2, 0.2, 0.2};  ///< m, m, rad
  double observationTimeout = 5.0;                       ///< s
  double minValidity = 0.5;
  double maxPositionDeviation = 0.5;  ///< m
  double maxHeadingDeviation = 0.5;   ///< rad
  // Symmetry from what the lines cannot see (MirrorCheck.h). Chosen, not fitted: the gate and the
  // deviation as for the line features' consistency, three messages = 1.5 s of one teammate's
  // sendInterval (0.5 s).
  bool ownHalfFromGameState = true;
  double ownHalfMargin = 0.5;  ///< m beyond the halfway line that an estimate in initial or set may lie
  bool teamBallCheck = true;
  double teamBallGate = 3.0;       ///< Mahalanobis distance within which two balls agree
  double teamBallDeviation = 0.3;  ///< m, added to both balls' deviations (message delay, pose errors)
  double teamBallMaxAge = 1.0;     ///< s, oldest teammate message compared
  double teamBallMaxSpeed = 0.5;   ///< m/s, a faster ball (as sent) is not compared
  int mirrorEvidence = 3;          ///< mirror votes of distinct messages in a row that flip the estimate
};
