// armando import-legacy DIR -o NEW_DIR [--name NAME] [--overwrite] [--json]
//
// Converts a legacy case folder (input.sph, f_*.dat, v_*.dat, fluka_binning) into
// NEW_DIR/case.yaml + particles.h5 (+ walls.h5, fluka_binning), then validates the new case
// with every plugin. It never writes into the folder it reads: an output folder inside the
// input folder (or holding it) is refused.
#include <cstdio>
#include <string>
#include <system_error>

#include "armando/case.hpp"
#include "armando/error.hpp"
#include "armando/io/atomic_file.hpp"
#include "armando/io/particle_file.hpp"
#include "armando/plugin_loader.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "legacy_import.hpp"

namespace armando::app {

namespace fs = std::filesystem;

namespace {

void print_usage() {
  std::printf(
      "usage: armando import-legacy DIR -o NEW_DIR [--name NAME] [--overwrite] [--json]\n"
      "Convert a legacy ARMANDO case folder (input.sph, f_xv.dat, f_state.dat, f_other.dat,\n"
      "v_*.dat for virtual particles, fluka_binning) into NEW_DIR/case.yaml and particle files.\n"
      "Each YAML setting carries a comment naming the input.sph key it came from; the report\n"
      "lists what was assumed. Mapping tables: docs/legacy.md.\n"
      "  -o NEW_DIR     folder for the new case (not inside DIR)\n"
      "  --name NAME    case name (default: the legacy folder's name)\n"
      "  --overwrite    replace an earlier import in NEW_DIR\n"
      "  --json         print the report as JSON on stdout\n");
}

std::string json_list(const std::vector<std::string>& v) {
  std::string o = "[";
  for (std::size_t k = 0; k < v.size(); ++k) o += (k ? ", " : "") + json_string(v[k]);
  return o + "]";
}

// True when `inner` is `outer` or lies below it (both made absolute and normal).
bool within(const fs::path& inner, const fs::path& outer) {
  const fs::path a = fs::weakly_canonical(fs::absolute(inner));
  const fs::path b = fs::weakly_canonical(fs::absolute(outer));
  auto ia = a.begin();
  for (auto ib = b.begin(); ib != b.end(); ++ib, ++ia) {
    if (ib->empty()) continue;  // trailing separator
    if (ia == a.end() || *ia != *ib) return false;
  }
  return true;
}

}  // namespace

int cmd_import_legacy(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    print_usage();
    return exit_ok;
  }
  return guarded([&]() -> int {
    std::string in_dir, out_dir, name;
    bool json = false, overwrite = false;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "-o" || a == "--output" || a == "--name") {
        if (i + 1 >= argc) throw InputError("import-legacy: " + a + " needs a value");
        (a == "--name" ? name : out_dir) = argv[++i];
      } else if (a == "--json") {
        json = true;
      } else if (a == "--overwrite") {
        overwrite = true;
      } else if (!a.empty() && a[0] == '-') {
        throw InputError("import-legacy: unknown option '" + a +
                         "' (known: -o, --name, --overwrite, --json)");
      } else if (in_dir.empty()) {
        in_dir = a;
      } else {
        throw InputError("import-legacy: more than one legacy folder given");
      }
    }
    if (in_dir.empty() || out_dir.empty())
      throw InputError("import-legacy: usage: armando import-legacy DIR -o NEW_DIR");
    if (!fs::is_directory(in_dir)) throw InputError(in_dir + ": not a folder");
    if (within(out_dir, in_dir))
      throw InputError("import-legacy: the output folder " + out_dir +
                       " is inside the legacy folder " + in_dir +
                       "; the importer never writes into the folder it reads");
    if (within(in_dir, out_dir))
      throw InputError("import-legacy: the output folder " + out_dir + " holds the legacy folder " +
                       in_dir + "; choose a folder beside it");
    if (name.empty()) name = fs::absolute(in_dir).lexically_normal().filename().string();
    if (name.empty() || name.find_first_of("/\\") != std::string::npos || name == "." ||
        name == "..")
      name = "legacy_case";

    const fs::path out(out_dir);
    if (fs::exists(out / "case.yaml") && !overwrite)
      throw InputError("import-legacy: " + (out / "case.yaml").string() +
                       " exists (an earlier import); --overwrite replaces it");

    Registry& reg = global_registry();
    legacy::Imported im = legacy::import_folder(in_dir, reg, name);

    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw RunError("cannot create " + out.string() + ": " + ec.message());
    write_particle_file(out / "particles.h5", im.fluid, im.material_names);
    if (im.walls.size() > 0)
      write_particle_file(out / "walls.h5", im.walls, im.material_names);
    else
      fs::remove(out / "walls.h5", ec);
    for (const auto& f : im.files_to_copy) {
      fs::copy_file(fs::path(in_dir) / f, out / f, fs::copy_options::overwrite_existing, ec);
      if (ec)
        throw RunError("cannot copy " + (fs::path(in_dir) / f).string() + ": " + ec.message());
    }
    AtomicFile yaml(out / "case.yaml");
    yaml.write(im.yaml);
    yaml.commit();

    // The new case must stand on its own: every model and parameter checked by its plugin.
    try {
      (void)load_case(out / "case.yaml", {}, reg);
    } catch (const InputError& e) {
      throw InputError(std::string("the imported case does not validate (fix input.sph's MAT "
                                   "lines or settings): ") +
                       e.what());
    }

    if (json) {
      std::printf(
          "{\"case\": %s, \"dimension\": %d, \"particles\": %zu, \"wall_particles\": %zu, "
          "\"wall_model\": %s, \"materials\": %s, \"assumptions\": %s, \"tolerated\": %s}\n",
          json_string((out / "case.yaml").string()).c_str(), im.dim, im.fluid.size(),
          im.walls.size(), json_string(im.wall_model).c_str(), json_list(im.material_names).c_str(),
          json_list(im.assumptions).c_str(), json_list(im.notes).c_str());
    } else {
      std::printf("imported %s -> %s: %dD, %zu particles", in_dir.c_str(),
                  (out / "case.yaml").string().c_str(), im.dim, im.fluid.size());
      if (im.walls.size() > 0)
        std::printf(", %zu wall particles (boundary/%s)", im.walls.size(), im.wall_model.c_str());
      std::printf("\n");
      for (const auto& a : im.assumptions) std::printf("  assumed: %s\n", a.c_str());
      for (const auto& n : im.notes) std::printf("  tolerated: %s\n", n.c_str());
      std::printf("run it: cd %s && armando run case.yaml\n", out.string().c_str());
    }
    return exit_ok;
  });
}

}  // namespace armando::app
