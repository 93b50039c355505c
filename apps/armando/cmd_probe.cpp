// armando probe SNAPSHOT.h5|SNAPSHOT.csv... (--at X,Y[,Z] | --line A:B:N)... [--step N]
//                [--kernel NAME] [-o OUT.csv]
//
// Sample written hdf5 or csv snapshots as output.probes samples a running case: kernel
// interpolation of the fluid particles, Shepard-normalised (armando/probes.hpp), with the
// kernel of the case that wrote the file. One CSV on stdout (or OUT): the probe columns,
// one row per snapshot and point. A csv snapshot holds neither the kernel nor the time:
// --kernel is then required, and the time comes from the run's statistics.csv beside the
// snapshot when it has the step (nan otherwise).
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "armando/io/atomic_file.hpp"
#include "armando/io/csv_snapshot.hpp"
#include "armando/io/particle_file.hpp"
#include "armando/io/snapshot_info.hpp"
#include "armando/plugin_loader.hpp"
#include "armando/probes.hpp"
#include "cli.hpp"
#include "commands.hpp"

namespace armando::app {

namespace {

void print_usage() {
  std::printf(
      "usage: armando probe SNAPSHOT.h5|SNAPSHOT.csv... (--at X,Y[,Z] |\n"
      "                     --line X0,Y0[,Z0]:X1,Y1[,Z1]:N)... [--step N] [--kernel NAME]\n"
      "                     [-o OUT.csv]\n"
      "Field values at points of written hdf5 or csv snapshots: kernel interpolation of the\n"
      "fluid particles, Shepard-normalised, as output.probes does during a run. A csv\n"
      "snapshot needs --kernel and the columns m, rho and h; its time is read from the\n"
      "statistics.csv beside it (nan when that has no row of the step).\n"
      "  --at X,Y[,Z]      a point [m] (repeat for more)\n"
      "  --line A:B:N      N points from A to B, both included\n"
      "  --step N          only the snapshot of step N (default: every snapshot in the files)\n"
      "  --kernel NAME     the kernel (default for hdf5: the one of the case that wrote the file)\n"
      "  -o OUT.csv        write the CSV there instead of stdout\n"
      "columns: file,step,time,point,x,y,z,weight,rho,p,vx,vy,vz,e,temperature\n");
}

Point3 parse_point(const std::string& text, const std::string& what) {
  Point3 p{0, 0, 0};
  std::size_t pos = 0, k = 0;
  while (pos <= text.size()) {
    const std::size_t comma = std::min(text.find(',', pos), text.size());
    double x = 0;
    const auto [end, ec] = std::from_chars(text.data() + pos, text.data() + comma, x);
    if (ec != std::errc() || end != text.data() + comma || !std::isfinite(x) || k >= 3)
      throw InputError(what + " needs X,Y[,Z] in m, got '" + text + "'");
    p[k++] = x;
    pos = comma + 1;
  }
  return p;
}

std::vector<Point3> parse_line(const std::string& text) {
  const std::size_t a = text.find(':'), b = text.rfind(':');
  if (a == std::string::npos || a == b)
    throw InputError("--line needs X0,Y0[,Z0]:X1,Y1[,Z1]:N, got '" + text + "'");
  long n = 0;
  const std::string ns = text.substr(b + 1);
  const auto [end, ec] = std::from_chars(ns.data(), ns.data() + ns.size(), n);
  if (ec != std::errc() || end != ns.data() + ns.size() || n < 2)
    throw InputError("--line: N must be a whole number >= 2, got '" + ns + "'");
  return line_points(parse_point(text.substr(0, a), "--line"),
                     parse_point(text.substr(a + 1, b - a - 1), "--line"), n);
}

bool is_csv(const std::string& file) { return std::filesystem::path(file).extension() == ".csv"; }

// The time of `step` from the statistics.csv of the run folder that holds `snapshot`, or nan.
double time_of_step(const std::string& snapshot, long step) {
  const double none = std::numeric_limits<double>::quiet_NaN();
  std::ifstream in(std::filesystem::path(snapshot).parent_path() / "statistics.csv");
  std::string line;
  if (!in || !std::getline(in, line) || line.rfind("step,time,", 0) != 0) return none;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string s, t;
    if (!std::getline(row, s, ',') || !std::getline(row, t, ',')) continue;
    long k = -1;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), k);
    if (ec != std::errc() || end != s.data() + s.size() || k != step) continue;
    try {
      return std::stod(t);
    } catch (const std::exception&) {
      return none;
    }
  }
  return none;
}

