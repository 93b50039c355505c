#include "armando/setup_estimate.hpp"

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>

#include "armando/error.hpp"
#include "armando/geometry/mesh.hpp"
#include "armando/geometry/read_mesh.hpp"
#include "armando/io/particle_file.hpp"
#include "region_shape.hpp"

namespace armando {

namespace {

// A count no run can hold: past it the double figures stay meaningful but nothing else does.
constexpr double absurd_count = 1e15;

double region_count(const Case& c, const Params& r) {
  const std::string& shape = r.string("shape");
  if (shape == "file" || shape == "mesh") {
    if (r.string("path").empty()) r.fail("path", "a " + shape + " region needs path");
    std::filesystem::path path = r.string("path");
    if (path.is_relative()) path = c.dir / path;
    if (shape == "file") return static_cast<double>(particle_file_count(path));
    const double dx = r.real("dx");
    if (!(dx > 0)) r.fail("dx", "a mesh region needs dx > 0");
    geometry::Mesh mesh = geometry::read_mesh(path);
    geometry::scale_mesh(mesh, r.real("scale"));
    return geometry::mesh_volume(mesh) / std::pow(dx, mesh.dim());
  }
  const double dx = r.real("dx");
  if (!(dx > 0)) r.fail("dx", "a lattice region needs dx > 0");
  const setup::Shape s = setup::make_shape(r, c.dim);
  const auto n = setup::lattice_counts(s, c.dim, dx, r.string("offset") == "cell" ? 0.5 : 0.0);
  const double count = n[0] * n[1] * n[2] * s.fill;
  if (!std::isfinite(count) || count > absurd_count) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g", count);
    r.fail("dx", std::string("the region would hold ") + buf +
                     " particles: dx is far too small for its size");
  }
  return count;
}

double read_number(const std::string& path) {
  std::ifstream in(path);
  std::string word;
  if (!(in >> word) || word == "max") return 0;
  try {
    return std::stod(word);
  } catch (const std::exception&) {
    return 0;
  }
}

}  // namespace

SetupEstimate estimate_setup(const Case& c) {
  SetupEstimate e;
  for (const auto& r : c.regions) {
    const double n = region_count(c, r);
    e.region_particles.push_back(n);
    e.particles += n;
  }
  e.bytes = estimate_base_bytes + estimate_bytes_per_particle * e.particles;
  e.available_bytes = available_memory_bytes();
  return e;
}

double node_memory_bytes() {
  if (const char* v = std::getenv("ARMANDO_NODE_MEMORY"); v != nullptr && *v != '\0') {
    char* end = nullptr;
    const double n = std::strtod(v, &end);
    const std::string unit = end;
    const std::string units = "KMGT";
    double scale = 1.0;
    if (unit.size() == 1 && units.find(unit[0]) != std::string::npos)
      scale = std::pow(1024.0, 1.0 + static_cast<double>(units.find(unit[0])));
    else if (!unit.empty())
      scale = -1.0;
    if (end == v || !(n > 0) || !std::isfinite(n) || scale < 0)
      throw InputError(std::string("ARMANDO_NODE_MEMORY=") + v +
                       ": expected a size in bytes, optionally with K, M, G or T (1024^k)");
    return n * scale;
  }
  double best = std::numeric_limits<double>::infinity();
  {
    std::ifstream in("/proc/meminfo");
    std::string key;
    double kib = 0;
    std::string unit;
    while (in >> key >> kib >> unit)
      if (key == "MemAvailable:") best = std::min(best, kib * 1024.0);
  }
  const double limit = read_number("/sys/fs/cgroup/memory.max");
  if (limit > 0) best = std::min(best, limit - read_number("/sys/fs/cgroup/memory.current"));
  return std::isfinite(best) ? std::max(best, 0.0) : 0.0;
}

double process_memory_limit() {
  rlimit rl{};
  if (getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY)
    return static_cast<double>(rl.rlim_cur);
  return 0.0;
}

double available_memory_bytes() {
  const double node = node_memory_bytes(), process = process_memory_limit();
  if (node > 0 && process > 0) return std::min(node, process);
  return std::max(node, process);
}

std::string human_bytes(double b) {
  const char* unit[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (b >= 1024.0 && u < 6) {
    b /= 1024.0;
    ++u;
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, b < 10 ? "%.1f %s" : "%.0f %s", b, unit[u]);
  return buf;
}

std::string human_count(double n) {
  char buf[48];
  if (n < 1e7)
    std::snprintf(buf, sizeof buf, "%.0f", n);
  else
    std::snprintf(buf, sizeof buf, "%.3g", n);
  return buf;
}

void check_memory(const SetupEstimate& e, bool allow) {
  if (allow || e.available_bytes <= 0 || e.bytes <= e.available_bytes) return;
  throw InputError("the case needs about " + human_bytes(e.bytes) + " for " +
                   human_count(e.particles) + " particles but only " +
                   human_bytes(e.available_bytes) +
                   " of memory are available; coarsen dx, run it on several nodes (mpirun: "
                   "each node holds its ranks' share), or give --no-memory-check to try anyway");
}

std::string describe_estimate(const SetupEstimate& e) {
  std::string s = human_count(e.particles) + " particles, about " + human_bytes(e.bytes);
  if (e.available_bytes > 0) s += " (" + human_bytes(e.available_bytes) + " available)";
  return s;
}

}  // namespace armando
