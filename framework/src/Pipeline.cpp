#include "fovea/Pipeline.h"

#include <algorithm>
#include <iostream>
#include <set>
#include <thread>

#include "fovea/Module.h"
#include "fovea/Registry.h"
#include "fovea/Text.h"

namespace fovea {

namespace {

struct Selected {
  const ModuleInfo* info = nullptr;
  Location where;                     ///< the providers: line that selected it first
  std::vector<Dependency> requires_;  ///< declared plus those named by parameters
};

std::string typeName(const Dependency& d) { return std::string(d.type->name); }

// Finds one cycle among modules that could not be ordered and renders it as
// "A.R1 -> B.R2 -> A.R1": A provides R1, which B requires; B provides R2, which A requires.
std::string describeCycle(const std::vector<std::string>& remaining, const std::map<std::string, Selected>& selected,
                          const std::map<std::string, std::string>& providerOf) {
  // Edge v -> u labelled R when u requires R provided by v; walk backwards from a node along
  // requirements until a module repeats.
  std::set<std::string> left(remaining.begin(), remaining.end());
  std::vector<std::pair<std::string, std::string>> path;  // (module, representation it requires)
  std::string current = remaining.front();
  std::map<std::string, std::size_t> seenAt;
  while (!seenAt.count(current)) {
    seenAt[current] = path.size();
    const Selected& s = selected.at(current);
    std::string next;
    std::string via;
    for (const auto& r : s.requires_) {
      auto p = providerOf.find(r.name);
      if (p != providerOf.end() && left.count(p->second)) {
        next = p->second;
        via = r.name;
        break;
      }
    }
    path.emplace_back(current, via);
    current = next;
  }
  // path[i] = (m_i, r_i): m_i requires r_i, provided by m_{i+1}; the cycle closes at `current`.
  const std::size_t k = seenAt[current];
  std::vector<std::string> parts;
  for (std::size_t i = path.size(); i-- > k;) {
    const std::string& provider = i + 1 < path.size() ? path[i + 1].first : current;
    parts.push_back(provider + "." + path[i].second);
  }
  parts.push_back(parts.front());
  return "cyclic dependency: " + join(parts, " -> ");
}

}  // namespace

Pipeline::~Pipeline() = default;

Pipeline::Pipeline(const PipelineConfig& config, const Registry& registry, const PlatformSpec& platform)
    : cycleTime_(config.cycleTime) {
  const std::string file = config.file.string();
  const std::vector<std::string> known = registry.names();

  if (!registry.failures().empty()) throw ConfigError(registry.failures().front().message());

  // 1. Providers: which module provides what.
  std::map<std::string, Selected> selected;
  std::set<std::string> off;
  for (const auto& [rep, value] : config.providers) {
    const std::string module = value.node.Scalar();
    if (module == "off") {
      off.insert(rep);
      continue;
    }
    const ModuleInfo* info = registry.find(module);
    if (!info) throw ConfigError(value.where, "unknown module '" + module + "'" + didYouMean(module, known));
    const bool provides =
        std::any_of(info->provides.begin(), info->provides.end(), [&](const Dependency& d) { return d.name == rep; });
    if (!provides) {
      std::vector<std::string> names;
      for (const auto& d : info->provides) names.push_back(d.name);
      throw ConfigError(value.where, "module '" + module + "' does not provide '" + rep + "' (it provides: " +
                                         (names.empty() ? std::string("nothing") : join(names, ", ")) + ")");
    }
    selected.try_emplace(module, Selected{info, value.where, info->requires_});
  }
  for (const auto& d : platform.provides) providerOf_[d.name] = "";
  std::map<std::string, const TypeOps*> typeOf;
  for (const auto& d : platform.provides) typeOf[d.name] = d.type;
  for (const auto& [name, s] : selected) {
    for (const auto& d : s.info->provides) {
      auto it = providerOf_.find(d.name);
      if (it != providerOf_.end()) {
        const std::string other = it->second.empty() ? std::string("the platform") : "'" + it->second + "'";
        throw ConfigError(s.where,
                          "representation '" + d.name + "' provided twice: by " + other + " and by '" + name + "'");
      }
      if (off.count(d.name)) {
        throw ConfigError(config.providers.at(d.name).where,
                          "'" + d.name + "' is switched off, but '" + name + "' is selected and provides it");
      }
      providerOf_[d.name] = name;
      typeOf[d.name] = d.type;
    }
  }

  // 2. Parameters: applied to fresh instances, every value checked.
  std::map<std::string, std::shared_ptr<ModuleBase>> created;
  for (const auto& [module, values] : config.parameters) {
    const ModuleInfo* info = registry.find(module);
    if (!info) {
      auto at = config.parameterModules.find(module);
      const Location where = at == config.parameterModules.end() ? Location{file} : at->second;
      throw ConfigError(where, "parameters for unknown module '" + module + "'" + didYouMean(module, known));
    }
    for (const auto& [param, value] : values) {
      if (!info->parameter(param)) {
        std::vector<std::string> names;
        for (const auto& p : info->parameters) names.push_back(p.name);
        throw ConfigError(value.where,
                          "unknown parameter '" + param + "' of module '" + module + "'" + didYouMean(param, names));
      }
    }
  }
  for (auto& [name, s] : selected) {
    auto module = registry.create(name);
    auto values = config.parameters.find(name);
    if (values != config.parameters.end()) {
      for (const auto& [param, value] : values->second) {
        try {
          s.info->parameter(param)->apply(module->parameterStorage(), value.node);
        } catch (const ParameterError& e) {
          throw ConfigError(locationOf(value.node, value.where.file),
                            "parameter '" + name + "." + param + "' " + e.what());
        }
      }
    }
    for (const auto& named : s.info->requiresNamedBy) {
      const ParameterSpec* spec = s.info->parameter(named.parameter);
      if (!spec || !spec->strings) {
        throw ConfigError(s.where, "module '" + name + "' names inputs by '" + named.parameter +
                                       "', which is not a list<string> parameter");
      }
      for (const auto& n : spec->strings(module->parameterStorage())) s.requires_.push_back({n, named.type});
    }
    created[name] = std::move(module);
  }

  // 3. Restricted representations, read by REQUIRES or USES; every requirement has a provider
  // of the right type.
  for (const auto& [name, s] : selected) {
    auto checkArea = [&](const Dependency& r, const char* how) {
      auto restricted = platform.restrictedTo.find(r.name);
      if (restricted != platform.restrictedTo.end() && s.info->area != restricted->second) {
        throw ConfigError(s.where, "module '" + name + "' (" + s.info->area + ") " + how + " '" + r.name +
                                       "', which only " + restricted->second + " modules may read");
      }
    };
    for (const auto& r : s.requires_) checkArea(r, "requires");
    for (const auto& r : s.info->uses) checkArea(r, "uses");
    for (const auto& r : s.requires_) {
      if (!providerOf_.count(r.name)) {
        if (off.count(r.name)) {
          throw ConfigError(config.providers.at(r.name).where,
                            "'" + r.name + "' is switched off, but '" + name + "' requires it");
        }
        std::vector<std::string> provided;
        for (const auto& [n, p] : providerOf_) provided.push_back(n);
        throw ConfigError(file + ": no provider for '" + r.name + "', required by '" + name + "'" +
                          didYouMean(r.name, provided));
      }
    }
    std::vector<Dependency> checked = s.requires_;
    checked.insert(checked.end(), s.info->uses.begin(), s.info->uses.end());
    for (const auto& r : checked) {
      auto t = typeOf.find(r.name);
      if (t != typeOf.end() && t->second->name != r.type->name) {
        const std::string by =
            providerOf_[r.name].empty() ? std::string("the platform") : "'" + providerOf_[r.name] + "'";
        throw ConfigError(s.where, "'" + r.name + "' is a '" + std::string(t->second->name) + "' from " + by +
                                       ", but '" + name + "' reads it as a '" + typeName(r) + "'");
      }
    }
  }

  // 4. Order: Kahn's algorithm over REQUIRES; ties go to the alphabetically first module.
  std::map<std::string, std::set<std::string>> waitsFor;
  for (const auto& [name, s] : selected) {
    auto& w = waitsFor[name];
    for (const auto& r : s.requires_) {
      const std::string& p = providerOf_[r.name];
      if (!p.empty() && p != name) w.insert(p);
      if (p == name) {
        throw ConfigError(s.where, "cyclic dependency: " + name + "." + r.name + " -> " + name + "." + r.name);
      }
    }
  }
  std::set<std::string> ready;
  for (const auto& [name, w] : waitsFor)
    if (w.empty()) ready.insert(name);
  while (!ready.empty()) {
    const std::string next = *ready.begin();
    ready.erase(ready.begin());
    order_.push_back(next);
    for (auto& [name, w] : waitsFor) {
      if (w.erase(next) && w.empty()) ready.insert(name);
    }
    waitsFor.erase(next);
  }
  if (!waitsFor.empty()) {
    std::vector<std::string> remaining;
    for (const auto& [name, w] : waitsFor) remaining.push_back(name);
    throw ConfigError(file + ": " + describeCycle(remaining, selected, providerOf_));
  }

  // 5. Blackboard and binding. Platform entries first, then outputs, then optional inputs.
  for (const auto& d : platform.provides) blackboard_.add(d.name, *d.type);
  for (const auto& name : order_)
    for (const auto& d : selected[name].info->provides) blackboard_.add(d.name, *d.type);
  for (const auto& name : order_) {
    for (const auto& d : selected[name].info->uses) blackboard_.add(d.name, *d.type);
    for (const auto& d : selected[name].requires_) blackboard_.add(d.name, *d.type);
  }
  for (const auto& d : platform.reads) blackboard_.add(d.name, *d.type);

  for (const auto& name : order_) {
    const Selected& s = selected[name];
    auto module = created[name];
    module->bind(*s.info);
    auto bindHandles = [&](const std::vector<Dependency>& deps) {
      for (const auto& d : deps) d.bind(*module, blackboard_.find(d.name)->data.get(), providerOf_.count(d.name) != 0);
    };
    bindHandles(s.info->provides);
    bindHandles(s.info->requires_);
    bindHandles(s.info->uses);
    for (const auto& named : s.info->requiresNamedBy) {
      std::vector<const void*> values;
      for (const auto& n : s.info->parameter(named.parameter)->strings(module->parameterStorage()))
        values.push_back(blackboard_.find(n)->data.get());
      named.bind(*module, values);
    }
    instances_.push_back({module, s.info});
    timings_.push_back({name, {}});
  }
  for (auto& instance : instances_) {
    try {
      instance.module->runInitialize();
    } catch (const std::invalid_argument& e) {
      throw ConfigError(file + ": module '" + instance.info->name + "': " + e.what());
    }
  }
}

std::string Pipeline::providerOf(const std::string& representation) const {
  auto it = providerOf_.find(representation);
  return it == providerOf_.end() ? std::string() : it->second;
}

void Pipeline::setParameter(const std::string& module, const std::string& parameter, const YAML::Node& value) {
  const auto instance =
      std::find_if(instances_.begin(), instances_.end(), [&](const Instance& i) { return i.info->name == module; });
  if (instance == instances_.end())
    throw ConfigError("parameters for unknown module '" + module + "'" + didYouMean(module, order_));
  const ParameterSpec* spec = instance->info->parameter(parameter);
  if (!spec) {
    std::vector<std::string> names;
    for (const auto& p : instance->info->parameters) names.push_back(p.name);
    throw ConfigError("unknown parameter '" + parameter + "' of module '" + module + "'" +
                      didYouMean(parameter, names));
  }
  for (const auto& named : instance->info->requiresNamedBy) {
    if (named.parameter == parameter) {
      throw ConfigError("parameter '" + module + "." + parameter +
                        "' names the module's inputs and cannot change while it runs");
    }
  }
  try {
    spec->apply(instance->module->parameterStorage(), value);
  } catch (const ParameterError& e) {
    throw ConfigError("parameter '" + module + "." + parameter + "' " + e.what());
  }
}

void Pipeline::runCycle() {
  if (realtime_) {
    const std::int64_t now = steadyNanoseconds();
    if (nextStart_ > now) std::this_thread::sleep_for(std::chrono::nanoseconds(nextStart_ - now));
    nextStart_ = std::max(nextStart_, now) + static_cast<std::int64_t>(cycleTime_ * 1e9);
  }
  const std::int64_t start = steadyNanoseconds();
  std::int64_t before = start;
  std::size_t slowest = 0;
  std::int64_t slowestTime = -1;
  for (std::size_t i = 0; i < instances_.size(); ++i) {
    try {
      instances_[i].module->update();
    } catch (const std::exception& e) {
      throw std::runtime_error("module '" + instances_[i].info->name + "' failed in cycle " + std::to_string(cycles_) +
                               ": " + e.what());
    }
    const std::int64_t after = steadyNanoseconds();
    timings_[i].time.add(after - before);
    if (after - before > slowestTime) {
      slowestTime = after - before;
      slowest = i;
    }
    before = after;
  }
  const std::int64_t total = before - start;
  cycleTimes_.add(total);
  ++cycles_;
  if (static_cast<double>(total) * 1e-9 > cycleTime_) {
    ++overruns_;
    if (warnings_ < 20) {
      std::string message =
          "cycle " + std::to_string(cycles_ - 1) + " took " + formatNumber(static_cast<double>(total) * 1e-6) +
          " ms (budget " + formatNumber(cycleTime_ * 1e3) +
          " ms); slowest module: " + (instances_.empty() ? std::string("none") : instances_[slowest].info->name) +
          " (" + formatNumber(static_cast<double>(slowestTime) * 1e-6) + " ms)";
      if (++warnings_ == 20) message += "; further overrun warnings suppressed";
      if (warn_) {
        warn_(message);
      } else {
        std::cerr << "warning: " << message << '\n';
      }
    }
  }
}

}  // namespace fovea