// A csv snapshot with the columns kernel interpolation needs (the writer's `fields` may
// have left them out: they then read as zero).
ParticleSet read_csv_for_probes(const std::string& file) {
  ParticleSet ps = read_csv_snapshot(file);
  for (std::size_t i = 0; i < ps.n_real; ++i)
    if (!(ps.m[i] > 0) || !(ps.rho[i] > 0) || !(ps.h[i] > 0))
      throw InputError(file + ": particle " + std::to_string(ps.id[i]) +
                       " has no positive m, rho and h; probing needs those columns (the csv "
                       "writer's fields: [position, velocity, rho, p, e, m, h, kind])");
  return ps;
}

// The kernel the case in the file used, or `name` when given.
std::shared_ptr<Kernel> kernel_for(const SnapshotInfo& info, const std::string& name, int dim,
                                   const std::string& file) {
  Registry& reg = global_registry();
  YAML::Node node;
  std::string type = name;
  if (type.empty()) {
    if (!info.case_text.empty()) node = YAML::Load(info.case_text)["kernel"];
    if (node && node.IsMap() && node["type"]) type = node["type"].Scalar();
    if (node && node.IsScalar()) type = node.Scalar();
  }
  if (type.empty())
    throw InputError(file + ": the file names no kernel (no case_text); give --kernel NAME");
  const Registry::Entry& e = reg.find("kernel", type, "--kernel");
  const Params p = name.empty() && node && node.IsMap()
                       ? Params::from_yaml(node, e.params, "", "kernel '" + type + "'", {"type"})
                       : Params::from_yaml(YAML::Node(), e.params, "", "kernel '" + type + "'");
  ModelContext ctx;
  ctx.dim = dim;
  ctx.registry = &reg;
  return reg.create<Kernel>(type, p, ctx);
}

}  // namespace

int cmd_probe(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    print_usage();
    return exit_ok;
  }
  return guarded([&]() -> int {
    std::vector<std::string> files;
    std::vector<Point3> points;
    std::string kernel_name, out;
    long only_step = -1;
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      const auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw InputError("probe: " + a + " needs a value");
        return argv[++i];
      };
      if (a == "--at") {
        points.push_back(parse_point(value(), "--at"));
      } else if (a == "--line") {
        for (const auto& p : parse_line(value())) points.push_back(p);
      } else if (a == "--step") {
        const std::string s = value();
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), only_step);
        if (ec != std::errc() || end != s.data() + s.size() || only_step < 0)
          throw InputError("--step needs a step number >= 0, got '" + s + "'");
      } else if (a == "--kernel") {
        kernel_name = value();
      } else if (a == "-o" || a == "--output") {
        out = value();
      } else if (!a.empty() && a[0] == '-') {
        throw InputError("probe: unknown option '" + a +
                         "'; options: --at, --line, --step, --kernel, -o");
      } else {
        files.push_back(a);
      }
    }
    if (files.empty()) throw InputError("probe: give one or more hdf5 or csv snapshot files");
    if (points.empty()) throw InputError("probe: give points with --at X,Y[,Z] or --line A:B:N");

    std::string csv = "file," + probe_header() + "\n";
    bool any = false;
    for (const auto& file : files) {
      if (is_csv(file)) {
        const long step = step_in_file_name(file);
        if (only_step >= 0 && step != only_step) continue;
        if (kernel_name.empty())
          throw InputError(file +
                           ": a csv snapshot names no kernel; give --kernel NAME (the "
                           "case's kernel)");
        const ParticleSet ps = read_csv_for_probes(file);
        const auto kernel = kernel_for(SnapshotInfo{}, kernel_name, ps.dim, file);
        const KernelTable table(*kernel);
        const auto samples = sample_probes(ps, table, points);
        const double t = time_of_step(file, step);
        for (std::size_t k = 0; k < samples.size(); ++k)
          csv += file + "," + probe_line(std::max(step, 0L), t, k, points[k], samples[k]);
        any = true;
        continue;
      }
      const SnapshotInfo info = read_snapshot_info(file);
      std::vector<SnapshotInfo::Entry> wanted;
      for (const auto& e : info.snapshots)
        if (only_step < 0 || e.step == only_step) wanted.push_back(e);
      if (info.snapshots.empty()) wanted.push_back({0, 0.0});  // a plain particle file
      for (const auto& e : wanted) {
        const ParticleSet ps =
            info.snapshots.empty() ? read_particle_file(file) : read_snapshot(file, e.step);
        const auto kernel = kernel_for(info, kernel_name, ps.dim, file);
        const KernelTable table(*kernel);
        const auto samples = sample_probes(ps, table, points);
        for (std::size_t k = 0; k < samples.size(); ++k)
          csv += file + "," + probe_line(e.step, e.time, k, points[k], samples[k]);
        any = true;
      }
    }
    if (!any) throw InputError("probe: no snapshot of step " + std::to_string(only_step));
    if (out.empty())
      std::fwrite(csv.data(), 1, csv.size(), stdout);
    else
      write_file_atomic(out, csv);
    return exit_ok;
  });
}

}  // namespace armando::app
