#include "fovea/Registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include "fovea/Module.h"
#include "fovea/Text.h"

namespace fovea {

namespace fs = std::filesystem;

Registry::Registry(const std::vector<fs::path>& searchPath) {
  for (const auto& p : searchPath) add(p);
}

Registry::~Registry() = default;

std::vector<fs::path> Registry::defaultSearchPath(const std::vector<fs::path>& extra) {
  std::vector<fs::path> path;
  std::error_code ec;
  const fs::path program = boost::dll::program_location(ec);
  if (!ec) path.push_back(program.parent_path().parent_path() / "lib" / "fovea" / "plugins");
  if (const char* env = std::getenv("FOVEA_PLUGIN_PATH")) {
    std::stringstream list(env);
    for (std::string dir; std::getline(list, dir, ':');)
      if (!dir.empty()) path.emplace_back(dir);
  }
  path.insert(path.end(), extra.begin(), extra.end());
  return path;
}

void Registry::add(const fs::path& directoryOrFile) {
  std::error_code ec;
  if (fs::is_regular_file(directoryOrFile, ec)) {
    load(directoryOrFile);
    return;
  }
  if (!fs::is_directory(directoryOrFile, ec)) return;  // absent search directories are normal
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(directoryOrFile, ec))
    if (entry.path().extension() == ".so") files.push_back(entry.path());
  std::sort(files.begin(), files.end());  // load order decides nothing, but keep it reproducible
  for (const auto& f : files) load(f);
}

void Registry::load(const fs::path& file) {
  for (const auto& p : plugins_)
    if (fs::equivalent(p.file, file)) return;
  auto library = std::make_shared<boost::dll::shared_library>();
  boost::dll::fs::error_code ec;
  dlerror();
  // rtld_now: a missing symbol is reported here, with its name, rather than at the first call.
  library->load(file, ec, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  if (ec) {
    const char* reason = dlerror();
    std::string why = reason ? reason : ec.message();
    // dlerror() repeats the file name; keep only the loader's reason.
    const std::string prefix = file.string() + ": ";
    if (why.rfind(prefix, 0) == 0) why.erase(0, prefix.size());
    failures_.push_back({file, "cannot load plugin: " + why});
    return;
  }
  if (!library->has("fovea_abi_version") || !library->has("fovea_module_info")) {
    failures_.push_back({file, "not a fovea plugin (no fovea_abi_version/fovea_module_info symbols)"});
    return;
  }
  const int abi = library->get<const int>("fovea_abi_version");
  if (abi != kAbiVersion) {
    failures_.push_back({file, "plugin built against framework ABI version " + std::to_string(abi) +
                                   ", but this fovea has ABI version " + std::to_string(kAbiVersion) +
                                   "; rebuild the plugin"});
    return;
  }
  const ModuleInfo* info = nullptr;
  try {
    info = library->get<const ModuleInfo*()>("fovea_module_info")();
  } catch (const std::exception& e) {
    failures_.push_back({file, std::string("module declaration failed: ") + e.what()});
    return;
  }
  if (const Plugin* other = plugin(info->name)) {
    failures_.push_back({file, "module '" + info->name + "' is already loaded from " + other->file.string()});
    return;
  }
  plugins_.push_back({file, std::move(library), info});
}

const Registry::Plugin* Registry::plugin(std::string_view name) const {
  for (const auto& p : plugins_)
    if (p.info->name == name) return &p;
  return nullptr;
}

const ModuleInfo* Registry::find(std::string_view name) const {
  const Plugin* p = plugin(name);
  return p ? p->info : nullptr;
}

std::vector<const ModuleInfo*> Registry::modules() const {
  std::vector<const ModuleInfo*> out;
  for (const auto& p : plugins_) out.push_back(p.info);
  std::sort(out.begin(), out.end(), [](const ModuleInfo* a, const ModuleInfo* b) { return a->name < b->name; });
  return out;
}

std::vector<std::string> Registry::names() const {
  std::vector<std::string> out;
  for (const auto* m : modules()) out.push_back(m->name);
  return out;
}

const fs::path& Registry::fileOf(std::string_view name) const {
  const Plugin* p = plugin(name);
  if (!p) throw std::out_of_range("unknown module '" + std::string(name) + "'");
  return p->file;
}

const TypeOps* Registry::findType(std::string_view typeName) const {
  for (const auto& p : plugins_) {
    for (const auto* list : {&p.info->requires_, &p.info->uses, &p.info->provides}) {
      for (const auto& d : *list)
        if (d.type->name == typeName) return d.type;
    }
    for (const auto& d : p.info->requiresNamedBy)
      if (d.type->name == typeName) return d.type;
  }
  return nullptr;
}

std::shared_ptr<ModuleBase> Registry::create(std::string_view name) const {
  const Plugin* p = plugin(name);
  if (!p) throw std::out_of_range("unknown module '" + std::string(name) + "'" + didYouMean(name, names()));
  // The deleter owns a reference to the library, so the code of the instance's destructor is
  // still mapped when it runs.
  std::shared_ptr<boost::dll::shared_library> library = p->library;
  ModuleBase* raw = p->info->create().release();
  return std::shared_ptr<ModuleBase>(raw, [library](ModuleBase* m) { delete m; });
}

}  // namespace fovea
