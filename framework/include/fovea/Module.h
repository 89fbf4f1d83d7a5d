#pragma once

#include <boost/config.hpp>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "fovea/Blackboard.h"
#include "fovea/Declaration.h"
#include "fovea/Version.h"

namespace fovea {

class Pipeline;

/// Base of every module. A module holds its inputs and outputs as handle members (In<T>,
/// InList<T>, Out<T>) named in its static declare(); the pipeline binds them when it is built,
/// so update(), which runs once per cycle, reads and writes through them without a lookup.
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

 private:
  friend class Pipeline;
  virtual void* parameterStorage() = 0;
  void bind(const ModuleInfo& info) { info_ = &info; }
  void runInitialize() { initialize(); }

  const ModuleInfo* info_ = nullptr;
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
#define FOVEA_MODULE(Class, Description)                                                        \
  extern "C" BOOST_SYMBOL_EXPORT const int fovea_abi_version;                                   \
  const int fovea_abi_version = FOVEA_ABI_VERSION;                                              \
  extern "C" BOOST_SYMBOL_EXPORT const ::fovea::ModuleInfo* fovea_module_info() {               \
    static const ::fovea::ModuleInfo info =                                                     \
        ::fovea::makeModuleInfo<Class>(FOVEA_STRINGIZE(Class), Description, FOVEA_MODULE_AREA); \
    return &info;                                                                               \
  }
