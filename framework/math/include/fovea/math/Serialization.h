#pragma once

// cereal support for the Eigen types used in representations. Binary archives store the raw
// coefficients (with the shape for dynamic matrices); text archives store them as a flat list.
#include <Eigen/Core>
#include <cereal/cereal.hpp>
#include <cereal/types/string.hpp>
#include <cereal/types/vector.hpp>
#include <cereal/types/array.hpp>
#include <cereal/types/map.hpp>

namespace cereal {

template <class Archive, class Scalar, int Rows, int Cols, int Options, int MaxRows, int MaxCols>
void save(Archive& ar, const Eigen::Matrix<Scalar, Rows, Cols, Options, MaxRows, MaxCols>& m) {
  if constexpr (Rows == Eigen::Dynamic || Cols == Eigen::Dynamic) {
    ar(make_nvp("rows", static_cast<std::int64_t>(m.rows())), make_nvp("cols", static_cast<std::int64_t>(m.cols())));
  }
  if constexpr (traits::is_output_serializable<BinaryData<Scalar*>, Archive>::value) {
    ar(binary_data(m.data(), static_cast<std::size_t>(m.size()) * sizeof(Scalar)));
  } else {
    ar(make_size_tag(static_cast<size_type>(m.size())));
    for (Eigen::Index i = 0; i < m.size(); ++i) ar(m.data()[i]);
  }
}

template <class Archive, class Scalar, int Rows, int Cols, int Options, int MaxRows, int MaxCols>
void load(Archive& ar, Eigen::Matrix<Scalar, Rows, Cols, Options, MaxRows, MaxCols>& m) {
  if constexpr (Rows == Eigen::Dynamic || Cols == Eigen::Dynamic) {
    std::int64_t rows = 0;
    std::int64_t cols = 0;
    ar(make_nvp("rows", rows), make_nvp("cols", cols));
    if (rows < 0 || cols < 0 || rows * cols > (std::int64_t{1} << 28)) throw Exception("matrix shape out of range");
    m.resize(rows, cols);
  }
  if constexpr (traits::is_input_serializable<BinaryData<Scalar*>, Archive>::value) {
    ar(binary_data(m.data(), static_cast<std::size_t>(m.size()) * sizeof(Scalar)));
  } else {
    size_type n = 0;
    ar(make_size_tag(n));
    if (n != static_cast<size_type>(m.size())) throw Exception("matrix size mismatch");
    for (Eigen::Index i = 0; i < m.size(); ++i) ar(m.data()[i]);
  }
}

}  // namespace cereal
