#include "legacy_import.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "armando/error.hpp"

namespace armando::app::legacy {

namespace fs = std::filesystem;

namespace {

// Shortest text that reads back to the same double (round trips are exact).
std::string num(double v) {
  std::string s = exact_number(v);
  // YAML reads "1e-05" as a float, but "1e5" may read as a string in some parsers: keep a dot.
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  if (s.find('e') != std::string::npos && s.find('.') == std::string::npos)
    s.insert(s.find('e'), ".0");
  return s;
}

std::string vec(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + num(v[k]);
  return s + "]";
}

// "KEY value" as the legacy file wrote it, for comments.
std::string said(const InputSph& in, const std::string& key) {
  const auto it = in.settings.find(key);
  if (it == in.settings.end()) return key + " absent";
  std::string s = key;
  for (const auto& t : it->second.texts) s += " " + t;
  return s + " (line " + std::to_string(it->second.line) + ")";
}

// One line of YAML with its comment aligned.
std::string line(const std::string& text, const std::string& comment) {
  std::string s = text;
  if (!comment.empty()) {
    if (s.size() < 40) s.append(40 - s.size(), ' ');
    s += "  # " + comment;
  }
  return s + "\n";
}

std::string loc(const InputSph& in, int line) {
  return in.file.string() + ":" + std::to_string(line);
}

// A 0/1 switch; anything else is an error naming the line.
bool flag(const InputSph& in, const std::string& key) {
  if (!in.has(key)) return false;
  const double v = in.settings.at(key).values[0];
  if (v != 0 && v != 1)
    throw InputError(loc(in, in.settings.at(key).line) + ": " + key +
                     " is a switch (0 or 1), got " + in.settings.at(key).texts[0]);
  return v == 1;
}

// The model an option code selects; InputError naming the line for an undocumented code.
const OptionCode& option(const InputSph& in, const std::string& key, int fallback,
                         std::vector<std::string>& assumptions) {
  if (!in.has(key)) {
    const OptionCode* o = option_code(key, fallback);
    assumptions.push_back(key + " absent: " + o->value + " (code " + std::to_string(fallback) +
                          ")");
    return *o;
  }
  const Setting& s = in.settings.at(key);
  const double v = s.values[0];
  const OptionCode* o = std::floor(v) == v ? option_code(key, static_cast<int>(v)) : nullptr;
  if (!o) {
    std::string codes;
    for (const auto& c : option_codes())
      if (c.key == key)
        codes += (codes.empty() ? "" : ", ") + std::to_string(c.code) + " " + c.value;
    throw InputError(loc(in, s.line) + ": " + key + " " + s.texts[0] +
                     " is not a documented code (codes: " + codes + ")");
  }
  if (!o->note.empty()) assumptions.push_back(o->note);
  return *o;
}

struct MaterialParams {
  const EosFamily* family = nullptr;
  std::map<std::size_t, double> values;  // parameter position (0-based) -> value
  std::map<std::size_t, int> lines;
};

std::map<int, MaterialParams> read_materials(const InputSph& in) {
  std::map<int, MaterialParams> mats;
  for (const MatLine& m : in.mats) {
    if (m.material >= 41 && m.material <= 50)
      throw InputError(loc(in, m.line) + ": material " + std::to_string(m.material) +
                       " is a Tait material (41-50), whose legacy parameter order is not "
                       "documented; write the case's tait EOS by hand");
    const EosFamily* f = family_of(m.material);
    if (!f)
      throw InputError(loc(in, m.line) + ": material number " + std::to_string(m.material) +
                       " is outside 1-40 (1-10 ideal gas, 11-20 polynomial, 21-30 shock, "
                       "31-40 PUFF)");
    MaterialParams& mp = mats[m.material];
    mp.family = f;
    for (int k = m.first; k <= m.last; ++k) {
      const auto pos = static_cast<std::size_t>(k - 1);
      if (pos >= f->params.size()) {
        std::string list;
        for (std::size_t q = 0; q < f->params.size(); ++q)
          list += (q ? ", " : "") + std::to_string(q + 1) + " " + f->params[q];
        throw InputError(loc(in, m.line) + ": MAT " + std::to_string(m.material) +
                         " sets parameter " + std::to_string(k) + ", but the " + f->eos +
                         " EOS has " + std::to_string(f->params.size()) + " (" + list + ")");
      }
      if (mp.lines.count(pos))
        throw InputError(loc(in, m.line) + ": MAT " + std::to_string(m.material) +
                         " sets parameter " + std::to_string(k) + " (" + f->params[pos] +
                         ") again (first at line " + std::to_string(mp.lines[pos]) + ")");
      mp.values[pos] = m.values[static_cast<std::size_t>(k - m.first)];
      mp.lines[pos] = m.line;
    }
  }
  return mats;
}

std::string material_name(int number) { return "material_" + std::to_string(number); }

void fill(ParticleSet& ps, const ParticleSetFiles& set, const std::map<int, int>& index_of,
          Kind kind) {
  ps.dim = set.dim;
  for (const Row& r : set.rows) {
    const std::size_t i = ps.add_real();
    for (int a = 0; a < 3; ++a) {
      ps.x[a][i] = r.x[a];
      ps.v[a][i] = kind == Kind::wall ? 0.0 : r.v[a];
    }
    ps.m[i] = r.m;
    ps.rho[i] = r.rho;
    ps.p[i] = r.p;
    ps.e[i] = r.e;
    ps.h[i] = r.h;
    ps.material[i] = index_of.at(std::abs(r.material));
    ps.kind[i] = kind;
    ps.id[i] = static_cast<std::uint64_t>(r.index - 1);
  }
  if (kind == Kind::wall) {
    // The virtual particles' velocity columns hold the wall's unit normal.
    ExtraField& n = ps.add_field("normal", 3, "", true, true);
    for (std::size_t k = 0; k < set.rows.size(); ++k)
      for (int a = 0; a < 3; ++a) n.data[3 * k + static_cast<std::size_t>(a)] = set.rows[k].v[a];
  }
}

}  // namespace

Imported import_folder(const fs::path& dir, const Registry& reg, const std::string& case_name) {
  Imported out;
  const fs::path sph = dir / "input.sph";
  if (!fs::is_regular_file(sph))
    throw InputError(dir.string() + ": no input.sph (is this a legacy case folder?)");
  const InputSph in = read_input_sph(sph);
  out.notes = in.notes;
  auto& as = out.assumptions;

  // Particles: f_* always, v_* when V_PART is on (or G_PART, which needs them).
  const ParticleSetFiles real = read_particle_set(dir, "f", 1, 0, out.notes);
  if (real.rows.empty()) throw InputError((dir / "f_xv.dat").string() + ": no particles");
  out.dim = real.dim;
  const bool v_part = flag(in, "V_PART");
  const bool g_part = flag(in, "G_PART");
  ParticleSetFiles virt;
  if (v_part || g_part) {
    virt =
        read_particle_set(dir, "v", static_cast<long>(real.rows.size()) + 1, real.dim, out.notes);
    for (const Row& r : virt.rows)
      if (r.material >= 0)
        throw InputError((dir / "v_other.dat").string() + ": virtual particle " +
                         std::to_string(r.index) + " has material " + std::to_string(r.material) +
                         "; virtual particles carry negative material numbers");
  } else if (fs::exists(dir / "v_xv.dat")) {
    as.push_back("v_*.dat present but V_PART is 0: the virtual particles are not imported");
  }
  for (const Row& r : real.rows)
    if (r.material <= 0)
      throw InputError((dir / "f_other.dat").string() + ": real particle " +
                       std::to_string(r.index) + " has material " + std::to_string(r.material) +
                       "; real particles carry positive material numbers");

  // Materials: every number the particles use needs its MAT lines.
  const std::map<int, MaterialParams> mats = read_materials(in);
  std::set<int> used;
  for (const Row& r : real.rows) used.insert(r.material);
  for (const Row& r : virt.rows) used.insert(-r.material);
  std::map<int, int> index_of;
  for (int m : used) {
    if (!mats.count(m))
      throw InputError(sph.string() + ": particles use material " + std::to_string(m) +
                       " but no MAT line gives its parameters (MAT " + std::to_string(m) +
                       " first last values...)");
    index_of[m] = static_cast<int>(out.material_names.size());
    out.material_names.push_back(material_name(m));
  }
  for (const auto& [m, mp] : mats)
    if (!used.count(m))
      as.push_back("MAT lines for material " + std::to_string(m) +
                   " that no particle uses: left out of the case");

  std::string y;
  y += "# Imported from the legacy case folder " + fs::absolute(dir).lexically_normal().string() +
       "\n# by armando import-legacy. Each setting names the input.sph key it came from;\n"
       "# the importer's report lists what it assumed.\n";
  y += line("name: " + case_name, "");
  y += line("dimension: " + std::to_string(out.dim),
            "f_xv.dat: " + std::to_string(1 + 2 * out.dim) + " columns (index, x, v)");
  y += line("kernel: " + option(in, "SKF", 0, as).value, said(in, "SKF"));
  const OptionCode& nnps = option(in, "NNPS", 1, as);
  if (nnps.value == "linked_list") {
    const long refresh = in.has("REFRESH") ? std::lround(in.real("REFRESH", 1)) : 1;
    if (refresh < 1)
      throw InputError(loc(in, in.settings.at("REFRESH").line) + ": REFRESH must be >= 1");
    y += line("nnps: {type: linked_list, refresh: " + std::to_string(refresh) + "}",
              said(in, "NNPS") + "; " + said(in, "REFRESH"));
  } else {
    y += line("nnps: " + nnps.value, said(in, "NNPS"));
    if (in.has("REFRESH"))
      as.push_back("REFRESH is not used by the all-pairs search (it finds every pair each step)");
  }
  y += line("density: " + option(in, "DENS_METHOD", 0, as).value, said(in, "DENS_METHOD"));
  const OptionCode& sle = option(in, "SLE", 0, as);
  if (sle.value == "density")
    y += line("smoothing: {type: density, factor: " + num(book_h_factor) + "}", said(in, "SLE"));
  else
    y += line("smoothing: " + sle.value, said(in, "SLE"));
  y += line("integrator: leapfrog", "the old code's leap-frog");

  // Time.
  if (!in.has("TIMESTEP") || !in.has("STEPS"))
    throw InputError(sph.string() + ": TIMESTEP and STEPS are both needed");
  const double dt = in.real("TIMESTEP", 0);
  const double steps = in.real("STEPS", 0);
  if (!(dt > 0))
    throw InputError(loc(in, in.settings.at("TIMESTEP").line) + ": TIMESTEP must be > 0");
  if (!(steps >= 1) || std::floor(steps) != steps)
    throw InputError(loc(in, in.settings.at("STEPS").line) + ": STEPS must be a whole number >= 1");
  y += "time:\n";
  y += line("  dt: " + num(dt), said(in, "TIMESTEP"));
  y += line("  steps: " + std::to_string(std::lround(steps)), said(in, "STEPS"));

  // Materials.
  y += "materials:\n";
  for (int m : used) {
    const MaterialParams& mp = mats.at(m);
    y += line("  " + material_name(m) + ":", "MAT " + std::to_string(m) + ": " + mp.family->eos +
                                                 " (" + std::to_string(mp.family->first) + "-" +
                                                 std::to_string(mp.family->last) + ")");
    y += "    eos: " + mp.family->eos + "\n";
    for (const auto& [pos, value] : mp.values)
      y += line("    " + mp.family->params[pos] + ": " + num(value),
                "MAT " + std::to_string(m) + " parameter " + std::to_string(pos + 1) + " (line " +
                    std::to_string(mp.lines.at(pos)) + ")");
    const auto& names = mp.family->params;
    const auto pmin = static_cast<std::size_t>(
        std::find(names.begin(), names.end(), "min_pressure") - names.begin());
    if (mp.values.count(pmin))
      as.push_back("material " + std::to_string(m) +
                   ": pressure below min_pressure is clamped to it (the old code set it to 0)");
  }

  // Particles.
  fill(out.fluid, real, index_of, Kind::fluid);
  y += "particles:\n";
  y += line(
      "  - {shape: file, path: particles.h5}",
      "f_xv.dat, f_state.dat, f_other.dat: " + std::to_string(real.rows.size()) + " particles");

  // Walls from the virtual particles.
  std::string boundaries;
  if (!virt.rows.empty()) {
    fill(out.walls, virt, index_of, Kind::wall);
    double mean_m = 0;
    for (const Row& r : real.rows) mean_m += r.m;
    mean_m /= static_cast<double>(real.rows.size());
    const std::string why = g_part ? said(in, "G_PART") : said(in, "V_PART");
    // A wall model that takes the points with their normals as its surface.
    const auto takes_points = [&](const char* model) {
      if (!reg.has("boundary", model)) return false;
      for (const auto& spec : reg.find("boundary", model).params)
        if (spec.name == "points") return true;
      return false;
    };
    const char* wanted = g_part ? "ghost" : "repulsive";
    // Virtual particles written without normals (zero in v_xv.dat's velocity columns) give
    // no surface to push along: then they are what Liu & Liu's code made of them, particles
    // in the pair sums that repel the fluid radially (boundary/repulsive, shape: particles).
    bool have_normals = true;
    for (const Row& r : virt.rows)
      if (r.v[0] == 0.0 && r.v[1] == 0.0 && r.v[2] == 0.0) have_normals = false;
    const bool liu_particles = !g_part && !have_normals && reg.has("boundary", "repulsive");
    if (takes_points(wanted) && !liu_particles) {
      out.wall_model = wanted;
      y += line("  # virtual particles (v_*.dat): the wall surface of boundary/" + out.wall_model +
                    ", in walls.h5",
                "");
      // Ghost pressure made hydrostatic across the wall under the case's gravity.
      std::string g;
      if (flag(in, "GRAVITY"))
        for (const auto& spec : reg.find("boundary", wanted).params)
          if (spec.name == "gravity")
            g = out.dim == 1   ? ", gravity: [-9.81, 0, 0]"
                : out.dim == 2 ? ", gravity: [0, -9.81, 0]"
                               : ", gravity: [0, 0, -9.81]";
      boundaries += line(
          "  - {type: " + out.wall_model + ", shape: points, points: walls.h5" + g + "}",
          why + "; " + std::to_string(virt.rows.size()) + " virtual particles with their normals");
      if (g_part)
        as.push_back(
            "G_PART 1: free-slip ghost walls mirror across the tangent plane of the "
            "nearest virtual particle, as the old code did");
    } else {
      out.wall_model = liu_particles ? "repulsive" : "fixed_particles";
      if (liu_particles)
        as.push_back(
            "V_PART 1 with virtual particles without normals: wall particles in the pair sums "
            "that repel the fluid radially (boundary/repulsive, shape: particles), as Liu & "
            "Liu's code used them");
      else
        as.push_back(std::string(g_part ? "G_PART 1 (ghost free-slip walls)"
                                        : "V_PART 1 (Liu & Liu virtual particles)") +
                     ": this build has no boundary/" + wanted +
                     " taking wall points, so the virtual particles become fixed wall "
                     "particles (boundary/fixed_particles)");
      y += line("  - {shape: file, path: walls.h5, kind: wall}",
                "v_xv.dat, v_state.dat, v_other.dat: " + std::to_string(virt.rows.size()) +
                    " virtual particles (normals kept as field 'normal')");
      boundaries +=
          line(liu_particles ? "  - {type: repulsive}" : "  - {type: fixed_particles}", why);
      bool zero_mass = false;
      for (std::size_t i = 0; i < out.walls.size(); ++i)
        if (!(out.walls.m[i] > 0)) {
          out.walls.m[i] = mean_m;
          zero_mass = true;
        }
      if (zero_mass)
        as.push_back("virtual particles with mass 0 get the mean real-particle mass " +
                     num(mean_m) + " kg, so they weigh in the pair sums as fixed particles do");
    }
  }

  // Terms: the scheme the switches describe, in the old code's order of rates.
  y += "terms:\n";
  y += line("  - {type: pressure, form: " + option(in, "PA_SPH", 1, as).value + "}",
            said(in, "PA_SPH"));
  if (flag(in, "VISC")) y += line("  - {type: viscosity}", said(in, "VISC") + "; mu from MAT");
  if (flag(in, "ART_VISC"))
    y += line("  - {type: artificial_viscosity, alpha: " + num(book_av_alpha) +
                  ", beta: " + num(book_av_beta) + ", eta2: " + num(book_av_eta2) + "}",
              said(in, "ART_VISC") + "; the book's alpha, beta, eta");
  if (flag(in, "ART_HEAT"))
    y += line(
        "  - {type: artificial_heat, g1: " + num(book_heat_g1) + ", g2: " + num(book_heat_g2) + "}",
        said(in, "ART_HEAT") + "; the book's g1, g2");
  if (flag(in, "ART_HEAT"))
    as.push_back(
        "ART_HEAT 1: artificial heat between approaching pairs, as the 2008 report and "
        "Noh (1978) have it; the Liu & Liu code heated every pair (pairs: all)");
  if (flag(in, "GRAVITY"))
    y += line("  - {type: gravity}", said(in, "GRAVITY") + "; -9.81 m/s^2 along the last axis");
  if (flag(in, "AVG_VEL"))
    y += line("  - {type: xsph, epsilon: " + num(book_xsph_epsilon) + "}",
              said(in, "AVG_VEL") + "; the book's epsilon");

  // External (FLUKA) heating.
  std::string sources;
  const bool ext_heat = flag(in, "EXT_HEAT");
  const char* fluka_keys[] = {"TRFLUKA", "SFFLUKA", "EFFLUKA", "NPFLUKA", "DTFLUKA"};
  if (ext_heat) {
    if (!fs::is_regular_file(dir / "fluka_binning"))
      throw InputError(loc(in, in.settings.at("EXT_HEAT").line) +
                       ": EXT_HEAT 1 needs the FLUKA file 'fluka_binning' in " + dir.string());
    if (!reg.has("source", "fluka"))
      throw InputError(loc(in, in.settings.at("EXT_HEAT").line) +
                       ": EXT_HEAT 1 needs the source/fluka plugin, which this build does not "
                       "have (armando plugins lists what it has)");
    out.files_to_copy.push_back("fluka_binning");
    std::string s = "  - type: fluka\n";
    s += line("    file: fluka_binning", "the legacy folder's fluka_binning, copied");
    const std::vector<double> tr =
        in.has("TRFLUKA") ? in.settings.at("TRFLUKA").values : std::vector<double>{0, 0, 0};
    s += line("    translation: " + vec(tr), said(in, "TRFLUKA"));
    s += line("    size_factor: " + num(in.real("SFFLUKA", 0.01)), said(in, "SFFLUKA"));
    s +=
        line("    energy_factor: " + num(in.real("EFFLUKA", 1.602176634e-10)), said(in, "EFFLUKA"));
    if (!in.has("NPFLUKA") || !in.has("DTFLUKA"))
      throw InputError(sph.string() +
                       ": EXT_HEAT 1 needs NPFLUKA (beam particles) and DTFLUKA "
                       "(deposition time)");
    s += line("    primaries: " + num(in.real("NPFLUKA", 0)), said(in, "NPFLUKA"));
    s += line("    duration: " + num(in.real("DTFLUKA", 0)), said(in, "DTFLUKA"));
    sources += s;
    y += line("  - {type: heating}", said(in, "EXT_HEAT"));
  } else {
    for (const char* k : fluka_keys)
      if (in.has(k)) {
        as.push_back(std::string("EXT_HEAT is off: ") + k + " and the other FLUKA keys are unused");
        break;
      }
  }
  if (!boundaries.empty()) y += "boundaries:\n" + boundaries;
  if (!sources.empty()) y += "sources:\n" + sources;

  // Output: EnSight as the old code wrote, every SAVESTEP steps.
  long save = 0;
  if (in.has("SAVESTEP")) {
    save = std::lround(in.real("SAVESTEP", 0));
    if (save < 1)
      throw InputError(loc(in, in.settings.at("SAVESTEP").line) + ": SAVESTEP must be >= 1");
  } else {
    save = std::max(1L, std::lround(steps) / 20);
    as.push_back("SAVESTEP absent: output every " + std::to_string(save) + " steps");
  }
  y += "output:\n";
  y += "  writers:\n";
  y += line("    - {type: ensight, every: " + std::to_string(save) + "}",
            said(in, "SAVESTEP") + "; EnSight, as the old code wrote");
  out.yaml = y;
  return out;
}

}  // namespace armando::app::legacy
