#include "fovea/Config.h"

#include <algorithm>
#include <fstream>

#include "fovea/YamlMap.h"

namespace fovea {

namespace fs = std::filesystem;

std::string Location::str() const {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
  return s;
}

ConfigError::ConfigError(const Location& where, const std::string& what)
    : std::runtime_error(where.file.empty() ? what : where.str() + ": " + what) {}

Location locationOf(const YAML::Node& node, const std::string& file) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

namespace {

/// What a path that is not a regular file is, for the message.
std::string kindOf(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory:
      return "a directory";
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "of an unknown type";
  }
}

/// `size` is the file's size, or what was read of it before it passed the limit.
ConfigError tooLarge(const fs::path& file, std::uintmax_t size, bool complete) {
  return ConfigError(file.string() + ": too large for a YAML file (" + (complete ? "" : "over ") +
                     std::to_string(size) + " bytes; at most " + std::to_string(kMaxYamlFileSize / (1024 * 1024)) +
                     " MiB)");
}

}  // namespace

YAML::Node loadYamlFile(const fs::path& file) {
  // Checked before opening: opening a FIFO blocks until a writer comes, and /dev/zero never ends.
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (status.type() == fs::file_type::not_found) throw ConfigError(file.string() + ": no such file");
  if (!ec && status.type() != fs::file_type::regular) {
    throw ConfigError(file.string() + ": is " + kindOf(status.type()) + "; a YAML file must be a regular file");
  }
  const std::uintmax_t size = fs::file_size(file, ec);
  if (!ec && size > kMaxYamlFileSize) throw tooLarge(file, size, true);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file.string() + ": cannot read file");
  // Bounded even so: a regular file may grow while it is read, and some (in /proc) report size 0.
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxYamlFileSize) throw tooLarge(file, kMaxYamlFileSize, false);
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(Location{file.string(), e.mark.line + 1, e.mark.column + 1}, "malformed YAML: " + e.msg);
  }
}

fs::path PipelineConfig::path(const std::string& key) const {
  auto it = settings.find(key);
  if (it == settings.end()) throw ConfigError(file.string() + ": no '" + key + "' file configured");
  return it->second.node.as<std::string>();
}

namespace {

const std::vector<std::string> kFrameworkKeys = {"extends", "providers", "parameters", "cycleTime", "pluginPath"};

fs::path resolve(const fs::path& including, const std::string& name) {
  fs::path p(name);
  if (p.is_relative()) p = including.parent_path() / p;
  return p.lexically_normal();
}

void requireMap(const YAML::Node& n, const std::string& file, const std::string& what) {
  if (!n.IsMap()) throw ConfigError(locationOf(n, file), "'" + what + "' must be a map");
}

void merge(PipelineConfig& config, const fs::path& file, const ConfigSchema& schema, std::vector<fs::path>& stack) {
  const fs::path canonical = fs::weakly_canonical(file);
  for (const auto& f : stack) {
    if (f == canonical) throw ConfigError(file.string() + ": 'extends' includes itself in a loop");
  }
  stack.push_back(canonical);
  const YAML::Node root = loadYamlFile(file);
  const std::string name = file.string();
  if (root.IsNull()) {
    stack.pop_back();
    return;
  }
  std::vector<std::string> known = kFrameworkKeys;
  known.insert(known.end(), schema.pathKeys.begin(), schema.pathKeys.end());
  known.insert(known.end(), schema.valueKeys.begin(), schema.valueKeys.end());
  YamlMap(root, name, "", known);  // a map of known keys, else a located error

  if (const YAML::Node ext = root["extends"]) {
    std::vector<YAML::Node> bases;
    if (ext.IsScalar()) {
      bases.push_back(ext);
    } else if (ext.IsSequence()) {
      for (const auto& e : ext) bases.push_back(e);
    } else {
      throw ConfigError(locationOf(ext, name), "'extends' must be a file name or a list of file names");
    }
    for (const auto& b : bases) {
      const fs::path base = resolve(file, b.as<std::string>());
      std::error_code ec;
      if (!fs::exists(base, ec)) {
        throw ConfigError(locationOf(b, name), "extends '" + b.as<std::string>() + "': no such file " + base.string());
      }
      merge(config, base, schema, stack);
    }
  }

  if (const YAML::Node providers = root["providers"]) {
    requireMap(providers, name, "providers");
    for (const auto& kv : providers) {
      if (!kv.second.IsScalar()) {
        throw ConfigError(locationOf(kv.second, name),
                          "provider of '" + kv.first.as<std::string>() + "' must be a module name or 'off'");
      }
      config.providers[kv.first.as<std::string>()] = Located{kv.second, locationOf(kv.second, name)};
    }
  }
  if (const YAML::Node parameters = root["parameters"]) {
    requireMap(parameters, name, "parameters");
    for (const auto& module : parameters) {
      const auto moduleName = module.first.as<std::string>();
      if (module.second.IsNull()) continue;
      requireMap(module.second, name, "parameters." + moduleName);
      auto& target = config.parameters[moduleName];
      config.parameterModules[moduleName] = locationOf(module.first, name);
      for (const auto& p : module.second)
        target[p.first.as<std::string>()] = Located{p.second, locationOf(p.first, name)};
    }
  }
  if (const YAML::Node cycle = root["cycleTime"]) {
    double t = 0;
    if (!cycle.IsScalar() || !YAML::convert<double>::decode(cycle, t) || !(t > 0 && t < 10)) {
      throw ConfigError(locationOf(cycle, name), "'cycleTime' must be a number of seconds in (0, 10), got '" +
                                                     (cycle.IsScalar() ? cycle.Scalar() : std::string("a collection")) +
                                                     "'");
    }
    config.cycleTime = t;
  }
  if (const YAML::Node plugins = root["pluginPath"]) {
    std::vector<YAML::Node> dirs;
    if (plugins.IsScalar()) {
      dirs.push_back(plugins);
    } else if (plugins.IsSequence()) {
      for (const auto& d : plugins) dirs.push_back(d);
    } else {
      throw ConfigError(locationOf(plugins, name), "'pluginPath' must be a directory or a list of directories");
    }
    for (const auto& d : dirs) config.pluginPath.push_back(resolve(file, d.as<std::string>()));
  }
  for (const auto& kv : root) {
    const auto key = kv.first.as<std::string>();
    if (std::find(kFrameworkKeys.begin(), kFrameworkKeys.end(), key) != kFrameworkKeys.end()) continue;
    Located value{kv.second, locationOf(kv.second, name)};
    if (schema.pathKeys.count(key)) {
      if (!kv.second.IsScalar()) throw ConfigError(value.where, "'" + key + "' must be a file name");
      value.node = YAML::Node(resolve(file, kv.second.as<std::string>()).string());
    }
    config.settings[key] = value;
  }
  stack.pop_back();
}

}  // namespace

PipelineConfig loadConfig(const fs::path& file, const ConfigSchema& schema) {
  PipelineConfig config;
  config.file = file;
  std::vector<fs::path> stack;
  merge(config, file, schema, stack);
  return config;
}

}  // namespace fovea
