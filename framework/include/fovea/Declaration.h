#pragma once

#include <functional>
#include <memory>
#include <string>
#include <typeinfo>
#include <vector>

#include "fovea/Handle.h"
#include "fovea/Parameter.h"
#include "fovea/Representation.h"

namespace fovea {

class ModuleBase;

/// A representation a module reads or writes, by blackboard name and type.
struct Dependency {
  std::string name;
  const TypeOps* type = nullptr;
  /// Points the module's handle at the entry (`provided`: whether anything provides it). Empty
  /// for the platform's dependencies, which have no handle.
  std::function<void(ModuleBase& module, void* value, bool provided)> bind = {};
};

/// Inputs whose names are the value of a list<string> parameter (e.g. the fusion's `layers`).
struct ParameterNamedDependency {
  std::string parameter;
  const TypeOps* type = nullptr;
  std::function<void(ModuleBase& module, const std::vector<const void*>& values)> bind;
};

/// Everything the framework knows about a module without constructing it.
struct ModuleInfo {
  std::string name;
  std::string description;
  std::string area;                   ///< perception, modeling, behavior, evaluation, ... (the folder in modules/)
  std::vector<Dependency> requires_;  ///< ordered before this module in the same cycle
  std::vector<Dependency> uses;       ///< read as they are; may hold last cycle's value
  std::vector<Dependency> provides;
  std::vector<ParameterNamedDependency> requiresNamedBy;
  std::vector<ParameterSpec> parameters;
  std::function<std::unique_ptr<ModuleBase>()> create;
  std::string parameterType;  ///< typeid name of the parameter struct, to catch a mismatched declare()

  const ParameterSpec* parameter(std::string_view n) const {
    for (const auto& p : parameters)
      if (p.name == n) return &p;
    return nullptr;
  }
};

/// Builder handed to a module's static declare().
class Declaration {
 public:
  explicit Declaration(ModuleInfo& info) : info_(info) {}

  /// REQUIRES: the input's provider runs earlier in the same cycle. `handle` is the module's
  /// member that update() reads it through; `name` defaults to the type's name.
  template <class M, class T>
  Declaration& require(In<T> M::*handle, std::string name = std::string(RepresentationTraits<T>::name)) {
    info_.requires_.push_back({std::move(name), &typeOps<T>(), inputBinder(handle)});
    return *this;
  }
  /// USES: read as it is, possibly last cycle's value; In::provided() says whether anything
  /// provides it.
  template <class M, class T>
  Declaration& use(In<T> M::*handle, std::string name = std::string(RepresentationTraits<T>::name)) {
    info_.uses.push_back({std::move(name), &typeOps<T>(), inputBinder(handle)});
    return *this;
  }
  template <class M, class T>
  Declaration& provide(Out<T> M::*handle, std::string name = std::string(RepresentationTraits<T>::name)) {
    info_.provides.push_back({std::move(name), &typeOps<T>(), [handle](ModuleBase& m, void* value, bool) {
                                HandleAccess::bind(static_cast<M&>(m).*handle, value);
                              }});
    return *this;
  }
  /// Requires one representation of type T for each name in the list<string> parameter.
  template <class M, class T>
  Declaration& requireEach(InList<T> M::*handle, std::string parameter) {
    info_.requiresNamedBy.push_back(
        {std::move(parameter), &typeOps<T>(), [handle](ModuleBase& m, const std::vector<const void*>& values) {
           HandleAccess::bind(static_cast<M&>(m).*handle, values);
         }});
    return *this;
  }

  template <class P, class V>
  ParameterSpec& parameter(std::string name, V P::*member, std::string doc) {
    info_.parameterType = typeid(P).name();
    info_.parameters.push_back(makeParameterSpec(std::move(name), member, std::move(doc)));
    return info_.parameters.back();
  }

 private:
  template <class M, class T>
  static auto inputBinder(In<T> M::*handle) {
    return [handle](ModuleBase& m, void* value, bool provided) {
      HandleAccess::bind(static_cast<M&>(m).*handle, value, provided);
    };
  }

  ModuleInfo& info_;
};

}  // namespace fovea
