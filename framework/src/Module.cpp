#include "fovea/Module.h"

namespace fovea {

const void* ModuleBase::slot(std::string_view name, std::string_view type, bool write) const {
  for (const auto& s : slots_) {
    if (s.name != name) continue;
    if (write && !s.writable) {
      throw std::logic_error(info_->name + " writes '" + std::string(name) + "', which it does not provide");
    }
    if (s.entry->type->name != type) {
      throw std::logic_error(info_->name + " reads '" + std::string(name) + "' as '" + std::string(type) +
                             "', but it is a '" + std::string(s.entry->type->name) + "'");
    }
    return s.entry->data.get();
  }
  throw std::logic_error((info_ ? info_->name : std::string("module")) + " accesses '" + std::string(name) +
                         "', which it did not declare");
}

bool ModuleBase::hasProvider(std::string_view name) const {
  for (const auto& s : slots_)
    if (s.name == name) return s.provided;
  return false;
}

}  // namespace fovea
