#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include <boost/config.hpp>

#include "fovea/Blackboard.h"
#include "fovea/Declaration.h"
#include "fovea/Version.h"

namespace fovea {

class Pipeline;

/// Base of every module. A module reads its declared inputs with input<T>() (read-only) and
/// writes its declared outputs with output<T>(); update() runs once per cycle.
class ModuleBase {
 public:
  virtual ~ModuleBase() = default;
  virtual void update() = 0;
  const ModuleInfo& info() const { return *info_; }

 protected:
  /// Called once after the parameters are set and the blackboard is bound, before the first
  /// cycle. Inputs already hold their initial values. Throw std::invalid_argument to reject a
  /// parameter combination; the message reaches the user.
  virtual void initialize() {}

  template <class T>
  const T& input(std::string_view name = RepresentationTraits<T>::name) const {
    return *static_cast<const T*>(slot(name, RepresentationTraits<T>::name, false));
  }
  template <class T>
  T& output(std::string_view name = RepresentationTraits<T>::name) {
    return *static_cast<T*>(const_cast<void*>(slot(name, RepresentationTraits<T>::name, true)));
  }
  /// True if a USES input currently has a provider (otherwise it keeps its default value).
  bool hasProvider(std::string_view name) const;

 private:
  friend class Pipeline;
  friend class ModuleHarness;
  struct Slot {
    std::string name;
    Blackboard::Entry* entry = nullptr;
    bool writable = false;
    bool provided = false;
  };
  virtual void* parameterStorage() = 0;
  const void* slot(std::string_view name, std::string_view type, bool write) const;
  void bind(const ModuleInfo& info, std::vector<Slot> slots) {
    info_ = &info;
    slots_ = std::move(slots);
  }
  void runInitialize() { initialize(); }

  const ModuleInfo* info_ = nullptr;
  std::vector<Slot> slots_;
};

struct NoParameters {};

/// Convenience base: a module with a parameter struct P (plain data with defaults).
template <class P = NoParameters>
class Module : public ModuleBase {
 public:
  using Params = P;

 protected:
  P params;

 private:
  void* parameterStorage() final { return &params; }
};

template <class M>
ModuleInfo makeModuleInfo(std::string name, std::string description, std::string area) {
  ModuleInfo info;
  info.abiVersion = kAbiVersion;
  info.name = std::move(name);
  info.description = std::move(description);
  info.area = std::move(area);
  Declaration d(info);
  M::declare(d);
  if (!info.parameters.empty() && info.parameterType != typeid(typename M::Params).name()) {
    throw std::logic_error(info.name + ": declare() names parameters of a struct other than its Params");
  }
  info.create = [] { return std::unique_ptr<ModuleBase>(new M()); };
  return info;
}

}  // namespace fovea

#ifndef FOVEA_MODULE_AREA
#define FOVEA_MODULE_AREA "custom"
#endif

#define FOVEA_STRINGIZE_IMPL(x) #x
#define FOVEA_STRINGIZE(x) FOVEA_STRINGIZE_IMPL(x)

/// Exports a module from its plugin: the ABI version (checked before anything else is touched)
/// and a function returning the module's static metadata with its factory.
#define FOVEA_MODULE(Class, Description)                                                     \
  extern "C" BOOST_SYMBOL_EXPORT const int fovea_abi_version;                                \
  const int fovea_abi_version = FOVEA_ABI_VERSION;                                           \
  extern "C" BOOST_SYMBOL_EXPORT const ::fovea::ModuleInfo* fovea_module_info() {            \
    static const ::fovea::ModuleInfo info =                                                  \
        ::fovea::makeModuleInfo<Class>(FOVEA_STRINGIZE(Class), Description, FOVEA_MODULE_AREA);               \
    return &info;                                                                            \
  }
