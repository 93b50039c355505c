// armando export-legacy CASE.yaml -o DIR [--set K=V ...] [--json]
//
// Writes a case as a legacy folder (input.sph, f_*.dat, v_*.dat, fluka_binning) for the old
// code, through the same tables import-legacy reads with, so import -> export -> import
// reproduces every number. Settings the legacy options cannot express are listed (and the
// nearest legacy setting written); a case that does not fit at all (no fixed dt) is refused.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <system_error>

#include "armando/build_model.hpp"
#include "armando/case.hpp"
#include "armando/eos.hpp"
#include "armando/error.hpp"
#include "armando/io/atomic_file.hpp"
#include "armando/io/particle_file.hpp"
#include "armando/plugin_loader.hpp"
#include "armando/setup.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "legacy_files.hpp"
#include "legacy_tables.hpp"

namespace armando::app {

namespace fs = std::filesystem;

namespace {

void print_usage() {
  std::printf(
      "usage: armando export-legacy CASE.yaml -o DIR [--set KEY=VALUE ...] [--json]\n"
      "Write a case as a legacy ARMANDO folder (input.sph, f_*.dat, v_*.dat). Settings the\n"
      "legacy options cannot express are listed. Mapping tables: docs/legacy.md.\n");
}

std::string g17(double v) { return legacy::exact_number(v); }

struct Export {
  std::string sph;
  std::vector<std::string> misfits;
  legacy::ParticleSetFiles real, virt;
  std::string fluka_file;  // to copy, "" when none
};

Export build_export(const Case& c, Registry& reg) {
  Export ex;
  auto& mis = ex.misfits;
  std::string s;
  const auto code = [&](const std::string& key, const std::string& value) {
    int k = legacy::code_for(key, value);
    if (k < 0) {
      mis.push_back(key + ": '" + value + "' has no legacy code");
      k = 0;
      for (const auto& o : legacy::option_codes())
        if (o.key == key) {
          mis.back() += "; wrote " + std::to_string(o.code) + " (" + o.value + ")";
          break;
        }
    }
    return k;
  };
  // The option flags, as the 2008 interface laid them out.
  const ModelChoice* pressure = nullptr;
  std::map<std::string, const ModelChoice*> terms;
  for (const auto& t : c.terms) {
    if (t.type == "pressure")
      pressure = &t;
    else
      terms[t.type] = &t;
  }
  const int pa = pressure ? code("PA_SPH", pressure->params.string("form")) : 1;
  if (!pressure) mis.push_back("no pressure term: the old code always has one (PA_SPH 1 written)");
  s += "PA_SPH " + std::to_string(pa) + "\n";
  s += "NNPS " + std::to_string(code("NNPS", c.nnps.type)) + "\n";
  s += "SLE " + std::to_string(code("SLE", c.smoothing.type)) + "\n";
  if (c.smoothing.type == "density" && c.smoothing.params.real("factor") != legacy::book_h_factor)
    mis.push_back("smoothing/density factor " + g17(c.smoothing.params.real("factor")) +
                  ": the old code uses " + g17(legacy::book_h_factor));
  s += "SKF " + std::to_string(code("SKF", c.kernel.type)) + "\n";
  s += "DENS_METHOD " + std::to_string(code("DENS_METHOD", c.density.type)) + "\n";
  if (c.integrator.type != "leapfrog")
    mis.push_back("integrator " + c.integrator.type + ": the old code has leap-frog only");

  const auto has = [&](const char* t) { return terms.count(t) != 0; };
  const auto check_param = [&](const char* term, const char* p, double book) {
    if (has(term) && terms[term]->params.real(p) != book)
      mis.push_back(std::string(term) + "." + p + " = " + g17(terms[term]->params.real(p)) +
                    ": the old code uses " + g17(book));
  };
  s += std::string("AVG_VEL ") + (has("xsph") ? "1" : "0") + "\n";
  check_param("xsph", "epsilon", legacy::book_xsph_epsilon);

  std::string wall_model;
  for (const auto& b : c.boundaries) {
    if (!wall_model.empty()) mis.push_back("several boundary models: the old code has one");
    wall_model = b.type;
  }
  const bool ghost = wall_model == "ghost";
  if (!wall_model.empty() && wall_model != "ghost" && wall_model != "repulsive" &&
      wall_model != "fixed_particles")
    mis.push_back("boundary/" + wall_model +
                  " has no legacy form (its particles written as "
                  "virtual particles)");
  s += std::string("V_PART ") + (wall_model.empty() ? "0" : "1") + "\n";
  s += std::string("G_PART ") + (ghost ? "1" : "0") + "\n";
  s += std::string("VISC ") + (has("viscosity") ? "1" : "0") + "\n";
  s += std::string("ART_VISC ") + (has("artificial_viscosity") ? "1" : "0") + "\n";
  check_param("artificial_viscosity", "alpha", legacy::book_av_alpha);
  check_param("artificial_viscosity", "beta", legacy::book_av_beta);
  check_param("artificial_viscosity", "eta2", legacy::book_av_eta2);
  s += std::string("ART_HEAT ") + (has("artificial_heat") ? "1" : "0") + "\n";
  check_param("artificial_heat", "g1", legacy::book_heat_g1);
  check_param("artificial_heat", "g2", legacy::book_heat_g2);
  const ModelChoice* fluka = nullptr;
  for (const auto& src : c.sources) {
    if (src.type == "fluka" && !fluka)
      fluka = &src;
    else
      mis.push_back("source/" + src.type + " has no legacy form (left out)");
  }
  s += std::string("EXT_HEAT ") + (fluka && has("heating") ? "1" : "0") + "\n";
  s += std::string("GRAVITY ") + (has("gravity") ? "1" : "0") + "\n";
  if (has("gravity") && terms["gravity"]->params.given("g"))
    mis.push_back("gravity.g set explicitly: the old code uses -9.81 along the last axis");
  for (const auto& [t, m] : terms)
    if (t != "xsph" && t != "viscosity" && t != "artificial_viscosity" && t != "artificial_heat" &&
        t != "gravity" && t != "heating")
      mis.push_back("term " + t + " has no legacy switch (left out)");

  const double dt = c.time.real("dt");
  long steps = c.time.integer("steps");
  if (!(dt > 0))
    throw InputError(c.file.string() +
                     ": time.dt is 0 (CFL-driven); the old code needs a fixed "
                     "TIMESTEP: export with --set time.dt=VALUE");
  if (steps <= 0) steps = std::lround(std::ceil(c.time.real("end_time") / dt));
  s += "TIMESTEP " + g17(dt) + "\nSTEPS " + std::to_string(steps) + "\n";
  long refresh = 1;
  if (c.nnps.type == "linked_list") refresh = c.nnps.params.integer("refresh");
  s += "REFRESH " + std::to_string(refresh) + "\n";
  const long save = c.writers.empty() ? std::max(1L, steps / 20) : c.writers.front().every;
  s += "SAVESTEP " + std::to_string(save) + "\n";
  if (fluka) {
    const Params& f = fluka->params;
    const auto& tr = f.reals("translation");
    s += "TRFLUKA " + g17(tr.at(0)) + " " + g17(tr.at(1)) + " " + g17(tr.at(2)) + "\n";
    s += "SFFLUKA " + g17(f.real("size_factor")) + "\nEFFLUKA " + g17(f.real("energy_factor")) +
         "\nNPFLUKA " + g17(f.real("primaries")) + "\nDTFLUKA " + g17(f.real("duration")) + "\n";
    ex.fluka_file = (c.dir / f.string("file")).string();
    // The old code deposited at constant power from t = 0, at the initial positions.
    if (f.has("profile") && f.string("profile") != "constant")
      mis.push_back("source/fluka profile '" + f.string("profile") +
                    "': the old code deposits at constant power (DTFLUKA)");
    if (f.has("start") && f.real("start") != 0)
      mis.push_back("source/fluka start " + g17(f.real("start")) + " s: the old code starts at 0");
    if (f.has("resample_every") && f.integer("resample_every") != 0)
      mis.push_back("source/fluka resample_every: the old code samples the initial positions only");
    if (f.has("detector") && !f.string("detector").empty())
      mis.push_back("source/fluka detector '" + f.string("detector") +
                    "': the old code reads the file's first binning");
  }

  // Materials: the k-th material of an EOS family gets number first + k.
  std::vector<int> number(c.materials.size(), 0);
  std::map<std::string, int> next;
  for (std::size_t k = 0; k < c.materials.size(); ++k) {
    const auto& m = c.materials[k];
    const legacy::EosFamily* fam = legacy::family_of(m.eos.type);
    if (!fam)
      throw InputError(c.file.string() + ": material '" + m.name + "' uses eos/" + m.eos.type +
                       ", which has no legacy material number (ideal_gas, polynomial, shock, "
                       "puff do)");
    const int n = fam->first + next[fam->eos]++;
    if (n > fam->last)
      throw InputError(c.file.string() + ": more than 10 " + fam->eos +
                       " materials; the legacy numbering has room for 10");
    number[k] = n;
    s += "MAT " + std::to_string(n) + " 1 " + std::to_string(fam->params.size());
    for (const auto& p : fam->params) {
      s += ' ';
      s += g17(m.eos.params.real(p));
    }
    s += "\n";
    for (const auto& [key, v] : m.eos.params.values())
      if (std::find(fam->params.begin(), fam->params.end(), key) == fam->params.end() &&
          m.eos.params.given(key))
        mis.push_back("material '" + m.name + "': " + key + " has no legacy MAT parameter");
  }
  ex.sph = s;

  // Particles, built as a run would build them.
  std::vector<std::shared_ptr<Eos>> eos;
  for (const auto& m : c.materials) eos.push_back(build_model<Eos>(c, m.eos, reg));
  const ParticleSet ps = make_particles(c, eos);
  const ExtraField* normal = ps.has_field("normal") ? &ps.field("normal") : nullptr;
  ex.real.dim = ex.virt.dim = c.dim;
  bool wall_without_normal = false;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      const bool wall = ps.kind[i] == Kind::wall;
      if (wall != (pass == 1)) continue;
      legacy::Row r;
      for (int a = 0; a < 3; ++a) {
        r.x[a] = ps.x[a][i];
        r.v[a] =
            wall ? (normal ? normal->data[3 * i + static_cast<std::size_t>(a)] : 0.0) : ps.v[a][i];
      }
      if (wall && !normal) wall_without_normal = true;
      r.m = ps.m[i];
      r.rho = ps.rho[i];
      r.p = ps.p[i];
      r.e = ps.e[i];
      r.h = ps.h[i];
      const int mat = number[static_cast<std::size_t>(ps.material[i])];
      r.material = wall ? -mat : mat;
      (wall ? ex.virt : ex.real).rows.push_back(r);
    }
  // Walls given as points (boundary shape: points) are the legacy virtual particles.
  for (const auto& b : c.boundaries) {
    if (!b.params.has("shape") || b.params.string("shape") != "points") continue;
    std::vector<std::string> names;
    const fs::path file = c.dir / b.params.string("points");
    const ParticleSet pts = read_particle_file(file, &names);
    const ExtraField* pn = pts.has_field("normal") ? &pts.field("normal") : nullptr;
    for (std::size_t i = 0; i < pts.n_real; ++i) {
      legacy::Row r;
      for (int a = 0; a < 3; ++a) {
        r.x[a] = pts.x[a][i];
        r.v[a] = pn ? pn->data[3 * i + static_cast<std::size_t>(a)] : 0.0;
      }
      r.m = pts.m[i];
      r.rho = pts.rho[i];
      r.p = pts.p[i];
      r.e = pts.e[i];
      r.h = pts.h[i];
      // The point's material by name, else the case's first.
      const auto k = static_cast<std::size_t>(pts.material[i]);
      int mat = number.front();
      for (std::size_t q = 0; q < c.materials.size(); ++q)
        if (k < names.size() && c.materials[q].name == names[k]) mat = number[q];
      r.material = -mat;
      ex.virt.rows.push_back(r);
    }
  }
  long idx = 1;
  for (auto& r : ex.real.rows) r.index = idx++;
  for (auto& r : ex.virt.rows) r.index = idx++;
  if (wall_without_normal)
    mis.push_back("wall particles without a 'normal' field: their v_xv.dat normals are 0");
  if (!ex.virt.rows.empty() && wall_model.empty())
    mis.push_back("wall particles but no boundary model: written as virtual particles");
  return ex;
}

}  // namespace

