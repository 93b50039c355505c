// Finds plugin libraries and lets them register their models.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "armando/registry.hpp"

namespace armando {

class PluginLoader {
 public:
  explicit PluginLoader(Registry& r) : registry_(r) {}

  // The folders searched by default, in order: the build tree's plugin folder, the
  // installation's (next to the executable: ../lib/armando/plugins), then each folder of
  // ARMANDO_PLUGIN_PATH (':'-separated).
  static std::vector<std::filesystem::path> default_folders();

  // Load every lib*.so in the default folders (each library once).
  void load_default();
  // Load every lib*.so in a folder (missing folder: ignored).
  void load_folder(const std::filesystem::path& dir);
  // Load one library. Errors (InputError, naming the file): not found, not loadable, no
  // armando entry point ("not an armando plugin"), ABI mismatch, duplicate model name.
  void load_library(const std::filesystem::path& file);

  const std::vector<std::filesystem::path>& loaded() const { return loaded_; }

 private:
  Registry& registry_;
  std::vector<std::filesystem::path> loaded_;
};

// The process-wide registry with the default plugin folders loaded (once).
Registry& global_registry();

}  // namespace armando
