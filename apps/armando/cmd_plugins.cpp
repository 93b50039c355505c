// armando plugins [--plugin LIB.so ...]: one line per registered model.
#include <cstdio>
#include <string>

#include "armando/plugin_loader.hpp"
#include "cli.hpp"
#include "commands.hpp"

namespace armando::app {

int cmd_plugins(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    std::printf(
        "usage: armando plugins [--plugin LIB.so ...]\n"
        "One line per registered model: category/name, its library, its summary.\n"
        "Plugins load from the build's plugin folder, the installation's, ARMANDO_PLUGIN_PATH\n"
        "and each --plugin given.\n");
    return exit_ok;
  }
  return guarded([&]() -> int {
    Registry& reg = global_registry();
    PluginLoader extra(reg);
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--plugin" && i + 1 < argc)
        extra.load_library(argv[++i]);
      else
        throw InputError("plugins: unknown argument '" + a + "'");
    }
    for (const auto* e : reg.all())
      std::printf("%-32s %s  %s\n", (e->category + "/" + e->name).c_str(), e->library.c_str(),
                  e->doc.c_str());
    if (reg.all().empty()) {
      std::fprintf(stderr, "armando: no plugin found; searched:");
      for (const auto& d : PluginLoader::default_folders()) std::fprintf(stderr, " %s", d.c_str());
      std::fprintf(stderr, "\n");
      return exit_run_failed;
    }
    return exit_ok;
  });
}

}  // namespace armando::app
