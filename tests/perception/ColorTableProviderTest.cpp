#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "ColorClassifier.h"
#include "FieldLoader.h"
#include "VisionRig.h"

namespace {

TEST(ColorClassifier, SimulatorPaletteWithNoise) {
  const FieldDimensions field = fovea::loadField("configs/fields/kidsize-2011.yaml");
  const ColorClassifier classifier;
  const std::pair<const char*, ColorClass> expected[] = {
      {"carpet", ColorClass::green},       {"line", ColorClass::white},    {"robot", ColorClass::black},
      {"ball", ColorClass::orange},        {"yellow", ColorClass::yellow}, {"blue", ColorClass::blue},
      {"background", ColorClass::unknown}, {"floor", ColorClass::unknown}};
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 4.0);  // DD2010's pixel noise
  for (const auto& [name, cls] : expected) {
    const FieldColour c = field.colour(name);
    int hits = 0;
    for (int i = 0; i < 1000; ++i) {
      auto n = [&](std::uint8_t x) {
        return static_cast<std::uint8_t>(std::clamp<long>(std::lround(x + noise(rng)), 0, 255));
      };
      hits += classifier.classify(n(c.b), n(c.g), n(c.r)) == cls;
    }
    EXPECT_GE(hits, 995) << name;
  }
}

TEST(ColorClassifier, RangesFromYamlRecalibrate) {
  // Red instead of orange for the ball: the range wraps through hue 0.
  auto ranges = ColorClassifier::defaultRanges();
  ranges["orange"] = {340.0, 10.0, 0.6, 1.0, 0.4, 1.0};
  const ColorClassifier red(ranges);
  EXPECT_EQ(red.classify(0, 0, 230), ColorClass::orange);
  EXPECT_EQ(red.classify(0, 120, 255), ColorClass::unknown);
  EXPECT_EQ(ColorClassifier().classify(0, 120, 255), ColorClass::orange);
}

TEST(ColorClassifier, RejectsBadRanges) {
  auto expectThrow = [](ColorClassifier::Ranges r, const std::string& message) {
    try {
      ColorClassifier c(r);
      FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  };
  expectThrow({{"grene", {0, 1, 0, 1, 0, 1}}},
              "unknown colour class 'grene' (expected black, white, green, orange, yellow or blue)");
  expectThrow({{"green", {0, 1, 0, 1}}},
              "colour class 'green' needs 6 numbers [hMin, hMax, sMin, sMax, vMin, vMax], got 4");
  expectThrow({{"blue", {0, 400, 0, 1, 0, 1}}},
              "colour class 'blue': hue must lie in [0, 360] degrees, saturation and value in [0, 1] with min <= max");
}

TEST(ColorTableProvider, RejectsBadColourRanges) {
  VisionRig::Setup setup;
  YAML::Node bad;
  bad["grene"] = std::vector<double>{0, 1, 0, 1, 0, 1};
  setup.parameters["ColorTableProvider"]["colors"] = bad;
  EXPECT_THROW(VisionRig rig(setup), std::exception);
}

}  // namespace
