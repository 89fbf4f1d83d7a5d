#include "fovea/Blackboard.h"

namespace fovea {

Blackboard::Entry& Blackboard::add(const std::string& name, const TypeOps& type) {
  auto it = entries_.find(name);
  if (it != entries_.end()) {
    if (it->second.type->name != type.name) {
      throw std::logic_error("representation '" + name + "' already exists as '" + std::string(it->second.type->name) +
                             "', not '" + std::string(type.name) + "'");
    }
    return it->second;
  }
  return entries_.emplace(name, Entry{&type, type.create()}).first->second;
}

Blackboard::Entry* Blackboard::find(std::string_view name) {
  auto it = entries_.find(name);
  return it == entries_.end() ? nullptr : &it->second;
}

const Blackboard::Entry* Blackboard::find(std::string_view name) const {
  auto it = entries_.find(name);
  return it == entries_.end() ? nullptr : &it->second;
}

Blackboard::Entry& Blackboard::checked(std::string_view name, std::string_view type) {
  Entry* e = find(name);
  if (!e) throw std::out_of_range("no representation '" + std::string(name) + "' on the blackboard");
  if (e->type->name != type) {
    throw std::logic_error("representation '" + std::string(name) + "' is a '" + std::string(e->type->name) +
                           "', not a '" + std::string(type) + "'");
  }
  return *e;
}

std::vector<std::string> Blackboard::names() const {
  std::vector<std::string> out;
  for (const auto& [name, entry] : entries_) out.push_back(name);
  return out;
}

}  // namespace fovea
