#include "armando/plugin_loader.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <system_error>

#include "armando/error.hpp"
#include "armando/version.hpp"

namespace armando {

namespace fs = std::filesystem;

namespace {
fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

bool is_shared_library(const fs::path& p) {
  const std::string n = p.filename().string();
  return n.rfind("lib", 0) == 0 && p.extension() == ".so";
}
}  // namespace

std::vector<fs::path> PluginLoader::default_folders() {
  std::vector<fs::path> dirs;
  // An installed armando uses its installation's plugins; a build-tree one the build's.
  // Never both: the same models would be registered twice.
  const fs::path exe = executable_dir();
  std::error_code ec;
  const fs::path installed =
      exe.empty() ? fs::path() : exe.parent_path() / ARMANDO_PLUGIN_INSTALL_SUBDIR;
  if (!installed.empty() && fs::is_directory(installed, ec))
    dirs.push_back(installed);
  else
    dirs.emplace_back(ARMANDO_PLUGIN_BUILD_DIR);
  if (const char* env = std::getenv("ARMANDO_PLUGIN_PATH")) {
    std::string s = env;
    std::size_t start = 0;
    while (start <= s.size()) {
      const std::size_t end = s.find(':', start);
      const std::string part = s.substr(start, end == std::string::npos ? end : end - start);
      if (!part.empty()) dirs.emplace_back(part);
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  return dirs;
}

void PluginLoader::load_default() {
  std::vector<fs::path> seen;
  for (const auto& d : default_folders()) {
    std::error_code ec;
    const fs::path canon = fs::weakly_canonical(d, ec);
    if (std::find(seen.begin(), seen.end(), canon) != seen.end()) continue;
    seen.push_back(canon);
    load_folder(d);
  }
}

void PluginLoader::load_folder(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  std::vector<fs::path> libs;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && is_shared_library(e.path())) libs.push_back(e.path());
  std::sort(libs.begin(), libs.end());
  for (const auto& l : libs) load_library(l);
}

void PluginLoader::load_library(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw InputError("plugin library " + file.string() + " not found");
  // The real path: a library named twice (through a link, a case's `plugins:` and
  // ARMANDO_PLUGIN_PATH, ...) registers its models once.
  const fs::path canon = fs::canonical(file, ec);
  if (registry_.has_library(canon)) return;

  void* handle = dlopen(canon.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* err = dlerror();
    throw InputError("plugin library " + file.string() +
                     " cannot be loaded: " + (err ? err : "unknown error"));
  }
  using AbiFn = int (*)();
  using RegFn = void (*)(Registry&);
  auto abi = reinterpret_cast<AbiFn>(dlsym(handle, "armando_plugin_abi_version"));
  auto reg = reinterpret_cast<RegFn>(dlsym(handle, "armando_plugin_register"));
  if (!abi || !reg) {
    dlclose(handle);
    throw InputError("plugin library " + file.string() +
                     " is not an armando plugin (no armando_plugin_register entry point; "
                     "add ARMANDO_PLUGIN_LIBRARY() to one of its source files)");
  }
  if (abi() != abi_version) {
    const int got = abi();
    dlclose(handle);
    throw InputError("plugin library " + file.string() + " was built for plugin ABI " +
                     std::to_string(got) + " but this armando has ABI " +
                     std::to_string(abi_version) + "; rebuild the plugin");
  }
  registry_.set_current_library(canon.string());
  try {
    reg(registry_);
  } catch (...) {
    registry_.set_current_library("(built in)");
    throw;
  }
  registry_.set_current_library("(built in)");
  registry_.add_library(canon);
  loaded_.push_back(canon);
  // The handle stays open for the life of the process: models' code lives in it.
}

Registry& global_registry() {
  static Registry r;
  static std::once_flag once;
  std::call_once(once, [] {
    PluginLoader l(r);
    l.load_default();
  });
  return r;
}

}  // namespace armando
