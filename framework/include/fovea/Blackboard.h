#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "fovea/Representation.h"

namespace fovea {

/// Named, typed storage of one pipeline's representations. The same type may live under several
/// names (obstacle layers); every access checks the stored type against the requested one.
class Blackboard {
 public:
  struct Entry {
    const TypeOps* type = nullptr;
    std::shared_ptr<void> data;
  };

  /// Creates the entry if it does not exist; fails if it exists with another type.
  Entry& add(const std::string& name, const TypeOps& type);

  template <class T>
  T& add(const std::string& name) {
    return *static_cast<T*>(add(name, typeOps<T>()).data.get());
  }

  /// nullptr if there is no entry of that name.
  Entry* find(std::string_view name);
  const Entry* find(std::string_view name) const;

  template <class T>
  T& get(std::string_view name = RepresentationTraits<T>::name) {
    return *static_cast<T*>(checked(name, RepresentationTraits<T>::name).data.get());
  }
  template <class T>
  const T& get(std::string_view name = RepresentationTraits<T>::name) const {
    return *static_cast<const T*>(const_cast<Blackboard*>(this)->checked(name, RepresentationTraits<T>::name).data.get());
  }

  std::vector<std::string> names() const;

 private:
  Entry& checked(std::string_view name, std::string_view type);
  std::map<std::string, Entry, std::less<>> entries_;
};

}  // namespace fovea
