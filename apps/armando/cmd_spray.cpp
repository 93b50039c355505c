// armando spray MESH --dx DX [--rho0 R] [--material NAME] [--offset cell|node]
//               [--surfaces all|ID,ID] [--scale S] [--h-factor F] -o particles.h5 [--json]
//
// Fills a mesh (Nastran bulk data or gmsh .msh) with particles on a lattice and writes them
// as a particle file: fluid particles, then the virtual surface particles (kind wall, extra
// field "normal"). Lengths are the mesh's own unless --scale converts them (--scale 0.01 for
// a mesh in cm gives metres; dx is then in metres too). The JSON summary's "seconds" is the
// wall time of the whole command (read, spray, write).
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "armando/error.hpp"
#include "armando/geometry/read_mesh.hpp"
#include "armando/geometry/spray.hpp"
#include "armando/io/particle_file.hpp"
#include "cli.hpp"
#include "commands.hpp"

namespace armando::app {

namespace {

void print_usage() {
  std::printf(
      "usage: armando spray MESH --dx DX -o particles.h5 [options]\n"
      "Fill a tetrahedral mesh (.bdf/.nas/.dat Nastran bulk data, .msh gmsh 4.1) with particles\n"
      "on a Cartesian lattice; a mesh of triangles in a plane z = const gives 2D particles.\n"
      "  --dx DX               lattice spacing (mesh length unit, or after --scale)\n"
      "  --rho0 R              density [kg/m^3] (default 1000); mass = rho0 dx^dim\n"
      "  --material NAME       material name stored in the file (default 'material')\n"
      "  --offset cell|node    cell: points at min + (k+1/2) dx (default); node: min + k dx\n"
      "  --surfaces all|ID,ID  virtual particles on all boundary faces or on the surfaces /\n"
      "                        parts with these property ids, with outward normals\n"
      "  --scale S             multiply mesh coordinates by S first (0.01: cm -> m)\n"
      "  --h-factor F          smoothing length h = F dx (default 1.2)\n"
      "  -o FILE               particle file to write (HDF5)\n"
      "  --json                print a JSON summary on stdout\n");
}

double number(const std::string& option, const std::string& text) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || p != end || !std::isfinite(v))
    throw InputError(option + " needs a number, got '" + text + "'");
  return v;
}

geometry::SurfaceSelection surfaces(const std::string& text) {
  geometry::SurfaceSelection s;
  if (text == "all") {
    s.all = true;
    return s;
  }
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t comma = text.find(',', pos);
    if (comma == std::string::npos) comma = text.size();
    const std::string item = text.substr(pos, comma - pos);
    int id = 0;
    const auto [p, ec] = std::from_chars(item.data(), item.data() + item.size(), id);
    if (item.empty() || ec != std::errc() || p != item.data() + item.size())
      throw InputError("--surfaces takes 'all' or property ids like 1,2; got '" + text + "'");
    s.ids.push_back(id);
    pos = comma + 1;
  }
  return s;
}

struct Arguments {
  std::string mesh, output, material = "material";
  double scale = 1.0;
  bool json = false;
  geometry::SprayOptions spray;
};

