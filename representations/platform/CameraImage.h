#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

#include "fovea/Representation.h"

namespace cereal {

/// Binary archives store every pixel, so that logs replay exactly. Text (JSON) archives are for
/// people reading a blackboard dump and store the shape and type only: a megabyte of numbers per
/// frame helps nobody, and PNG snapshots are the way to look at pixels. Loading from text gives
/// a zero image of the stored shape.
template <class Archive>
void save(Archive& ar, const cv::Mat& m) {
  const cv::Mat dense = m.isContinuous() ? m : m.clone();
  ar(make_nvp("rows", static_cast<std::int32_t>(dense.rows)), make_nvp("cols", static_cast<std::int32_t>(dense.cols)),
     make_nvp("type", static_cast<std::int32_t>(dense.type())));
  if constexpr (traits::is_output_serializable<BinaryData<unsigned char*>, Archive>::value) {
    ar(binary_data(dense.data, dense.total() * dense.elemSize()));
  }
}

template <class Archive>
void load(Archive& ar, cv::Mat& m) {
  std::int32_t rows = 0;
  std::int32_t cols = 0;
  std::int32_t type = 0;
  ar(make_nvp("rows", rows), make_nvp("cols", cols), make_nvp("type", type));
  if (rows < 0 || cols < 0 || std::int64_t{rows} * cols > (std::int64_t{1} << 26)) {
    throw Exception("image shape out of range");
  }
  m = cv::Mat::zeros(rows, cols, type);
  if constexpr (traits::is_input_serializable<BinaryData<unsigned char*>, Archive>::value) {
    ar(binary_data(m.data, m.total() * m.elemSize()));
  }
}

}  // namespace cereal

/// The camera image of the current cycle.
struct CameraImage {
  cv::Mat image;           ///< CV_8UC3, BGR, the camera's resolution (px); empty until the first frame
  double timestamp = 0.0;  ///< s since the start of the run, when the image was exposed

  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(image), CEREAL_NVP(timestamp));
  }
};
FOVEA_REPRESENTATION(CameraImage, 1);
