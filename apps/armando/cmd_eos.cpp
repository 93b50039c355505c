// armando eos NAME KEY=VALUE... --rho R --e E [--json]
// One state of an equation of state: p [Pa] and c [m/s], the same code path as a run
// (registry lookup by name, parameter validation, Eos::compute).
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <string>

#include "armando/eos.hpp"
#include "armando/error.hpp"
#include "armando/plugin_loader.hpp"
#include "cli.hpp"
#include "commands.hpp"

namespace armando::app {

namespace {

void print_usage() {
  std::printf(
      "usage: armando eos NAME [KEY=VALUE ...] --rho RHO --e E [--json]\n"
      "\n"
      "Pressure and sound speed of equation of state NAME at density RHO [kg/m^3] and\n"
      "specific internal energy E [J/kg]. KEY=VALUE set the model's parameters (SI), checked\n"
      "as in a case file; `armando describe eos/NAME` lists them.\n"
      "  --json    print {\"p\": ..., \"c\": ...} at full precision\n"
      "\n"
      "example: armando eos shock rho0=13540 c0=1490 gamma0=1.96 s=2.047 --rho 13600 --e 0\n");
  std::printf("\nequations of state:\n");
  try {
    const Registry& r = global_registry();
    for (const auto& name : r.names("eos"))
      std::printf("  %-14s %s\n", name.c_str(), r.find("eos", name).doc.c_str());
  } catch (const std::exception& e) {
    std::printf("  (plugins could not be loaded: %s)\n", e.what());
  }
}

double parse_number(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw InputError(option + " needs a finite number, got '" + text + "'");
  return v;
}

struct Request {
  std::string model;
  std::map<std::string, std::string> params;
  std::optional<double> rho, e;
  bool json = false;
};

Request parse(int argc, char** argv) {
  Request q;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    // --rho R, --rho=R, --e E, --e=E
    auto value_of = [&](const std::string& opt) -> std::optional<std::string> {
      if (a == opt) {
        if (i + 1 >= argc) throw InputError(opt + " needs a value");
        return std::string(argv[++i]);
      }
      if (a.rfind(opt + "=", 0) == 0) return a.substr(opt.size() + 1);
      return std::nullopt;
    };
    if (auto v = value_of("--rho")) {
      q.rho = parse_number("--rho", *v);
    } else if (auto w = value_of("--e")) {
      q.e = parse_number("--e", *w);
    } else if (a == "--json") {
      q.json = true;
    } else if (a.rfind("--", 0) == 0) {
      throw InputError("eos: unknown option '" + a + "' (options: --rho, --e, --json, --help)");
    } else if (const auto eq = a.find('='); eq != std::string::npos) {
      const std::string key = a.substr(0, eq);
      if (key.empty()) throw InputError("eos: '" + a + "' has no parameter name before '='");
      if (q.params.count(key)) throw InputError("eos: parameter '" + key + "' given twice");
      q.params[key] = a.substr(eq + 1);
    } else if (q.model.empty()) {
      q.model = a;
    } else {
      throw InputError("eos: unexpected argument '" + a +
                       "' (parameters are KEY=VALUE; the model is '" + q.model + "')");
    }
  }
  if (q.model.empty()) throw InputError("eos: no model named (armando eos --help)");
  if (!q.rho) throw InputError("eos: --rho (density, kg/m^3) is required");
  if (!q.e) throw InputError("eos: --e (specific internal energy, J/kg) is required");
  if (!(*q.rho > 0.0)) throw InputError("eos: --rho must be positive");
  return q;
}

int run(int argc, char** argv) {
  const Request q = parse(argc, argv);
  const Registry& r = global_registry();
  const auto& entry = r.find("eos", q.model);
  const Params params = Params::from_strings(q.params, entry.params, "eos '" + q.model + "'");
  ModelContext ctx;
  ctx.registry = &r;
  ctx.owner = "eos";
  const auto eos = r.create<Eos>(q.model, params, ctx);
  double p = 0.0, c = 0.0;
  try {
    eos->state(*q.rho, *q.e, p, c);
  } catch (const RunError& e) {
    // Here the state comes straight from the command line: it is the input that is wrong.
    throw InputError(e.what());
  }
  if (!std::isfinite(p) || !std::isfinite(c))
    throw InputError("eos '" + q.model + "' gives no finite state at this density and energy");
  if (q.json)
    std::printf("{\"p\": %.17g, \"c\": %.17g}\n", p, c);
  else
    std::printf("p = %.10g Pa  c = %.10g m/s\n", p, c);
  return exit_ok;
}

}  // namespace

int cmd_eos(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    print_usage();
    return exit_ok;
  }
  return guarded([&] { return run(argc, argv); });
}

}  // namespace armando::app
