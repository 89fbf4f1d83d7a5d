#pragma once

#include <string>

#include "fovea/Representation.h"

/// A number, for test pipelines.
struct Number {
  double value = 0.0;  ///< dimensionless
  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(value));
  }
};
FOVEA_REPRESENTATION(Number, 1);

/// A text, for test pipelines (a second type to provoke type mismatches).
struct Text {
  std::string text;  ///< any text
  template <class Archive>
  void serialize(Archive& ar) {
    ar(CEREAL_NVP(text));
  }
};
FOVEA_REPRESENTATION(Text, 1);
