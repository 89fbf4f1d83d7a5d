#pragma once

#include <iosfwd>
#include <memory>
#include <sstream>
#include <string_view>

#include <cereal/archives/binary.hpp>
#include <cereal/archives/json.hpp>

#include "fovea/math/Serialization.h"

namespace fovea {

/// Name and version of a representation type. Specialised by FOVEA_REPRESENTATION; the name is
/// what the blackboard checks types by, so that the check holds across plugin boundaries.
template <class T>
struct RepresentationTraits;

/// Type-erased operations on one representation type, so that the framework can create, copy,
/// log and print blackboard entries without knowing any representation.
struct TypeOps {
  std::string_view name;
  int version = 0;
  std::shared_ptr<void> (*create)();
  void (*copy)(void* destination, const void* source);
  void (*saveBinary)(const void* value, std::ostream& out);
  void (*loadBinary)(void* value, std::istream& in);
  void (*saveJson)(const void* value, std::ostream& out);
};

template <class T>
const TypeOps& typeOps() {
  static const TypeOps ops{
      RepresentationTraits<T>::name,
      RepresentationTraits<T>::version,
      [] { return std::static_pointer_cast<void>(std::make_shared<T>()); },
      [](void* d, const void* s) { *static_cast<T*>(d) = *static_cast<const T*>(s); },
      [](const void* v, std::ostream& out) {
        cereal::BinaryOutputArchive ar(out);
        ar(*static_cast<const T*>(v));
      },
      [](void* v, std::istream& in) {
        cereal::BinaryInputArchive ar(in);
        ar(*static_cast<T*>(v));
      },
      [](const void* v, std::ostream& out) {
        cereal::JSONOutputArchive ar(out, cereal::JSONOutputArchive::Options::NoIndent());
        ar(cereal::make_nvp(std::string(RepresentationTraits<T>::name), *static_cast<const T*>(v)));
      },
  };
  return ops;
}

}  // namespace fovea

/// Registers a representation type under its C++ name with a format version. Bump the version
/// whenever the serialised layout changes, so that old logs are rejected instead of misread.
#define FOVEA_REPRESENTATION(Type, Version)            \
  template <>                                          \
  struct fovea::RepresentationTraits<Type> {           \
    static constexpr std::string_view name = #Type;    \
    static constexpr int version = Version;            \
  }
