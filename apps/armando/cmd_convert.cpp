// armando convert SNAPSHOT...|DIR --to vtu|pvd|csv|ensight|hdf5 [-o OUT] [--fields a,b,...]
//                 [--every K]
//
// Between the project's own output formats: reads hdf5-writer snapshots (every snapshot in
// each file) and csv-writer snapshots, and writes them again through the writer plugins the
// run uses, so a converted series is what the run would have written. A folder stands for
// its snapshot files (hdf5 and csv, not checkpoints), in step order.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <string>
#include <vector>

#include "armando/io/csv_snapshot.hpp"
#include "armando/io/fields.hpp"
#include "armando/io/particle_file.hpp"
#include "armando/io/snapshot_info.hpp"
#include "armando/io/snapshot_restart.hpp"
#include "armando/plugin_loader.hpp"
#include "armando/writer.hpp"
#include "cli.hpp"
#include "commands.hpp"

namespace armando::app {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> formats = {"vtu", "pvd", "csv", "ensight", "hdf5"};

void print_usage() {
  std::printf(
      "usage: armando convert SNAPSHOT...|DIR --to vtu|pvd|csv|ensight|hdf5 [-o OUT]\n"
      "                       [--fields a,b,...] [--every K]\n"
      "Write snapshots of the hdf5 or csv writer again in another of armando's formats,\n"
      "through the same writers a run uses (vtu and pvd: VTK XML .vtu files and their .pvd\n"
      "series; ensight: EnSight Gold case; hdf5: .h5 + .xdmf; csv: one file per snapshot).\n"
      "  -o OUT           output folder (default: the first input's folder)\n"
      "  --fields a,b     only these fields (default: every field the input has)\n"
      "  --every K        every K-th snapshot of the inputs (default 1)\n");
}

// One snapshot to convert.
struct Item {
  fs::path file;
  long step = 0;
  double time = 0;
  bool h5 = true;
};

bool is_snapshot_csv(const fs::path& p) {
  return p.extension() == ".csv" && step_in_file_name(p) >= 0;
}

void add_file(const fs::path& f, std::vector<Item>& items) {
  if (f.extension() == ".csv") {
    items.push_back({f, std::max(0L, step_in_file_name(f)), 0.0, false});
    return;
  }
  const SnapshotInfo info = read_snapshot_info(f);
  if (info.snapshots.empty())  // a plain particle file
    items.push_back({f, 0, 0.0, true});
  for (const auto& e : info.snapshots) items.push_back({f, e.step, e.time, true});
}

std::vector<Item> collect(const std::vector<std::string>& inputs) {
  std::vector<Item> items;
  for (const auto& in : inputs) {
    const fs::path p = in;
    if (!fs::is_directory(p)) {
      if (!fs::exists(p)) throw InputError("convert: no such file or folder '" + in + "'");
      add_file(p, items);
      continue;
    }
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(p)) {
      const fs::path f = e.path();
      const std::string n = f.filename().string();
      if (n.rfind("checkpoint_", 0) == 0 || n.rfind("postmortem_", 0) == 0 || n[0] == '.') continue;
      if ((f.extension() == ".h5" && is_snapshot_file(f)) || is_snapshot_csv(f)) files.push_back(f);
    }
    std::sort(files.begin(), files.end());
    std::vector<Item> here;
    for (const auto& f : files) add_file(f, here);
    if (here.empty()) throw InputError("convert: '" + in + "' holds no hdf5 or csv snapshot");
    std::stable_sort(here.begin(), here.end(),
                     [](const Item& a, const Item& b) { return a.step < b.step; });
    items.insert(items.end(), here.begin(), here.end());
  }
  return items;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos <= s.size()) {
    const std::size_t c = std::min(s.find(',', pos), s.size());
    if (c > pos) out.push_back(s.substr(pos, c - pos));
    pos = c + 1;
  }
  return out;
}

}  // namespace

int cmd_convert(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    print_usage();
    return exit_ok;
  }
  return guarded([&]() -> int {
    std::vector<std::string> inputs, fields;
    std::string to, out;
    long every = 1;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      const auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw InputError("convert: " + a + " needs a value");
        return argv[++i];
      };
      if (a == "--to") {
        to = value();
      } else if (a == "-o" || a == "--output") {
        out = value();
      } else if (a == "--fields") {
        fields = split(value());
      } else if (a == "--every") {
        const std::string s = value();
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), every);
        if (ec != std::errc() || end != s.data() + s.size() || every < 1)
          throw InputError("--every needs a whole number >= 1, got '" + s + "'");
      } else if (!a.empty() && a[0] == '-') {
        throw InputError("convert: unknown option '" + a +
                         "'; options: --to, -o, --fields, --every");
      } else {
        inputs.push_back(a);
      }
    }
    if (to.empty()) throw InputError("convert: give --to (" + join(formats) + ")");
    if (std::find(formats.begin(), formats.end(), to) == formats.end()) {
      const std::string near = nearest_match(to, formats);
      throw InputError("convert: unknown format '" + to + "'" +
                       (near.empty() ? "" : "; did you mean '" + near + "'?") +
                       " valid: " + join(formats));
    }
    if (inputs.empty()) throw InputError("convert: give snapshot files or a folder");
    const std::vector<Item> items = collect(inputs);

    // The case the first hdf5 input came from names the series and its materials.
    RunInfo info;
    info.output_dir = out.empty() ? fs::path(inputs.front()) : fs::path(out);
    if (out.empty() && !fs::is_directory(info.output_dir))
      info.output_dir = info.output_dir.parent_path();
    if (info.output_dir.empty()) info.output_dir = ".";
    fs::create_directories(info.output_dir);
    const Item& first = items.front();
    if (first.h5) {
      info.case_text = read_snapshot_info(first.file).case_text;
      if (!info.case_text.empty()) {
        const YAML::Node n = YAML::Load(info.case_text)["name"];
        if (n && n.IsScalar()) info.case_name = n.Scalar();
      }
    }
    if (info.case_name.empty()) {
      const std::string stem = first.file.stem().string();
      const std::size_t u = stem.rfind('_');
      info.case_name = step_in_file_name(first.file) >= 0 ? stem.substr(0, u) : stem;
    }

    Registry& reg = global_registry();
    const std::string model = to == "pvd" ? "vtu" : to;
    const Registry::Entry& e = reg.find("writer", model);
    const Params p = Params::from_yaml(YAML::Node(), e.params, "", "writer '" + model + "'");
    std::shared_ptr<Writer> writer;
    std::size_t done = 0;
    for (std::size_t k = 0; k < items.size(); k += static_cast<std::size_t>(every)) {
      const Item& it = items[k];
      std::vector<std::string> materials;
      const ParticleSet ps = !it.h5 ? read_csv_snapshot(it.file)
                             : read_snapshot_info(it.file).snapshots.empty()
                                 ? read_particle_file(it.file, &materials)
                                 : read_snapshot(it.file, it.step, &materials);
      if (!writer) {
        ModelContext ctx;
        ctx.dim = ps.dim;
        ctx.registry = &reg;
        writer = reg.create<Writer>(model, p, ctx);
        info.materials = materials;
        // Every field the input has, unless the user chose (the csv writer's default
        // would drop kind and id).
        info.fields = fields.empty() ? output_field_names(ps) : fields;
        writer->open(info);
      }
      writer->write(Frame{ps, it.step, it.time});
      ++done;
    }
    writer->close();
    std::printf("%zu snapshots written as %s in %s\n", done, to.c_str(),
                info.output_dir.string().c_str());
    return exit_ok;
  });
}

}  // namespace armando::app