int cmd_export_legacy(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    print_usage();
    return exit_ok;
  }
  return guarded([&]() -> int {
    std::string file, out_dir;
    std::vector<std::string> sets;
    bool json = false;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "-o" || a == "--output" || a == "--set") {
        if (i + 1 >= argc) throw InputError("export-legacy: " + a + " needs a value");
        if (a == "--set")
          sets.push_back(argv[++i]);
        else
          out_dir = argv[++i];
      } else if (a == "--json") {
        json = true;
      } else if (!a.empty() && a[0] == '-') {
        throw InputError("export-legacy: unknown option '" + a + "' (known: -o, --set, --json)");
      } else if (file.empty()) {
        file = a;
      } else {
        throw InputError("export-legacy: more than one case file given");
      }
    }
    if (file.empty() || out_dir.empty())
      throw InputError("export-legacy: usage: armando export-legacy CASE.yaml -o DIR");
    Registry& reg = global_registry();
    const Case c = load_case(file, sets, reg);
    const Export ex = build_export(c, reg);
    const fs::path out(out_dir);
    if (fs::exists(out / "input.sph"))
      throw InputError("export-legacy: " + (out / "input.sph").string() +
                       " exists; choose an empty folder");
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw RunError("cannot create " + out.string() + ": " + ec.message());
    legacy::write_particle_set(out, "f", ex.real);
    if (!ex.virt.rows.empty()) legacy::write_particle_set(out, "v", ex.virt);
    if (!ex.fluka_file.empty()) {
      fs::copy_file(ex.fluka_file, out / "fluka_binning", fs::copy_options::overwrite_existing, ec);
      if (ec) throw RunError("cannot copy " + ex.fluka_file + ": " + ec.message());
    }
    AtomicFile sph(out / "input.sph");
    sph.write(ex.sph);
    sph.commit();
    if (json) {
      std::string m = "[";
      for (std::size_t k = 0; k < ex.misfits.size(); ++k)
        m += (k ? ", " : "") + json_string(ex.misfits[k]);
      std::printf(
          "{\"folder\": %s, \"particles\": %zu, \"virtual_particles\": %zu, "
          "\"does_not_fit\": %s]}\n",
          json_string(out.string()).c_str(), ex.real.rows.size(), ex.virt.rows.size(), m.c_str());
    } else {
      std::printf("exported %s -> %s: %zu particles, %zu virtual particles\n", file.c_str(),
                  out.string().c_str(), ex.real.rows.size(), ex.virt.rows.size());
      for (const auto& m : ex.misfits) std::printf("  does not fit: %s\n", m.c_str());
    }
    return exit_ok;
  });
}

}  // namespace armando::app
