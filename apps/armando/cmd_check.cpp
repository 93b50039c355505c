// armando check CASE.yaml [--set KEY=VALUE ...] [--print]
#include <cstdio>
#include <string>
#include <vector>

#include "armando/case.hpp"
#include "armando/heating_supply.hpp"
#include "armando/model_check.hpp"
#include "armando/plugin_loader.hpp"
#include "cli.hpp"
#include "commands.hpp"

namespace armando::app {

int cmd_check(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    std::printf(
        "usage: armando check CASE.yaml [--set KEY=VALUE ...] [--print]\n"
        "Validate a case against every model's declared parameters and construct every\n"
        "model as a run would (nothing runs, nothing is written).\n"
        "  --print   write the resolved case as YAML with every default filled in\n");
    return exit_ok;
  }
  return guarded([&]() -> int {
    std::string file;
    std::vector<std::string> sets;
    bool print = false;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--print")
        print = true;
      else if (a == "--set") {
        if (i + 1 >= argc) throw InputError("--set needs KEY=VALUE");
        sets.push_back(argv[++i]);
      } else if (!a.empty() && a[0] == '-')
        throw InputError("check: unknown option '" + a + "'");
      else if (file.empty())
        file = a;
      else
        throw InputError("check: more than one case file given");
    }
    if (file.empty()) throw InputError("check: no case file given (armando check CASE.yaml)");
    const Case c = load_case(file, sets, global_registry());
    construct_models(c, global_registry());
    check_heating_supply(c, global_registry());
    if (print)
      std::fputs(c.resolved_yaml().c_str(), stdout);
    else
      std::printf("%s: ok (%dD, %zu materials, %zu terms, %zu particle regions)\n", file.c_str(),
                  c.dim, c.materials.size(), c.terms.size(), c.regions.size());
    return exit_ok;
  });
}

}  // namespace armando::app
