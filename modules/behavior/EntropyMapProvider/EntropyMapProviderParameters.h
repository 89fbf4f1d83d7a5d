#pragma once

#include <map>
#include <string>
#include <vector>

/// The EntropyMapProvider's parameters (declared and documented in EntropyMapProvider.cpp), shared
/// by the map, the way ahead (PathFront) and the candidate search.
struct EntropyMapProviderParameters {
  /// role -> [occupancy, landmarks, ball] factors
  std::map<std::string, std::vector<double>> roleFactors = {
      {"goalie", {0.6, 0.6, 1.5}}, {"striker", {0.6, 1.0, 1.0}}, {"defender", {1.2, 0.8, 0.8}}};
  std::string role = "striker";
  double landmarkGain = 2.0;
  double landmarkSigma = 0.25;
  double poseSigmaFull = 0.3;
  double headingSigmaFull = 0.3;
  double lineFeatureGain = 0.0;  // fitted (off: 0.5 and 1 bit measured no gain): docs/experiments.md
  double lineFeatureRange = 3.0;
  double ballGain = 8.0;
  double ballMinSigma = 0.2;
  double ballMaxSigma = 0.75;
  double ballSigmaFull = 0.5;
  double ballAgeFull = 1.5;
  double ballMinWeight = 0.1;
  double pathGain = 6.0;
  double pathWindow = 2.0;
  double pathLength = 2.0;
  double pathCorridor = 0.3;
  double stampSigmas = 2.5;
  int candidates = 8;
  double suppressionDistance = 0.6;
  double candidateSpacing = 0.1;
  double minDistance = 0.3;
  double maxDistance = 4.5;
  double preferredDistance = 0.8;
  double distanceHalfWidth = 2.0;
  double bearingHalfWidth = 2.5;
  double tiltChangeHalfWidth = 1.0;
  double panChangeHalfWidth = 2.0;
  double weightFloor = 0.05;
  double panSectorWidth = 1.6;  // fitted: docs/experiments.md
};
