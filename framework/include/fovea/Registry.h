#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fovea/Declaration.h"

namespace boost::dll {
class shared_library;
}

namespace fovea {

class ModuleBase;

struct PluginFailure {
  std::filesystem::path file;
  std::string reason;
  std::string message() const { return file.string() + ": " + reason; }
};

/// The module plugins found on a search path.
///
/// Lifetime rule: a plugin library stays loaded for as long as the Registry exists or any module
/// instance created from it exists (each instance holds a reference to its library), so a
/// pipeline may outlive the registry that built it.
class Registry {
 public:
  /// Scans each directory for `*.so` files and loads every fovea plugin in it. Files that are not
  /// loadable or not compatible are recorded in failures(), never thrown.
  explicit Registry(const std::vector<std::filesystem::path>& searchPath);
  ~Registry();
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  /// `<dir of this program>/../lib/fovea/plugins` (the same in the build and the install tree),
  /// then every directory in FOVEA_PLUGIN_PATH (colon-separated), then `extra`.
  static std::vector<std::filesystem::path> defaultSearchPath(const std::vector<std::filesystem::path>& extra = {});

  /// Loads one more directory or plugin file.
  void add(const std::filesystem::path& directoryOrFile);

  const ModuleInfo* find(std::string_view name) const;
  std::vector<const ModuleInfo*> modules() const;  ///< sorted by name
  std::vector<std::string> names() const;
  const std::filesystem::path& fileOf(std::string_view name) const;
  const std::vector<PluginFailure>& failures() const { return failures_; }

  /// The type operations of a representation type that some loaded module reads or writes, or
  /// nullptr (used to restore logged representations without knowing any of them).
  const TypeOps* findType(std::string_view typeName) const;

  /// A new instance of the module; it keeps its plugin library loaded.
  std::shared_ptr<ModuleBase> create(std::string_view name) const;

 private:
  struct Plugin {
    std::filesystem::path file;
    std::shared_ptr<boost::dll::shared_library> library;
    const ModuleInfo* info = nullptr;
  };
  void load(const std::filesystem::path& file);
  const Plugin* plugin(std::string_view name) const;
  std::vector<Plugin> plugins_;
  std::vector<PluginFailure> failures_;
};

}  // namespace fovea
