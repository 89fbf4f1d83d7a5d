#pragma once

#include <cstddef>
#include <vector>

namespace fovea {

struct HandleAccess;

/// A module's read-only view of one declared input (REQUIRES or USES). The module holds it as a
/// member and names it in declare(); the pipeline points it at the blackboard entry when it is
/// built, so that update() reaches its inputs without looking anything up.
template <class T>
class In {
 public:
  const T& operator*() const { return *value_; }
  const T* operator->() const { return value_; }
  /// True if a module or the platform provides the input. A USES input without a provider keeps
  /// its default value; a REQUIRES input always has one.
  bool provided() const { return provided_; }

 private:
  friend struct HandleAccess;
  const T* value_ = nullptr;
  bool provided_ = false;
};

/// A module's writable view of one representation it provides.
template <class T>
class Out {
 public:
  T& operator*() const { return *value_; }
  T* operator->() const { return value_; }

 private:
  friend struct HandleAccess;
  T* value_ = nullptr;
};

/// Inputs of one type whose names come from a list<string> parameter (the fusion's `layers`), in
/// the parameter's order.
template <class T>
class InList {
 public:
  std::size_t size() const { return values_.size(); }
  bool empty() const { return values_.empty(); }
  const T& operator[](std::size_t i) const { return *values_[i]; }
  auto begin() const { return values_.begin(); }
  auto end() const { return values_.end(); }

 private:
  friend struct HandleAccess;
  std::vector<const T*> values_;
};

/// How the pipeline binds a handle when it is built (through the binders declare() records).
struct HandleAccess {
  template <class T>
  static void bind(In<T>& h, const void* value, bool provided) {
    h.value_ = static_cast<const T*>(value);
    h.provided_ = provided;
  }
  template <class T>
  static void bind(Out<T>& h, void* value) {
    h.value_ = static_cast<T*>(value);
  }
  template <class T>
  static void bind(InList<T>& h, const std::vector<const void*>& values) {
    h.values_.clear();
    for (const void* v : values) h.values_.push_back(static_cast<const T*>(v));
  }
};

}  // namespace fovea
