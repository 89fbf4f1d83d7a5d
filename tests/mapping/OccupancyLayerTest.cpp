#include <gtest/gtest.h>

#include <cmath>

#include "representations/modeling/OccupancyLayer.h"

namespace {

OccupancyLayer makeLayer(double timeout) {
  OccupancyLayer layer;
  layer.reset(fovea::GridGeometry({0.0, 0.0}, 0.1, 4, 4));
  layer.reliabilityTimeout = timeout;
  return layer;
}

TEST(OccupancyLayer, UnobservedCellIsUnknownHalf) {
  const OccupancyLayer layer = makeLayer(4.0);
  EXPECT_EQ(layer.cells.size(), 16u);
  EXPECT_DOUBLE_EQ(layer.probability(5, 0.0), 0.5);
  EXPECT_FALSE(layer.known(5, 0.0));
}

TEST(OccupancyLayer, EquationOneWithFullReliability) {
  OccupancyLayer layer = makeLayer(4.0);
  // c_o = 3, c_f = 1 at t = 10 s, read at once: r = 1, p = c_o / (c_f + c_o) = 0.75.
  for (int k = 0; k < 3; ++k) layer.observe(2, 10.0, 1.0f, 0.0f, 0.0f);
  layer.observe(2, 10.0, 0.0f, 1.0f, 0.0f);
  EXPECT_DOUBLE_EQ(layer.reliability(2, 10.0), 1.0);
  EXPECT_DOUBLE_EQ(layer.probability(2, 10.0), 0.75);
  EXPECT_TRUE(layer.known(2, 10.0));
}

TEST(OccupancyLayer, ReliabilityDecaysLinearlyThenResets) {
  OccupancyLayer layer = makeLayer(4.0);
  for (int k = 0; k < 3; ++k) layer.observe(2, 10.0, 1.0f, 0.0f, 0.0f);
  layer.observe(2, 10.0, 0.0f, 1.0f, 0.0f);
  // 1 s later r = 0.75: p = 0.75 * 0.75 + 0.5 - 0.375 = 0.6875.
  EXPECT_NEAR(layer.reliability(2, 11.0), 0.75, 1e-6);
  EXPECT_NEAR(layer.probability(2, 11.0), 0.6875, 1e-6);
  // 3 s later r = 0.25: p = 0.1875 + 0.5 - 0.125 = 0.5625.
  EXPECT_NEAR(layer.probability(2, 13.0), 0.5625, 1e-6);
  // At 4 s r = 0: unknown again.
  EXPECT_DOUBLE_EQ(layer.probability(2, 14.0), 0.5);
  EXPECT_FALSE(layer.known(2, 14.0));
  // A new free observation after expiry starts from the initial state: the old occupied
  // evidence does not resurface (p = 0, not 0.6).
  layer.observe(2, 15.0, 0.0f, 1.0f, 0.0f);
  EXPECT_DOUBLE_EQ(layer.probability(2, 15.0), 0.0);
  EXPECT_FLOAT_EQ(layer.cells[2].occupied, 0.0f);
}

TEST(OccupancyLayer, ObservationWithinTimeoutRefreshesReliability) {
  OccupancyLayer layer = makeLayer(4.0);
  layer.observe(1, 0.0, 1.0f, 0.0f, 0.0f);
  layer.observe(1, 3.0, 1.0f, 0.0f, 0.0f);
  EXPECT_DOUBLE_EQ(layer.probability(1, 3.0), 1.0);
  EXPECT_NEAR(layer.probability(1, 5.0), 0.75, 1e-6);  // r = 0.5
  EXPECT_FLOAT_EQ(layer.cells[1].occupied, 2.0f);
}

TEST(OccupancyLayer, ZeroTimeoutNeverDecays) {
  OccupancyLayer layer = makeLayer(0.0);
  layer.observe(0, 0.0, 1.0f, 0.0f, 0.0f);
  EXPECT_DOUBLE_EQ(layer.probability(0, 1e6), 1.0);
}

TEST(OccupancyLayer, EvidenceLimitKeepsTheRatioAndForgets) {
  OccupancyLayer layer = makeLayer(0.0);
  layer.evidenceLimit = 10.0;
  for (int k = 0; k < 30; ++k) layer.observe(0, 0.0, 1.0f, 0.0f, 0.0f);
  EXPECT_FLOAT_EQ(layer.cells[0].occupied, 10.0f);
  // Each free observation scales by 10/11: the occupied share is (10/11)^k, below 0.5 after 8.
  for (int k = 0; k < 7; ++k) layer.observe(0, 0.0, 0.0f, 1.0f, 0.0f);
  EXPECT_NEAR(layer.probability(0, 0.0), std::pow(10.0 / 11.0, 7), 1e-5);
  EXPECT_GT(layer.probability(0, 0.0), 0.5);
  layer.observe(0, 0.0, 0.0f, 1.0f, 0.0f);
  EXPECT_LT(layer.probability(0, 0.0), 0.5);
}

TEST(OccupancyLayer, FreePriorNeedsRepeatedOccupiedEvidence) {
  OccupancyLayer layer = makeLayer(4.0);
  layer.freePrior = 0.5;
  EXPECT_DOUBLE_EQ(layer.probability(0, 1.0), 0.5);  // unobserved: unknown, as without the prior
  // One certain stamp on a fresh cell: c_o / (c_o + c_0) = 1 / 1.5, below the fusion's 0.7; the
  // paper's model would say 1.
  layer.observe(0, 1.0, 1.0f, 0.0f, 0.0f);
  EXPECT_NEAR(layer.probability(0, 1.0), 2.0 / 3.0, 1e-6);
  // A second one: 2 / 2.5.
  layer.observe(0, 1.033, 1.0f, 0.0f, 0.0f);
  EXPECT_NEAR(layer.probability(0, 1.033), 0.8, 1e-6);
  // Free space stays free: 0 / (1 + 0.5).
  layer.observe(1, 1.0, 0.0f, 1.0f, 0.0f);
  EXPECT_DOUBLE_EQ(layer.probability(1, 1.0), 0.0);
  // With the evidence limit a cell seen occupied all the time saturates at 10 / 10.5.
  layer.evidenceLimit = 10.0;
  for (int k = 0; k < 30; ++k) layer.observe(2, 1.0, 1.0f, 0.0f, 0.0f);
  EXPECT_NEAR(layer.probability(2, 1.0), 10.0 / 10.5, 1e-6);
}

TEST(OccupancyLayer, LogOddsModelClampsLikeOctoMap) {
  OccupancyLayer layer = makeLayer(0.0);
  layer.model = OccupancyLayer::Model::logOdds;
  const float hit = static_cast<float>(std::log(0.7 / 0.3));
  const float miss = static_cast<float>(std::log(0.4 / 0.6));
  for (int k = 0; k < 20; ++k) layer.observe(0, 0.0, 1.0f, 0.0f, hit);
  EXPECT_NEAR(layer.probability(0, 0.0), 0.97, 1e-5);
  // From the upper clamp, OctoMap needs 9 misses to fall below 0.5.
  for (int k = 0; k < 8; ++k) layer.observe(0, 0.0, 0.0f, 1.0f, miss);
  EXPECT_GT(layer.probability(0, 0.0), 0.5);
  layer.observe(0, 0.0, 0.0f, 1.0f, miss);
  EXPECT_LT(layer.probability(0, 0.0), 0.5);
  for (int k = 0; k < 50; ++k) layer.observe(0, 0.0, 0.0f, 1.0f, miss);
  EXPECT_NEAR(layer.probability(0, 0.0), 0.12, 1e-5);
}

}  // namespace
