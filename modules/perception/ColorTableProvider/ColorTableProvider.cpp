// The colour table of the vision chain: compiled once from the `colors` HSV ranges when the
// pipeline starts, so that recalibrating is a YAML edit and classifying a pixel costs one lookup.
//
// Adapted per image: the ranges hold for the colours they were calibrated on, a real camera's
// white balance and exposure shift them. The carpet is what a field image shows most of below the
// horizon, so the carpet's colour in this image is the fullest cell of a coarse colour histogram
// of the pixels below the horizon (among cells whose green channel is the largest: the rules'
// carpet is green), refined to the mean of the samples around that cell. Per-channel gains take
// that colour onto `calibratedCarpet` (a von Kries white balance anchored on the carpet), so that
// white, black and the object colours are judged relative to the carpet, whatever the cast. A
// channel at the sensor's top was clipped: its true value is at least that, so it stays at the
// top instead of being scaled down, which would tint clipped white lines. Without enough carpet
// in view (looking at the hall) the last image's gains are kept.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "ColorClassifier.h"
#include "fovea/Module.h"
#include "fovea/math/CameraModel.h"
#include "representations/perception/CameraMatrix.h"
#include "representations/perception/ColorTable.h"
#include "representations/platform/CameraImage.h"
#include "representations/platform/CameraInfo.h"

struct ColorTableProviderParameters {
  std::map<std::string, std::vector<double>> colors = ColorClassifier::defaultRanges();  ///< HSV ranges
  bool adaptToImage = true;  ///< estimate the carpet's colour per image and white-balance on it
  /// sRGB carpet colour the `colors` ranges were calibrated on (the simulator's palette).
  std::vector<double> calibratedCarpet = {40.0, 140.0, 50.0};
  int sampleSpacing = 16;        ///< px between the pixels sampled for the carpet's colour
  double minCarpetShare = 0.25;  ///< share of the samples below the horizon the carpet must have
  double maxGain = 3.0;          ///< largest gain (and 1 / smallest) per channel
};

class ColorTableProvider : public fovea::Module<ColorTableProviderParameters> {
 public:
  static void declare(fovea::Declaration& d) {
    d.require(&ColorTableProvider::image_).require(&ColorTableProvider::info_).require(&ColorTableProvider::matrix_);
    d.provide(&ColorTableProvider::table_);
    d.parameter("colors", &Params::colors,
                "HSV range per colour class (black, white, green, orange, yellow, blue): [hMin, hMax] deg, [sMin, "
                "sMax], [vMin, vMax]");
    d.parameter("adaptToImage", &Params::adaptToImage,
                "estimate the carpet's colour in every image and white-balance the classification on it");
    d.parameter("calibratedCarpet", &Params::calibratedCarpet,
                "sRGB carpet colour [r, g, b] (0-255) the colour ranges were calibrated on");
    d.parameter("sampleSpacing", &Params::sampleSpacing, "distance between the pixels sampled for the carpet")
        .withUnit("px")
        .range(1, 128);
    d.parameter("minCarpetShare", &Params::minCarpetShare,
                "share of the samples below the horizon the carpet's colour must have to adapt to it")
        .range(0.0, 1.0);
    d.parameter("maxGain", &Params::maxGain, "largest per-channel gain (and 1 / the smallest)").range(1.0, 10.0);
  }

  // The ranges are fixed for the pipeline's life, and a bad range fails when it is built.
  void initialize() override {
    const auto& c = params.calibratedCarpet;
    if (c.size() != 3 || !std::all_of(c.begin(), c.end(), [](double x) { return x >= 1.0 && x <= 255.0; })) {
      throw std::invalid_argument("calibratedCarpet must be three numbers [r, g, b] in [1, 255]");
    }
    table_->classes = ColorClassifier(params.colors).table();
    table_->channelMap = ColorTable::identityMap();
    table_->gains = {1.0, 1.0, 1.0};
  }

  void update() override {
    if (!params.adaptToImage) return;
    const cv::Mat& image = image_->image;
    if (image.empty() || image.type() != CV_8UC3 || !matrix_->valid) return;
    std::array<double, 3> carpet{};
    if (!carpetColour(image, carpet)) return;
    ColorTable& table = *table_;
    const auto& calibrated = params.calibratedCarpet;  // r, g, b
    for (int c = 0; c < 3; ++c) {
      const double gain = std::clamp(calibrated[static_cast<std::size_t>(2 - c)] / std::max(carpet[c], 1.0),
                                     1.0 / params.maxGain, params.maxGain);
      table.gains[c] = gain;
      for (int x = 0; x < 256; ++x) {
        const double mapped = x >= kClipped ? 255.0 : std::min(255.0, std::round(x * gain));
        table.channelMap[c][x] = static_cast<std::uint8_t>(mapped);
      }
    }
  }

 private:
  static constexpr int kClipped = 250;  // a channel value this high was (nearly) clipped
  static constexpr int kBins = 8;       // histogram cells per channel (32 values each)

  // Mean BGR colour of the carpet in this image; false if too little of the image is carpet.
  bool carpetColour(const cv::Mat& image, std::array<double, 3>& carpet) {
    const fovea::CameraModel camera(info_->width, info_->height, info_->horizontalFov);
    const fovea::HorizonLine horizon = camera.horizon(matrix_->cameraInRobot);
    samples_.clear();
    histogram_.fill(0);
    const int s = params.sampleSpacing;
    for (int v = s / 2; v < image.rows; v += s) {
      const std::uint8_t* row = image.ptr<std::uint8_t>(v);
      for (int u = s / 2; u < image.cols; u += s) {
        if (!horizon.belowHorizon(u + 0.5, v + 0.5)) continue;
        const std::uint8_t* p = row + 3 * u;
        samples_.push_back({p[0], p[1], p[2]});
        if (p[1] > p[0] && p[1] > p[2]) ++histogram_[cell(p[0], p[1], p[2])];
      }
    }
    const auto best = std::max_element(histogram_.begin(), histogram_.end());
    if (*best == 0) return false;
    const int index = static_cast<int>(best - histogram_.begin());
    const int cb = index / (kBins * kBins), cg = index / kBins % kBins, cr = index % kBins;
    // The carpet's samples: those in the fullest cell or a neighbour of it, so that a colour
    // that straddles a cell border is averaged whole.
    double sum[3] = {0.0, 0.0, 0.0};
    std::size_t count = 0;
    for (const auto& p : samples_) {
      if (std::abs(p[0] / 32 - cb) > 1 || std::abs(p[1] / 32 - cg) > 1 || std::abs(p[2] / 32 - cr) > 1) continue;
      if (!(p[1] > p[0] && p[1] > p[2])) continue;
      for (int c = 0; c < 3; ++c) sum[c] += p[c];
      ++count;
    }
    if (count < 10 || count < params.minCarpetShare * static_cast<double>(samples_.size())) return false;
    for (int c = 0; c < 3; ++c) carpet[c] = sum[c] / static_cast<double>(count);
    return true;
  }

  static int cell(int b, int g, int r) { return (b / 32 * kBins + g / 32) * kBins + r / 32; }

  fovea::In<CameraImage> image_;
  fovea::In<CameraInfo> info_;
  fovea::In<CameraMatrix> matrix_;
  fovea::Out<ColorTable> table_;
  std::vector<std::array<int, 3>> samples_;
  std::array<int, kBins * kBins * kBins> histogram_{};
};

FOVEA_MODULE(ColorTableProvider,
             "Colour classes of all BGR values (lookup table) from HSV ranges, white-balanced per image on the carpet")