Arguments parse(int argc, char** argv) {
  Arguments a;
  bool have_dx = false;
  const std::vector<std::string> known = {"--dx",       "--rho0",  "--material", "--offset",
                                          "--surfaces", "--scale", "--h-factor", "--json",
                                          "-o",         "--output"};
  for (int i = 1; i < argc; ++i) {
    std::string opt = argv[i], value;
    const bool has_inline = opt.rfind("--", 0) == 0 && opt.find('=') != std::string::npos;
    if (has_inline) {
      value = opt.substr(opt.find('=') + 1);
      opt = opt.substr(0, opt.find('='));
    }
    auto take = [&]() -> std::string {
      if (has_inline) return value;
      if (i + 1 >= argc) throw InputError(opt + " needs a value");
      return argv[++i];
    };
    if (opt == "--dx") {
      a.spray.dx = number(opt, take());
      have_dx = true;
    } else if (opt == "--rho0") {
      a.spray.rho0 = number(opt, take());
    } else if (opt == "--material") {
      a.material = take();
    } else if (opt == "--offset") {
      const std::string v = take();
      if (v == "cell")
        a.spray.offset = geometry::LatticeOffset::cell;
      else if (v == "node")
        a.spray.offset = geometry::LatticeOffset::node;
      else
        throw InputError("--offset is 'cell' or 'node', got '" + v + "'");
    } else if (opt == "--surfaces") {
      a.spray.surfaces = surfaces(take());
    } else if (opt == "--scale") {
      a.scale = number(opt, take());
    } else if (opt == "--h-factor") {
      a.spray.h_factor = number(opt, take());
    } else if (opt == "-o" || opt == "--output") {
      a.output = take();
    } else if (opt == "--json") {
      a.json = true;
    } else if (!opt.empty() && opt[0] == '-') {
      const std::string near = nearest_match(opt, known);
      throw InputError("spray: unknown option '" + opt + "'" +
                       (near.empty() ? "" : "; did you mean '" + near + "'?"));
    } else if (a.mesh.empty()) {
      a.mesh = opt;
    } else {
      throw InputError("spray: more than one mesh file given ('" + a.mesh + "', '" + opt + "')");
    }
  }
  if (a.mesh.empty())
    throw InputError("spray: no mesh file given (armando spray MESH --dx DX -o FILE)");
  if (!have_dx) throw InputError("spray: --dx is required");
  if (a.output.empty()) throw InputError("spray: -o FILE is required");
  std::error_code ec;
  if (a.output == a.mesh || std::filesystem::equivalent(a.output, a.mesh, ec))
    throw InputError("spray: the output '" + a.output + "' is the input mesh '" + a.mesh +
                     "'; writing it would destroy the mesh: choose another -o");
  if (!(a.scale > 0)) throw InputError("--scale must be positive");
  return a;
}

std::string json_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string json_summary(const geometry::SprayStats& st, double seconds) {
  std::string bbox = "[[";
  for (int half = 0; half < 2; ++half) {
    const auto& c = half == 0 ? st.bbox.lo : st.bbox.hi;
    for (int d = 0; d < st.dim; ++d) bbox += (d ? ", " : "") + json_number(c[d]);
    bbox += half == 0 ? "], [" : "]]";
  }
  return "{\"particles\": " + std::to_string(st.particles) +
         ", \"mesh_volume\": " + json_number(st.mesh_volume) +
         ", \"virtual_particles\": " + std::to_string(st.virtual_particles) +
         ", \"dx\": " + json_number(st.dx) + ", \"bbox\": " + bbox +
         ", \"inverted_tets\": " + std::to_string(st.inverted_tets) +
         ", \"dim\": " + std::to_string(st.dim) + ", \"seconds\": " + json_number(seconds) + "}";
}

}  // namespace

int cmd_spray(int argc, char** argv) {
  if (wants_help(argc, argv)) {
    print_usage();
    return exit_ok;
  }
  return guarded([&]() -> int {
    const auto start = std::chrono::steady_clock::now();
    const Arguments args = parse(argc, argv);
    geometry::Mesh mesh = geometry::read_mesh(args.mesh);
    if (args.scale != 1.0) geometry::scale_mesh(mesh, args.scale);
    const geometry::SprayResult r = geometry::spray(mesh, args.spray);
    for (const auto& w : r.warnings) std::fprintf(stderr, "armando: warning: %s\n", w.c_str());
    if (r.stats.inverted_tets)
      std::fprintf(stderr, "armando: warning: %zu inverted elements re-oriented\n",
                   r.stats.inverted_tets);
    write_particle_file(args.output, r.particles, {args.material});
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto& st = r.stats;
    if (args.json) {
      std::printf("%s\n", json_summary(st, seconds).c_str());
    } else {
      const double filled = static_cast<double>(st.particles) * std::pow(st.dx, st.dim);
      std::printf(
          "%s: %zu particles (%dD, dx %g), %zu virtual; N dx^%d = %g, mesh %s %g (%.2f %%)\n",
          args.mesh.c_str(), st.particles, st.dim, st.dx, st.virtual_particles, st.dim, filled,
          st.dim == 3 ? "volume" : "area", st.mesh_volume,
          st.mesh_volume > 0 ? 100.0 * filled / st.mesh_volume : 0.0);
      std::printf("wrote %s in %.3f s\n", args.output.c_str(), seconds);
    }
    return exit_ok;
  });
}

}  // namespace armando::app
