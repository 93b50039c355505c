// armando check CASE.yaml [--set KEY=VALUE ...] [--print]
#include <cstdio>
#include <string>
#include <vector>

#include "armando/build_model.hpp"
#include "armando/case.hpp"
#include "armando/eos.hpp"
#include "armando/heating_supply.hpp"
#include "armando/model_check.hpp"
#include "armando/plugin_loader.hpp"
#include "armando/setup.hpp"
#include "armando/setup_estimate.hpp"
#include "armando/writer_fields.hpp"
#include "cli.hpp"
#include "commands.hpp"

namespace armando::app {

int cmd_check(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    std::printf(
        "usage: armando check CASE.yaml [--set KEY=VALUE ...] [--print] [--no-memory-check]\n"
        "Validate a case against every model's declared parameters, construct every model\n"
        "and build the initial particles as a run would (nothing runs, nothing is written);\n"
        "print the particle count and the memory estimate.\n"
        "  --print             write the resolved case as YAML with every default filled in\n"
        "  --no-memory-check   build the particles even past the memory estimate\n");
    return exit_ok;
  }
  return guarded([&]() -> int {
    std::string file;
    std::vector<std::string> sets;
    bool print = false, no_memory_check = false;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--print")
        print = true;
      else if (a == "--no-memory-check")
        no_memory_check = true;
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
    setup_logging(true);  // the setup's warnings on stderr, as a run gives them
    const Case c = load_case(file, sets, global_registry());
    construct_models(c, global_registry());
    check_heating_supply(c, global_registry());
    // The particles as the run would make them: what the run would refuse, check refuses.
    const SetupEstimate est = estimate_setup(c);
    check_memory(est, no_memory_check);
    std::vector<std::shared_ptr<Eos>> eos;
    for (const auto& m : c.materials) eos.push_back(build_model<Eos>(c, m.eos, global_registry()));
    ParticleSet ps = make_particles(c, eos);
    add_model_output_fields(ps, c);
    check_writer_fields(c, ps);
    if (print)
      std::fputs(c.resolved_yaml().c_str(), stdout);
    else
      std::printf(
          "%s: ok (%dD, %zu materials, %zu terms, %zu particle regions, %zu particles)\n"
          "estimate before building: %s\n",
          file.c_str(), c.dim, c.materials.size(), c.terms.size(), c.regions.size(), ps.n_real,
          describe_estimate(est).c_str());
    return exit_ok;
  });
}

}  // namespace armando::app
