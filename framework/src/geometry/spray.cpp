#include "armando/geometry/spray.hpp"

#include <chrono>
#include <cmath>
#include <optional>

#include "armando/error.hpp"

namespace armando::geometry {

namespace {

void check_options(const SprayOptions& o) {
  if (!(o.dx > 0) || !std::isfinite(o.dx))
    throw InputError("dx must be a positive number, got " + std::to_string(o.dx));
  if (!(o.rho0 > 0) || !std::isfinite(o.rho0))
    throw InputError("rho0 must be a positive density [kg/m^3], got " + std::to_string(o.rho0));
  if (!(o.h_factor > 0) || !std::isfinite(o.h_factor))
    throw InputError("h_factor must be positive, got " + std::to_string(o.h_factor));
}

}  // namespace

SprayResult spray(const Mesh& mesh, const SprayOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_options(options);
  SprayResult r;
  SprayStats& st = r.stats;
  st.dim = mesh.dim();
  st.dx = options.dx;
  st.bbox = bounding_box(mesh);
  st.mesh_volume = mesh_volume(mesh);
  st.inverted_tets = mesh.inverted_tets;
  r.warnings = mesh.warnings;

  const Lattice lattice =
      make_lattice(st.bbox, options.dx, options.offset, st.dim, options.max_lattice_points);
  // A part (a rank of a distributed setup) counts the points of its chunks of planes, then
  // locates those of the planes its rows lie in: `inside` holds the points from the
  // `before`-th on. The whole spray: every point.
  const bool part_only = options.rows.parts > 1;
  const int slow = st.dim == 3 ? 2 : 1;
  InsidePoints inside;
  std::size_t before = 0;
  std::optional<PlaneChunks> chunks;
  if (part_only) {
    chunks.emplace(
        lattice.count[slow], options.rows,
        [&](std::int64_t a, std::int64_t b) {
          const InsidePoints found = lattice_points_inside(mesh, lattice, a, b);
          return PlaneChunks::Count{static_cast<double>(found.index.size()),
                                    static_cast<double>(found.duplicates)};
        },
        options.sum_parts);
    st.particles = static_cast<std::size_t>(chunks->points());
    st.overlap_points = static_cast<std::size_t>(chunks->overlapping());
  } else {
    inside = lattice_points_inside(mesh, lattice);
    st.particles = inside.index.size();
    st.overlap_points = inside.duplicates;
  }
  if (st.particles == 0)
    r.warnings.push_back("no lattice point falls inside the mesh: dx = " +
                         std::to_string(options.dx) + " is too coarse for it (or check --scale)");
  if (st.overlap_points)
    r.warnings.push_back(
        std::to_string(st.overlap_points) +
        " lattice points lie in two elements: the mesh overlaps itself (kept once)");
  const SurfaceSamples surface = sample_surfaces(mesh, options.surfaces, options.dx, &r.warnings);
  st.virtual_particles = surface.x.size();

  ParticleSet& ps = r.particles;
  ps.dim = st.dim;
  const std::size_t total = st.particles + st.virtual_particles;
  const std::size_t first = options.rows.first(total), n = options.rows.count(total);
  if (part_only) {
    // The part's rows among the inside points, [first, first + n) less the walls, and the
    // planes that hold them: only those are located.
    const PlaneChunks::Planes planes =
        chunks->planes_holding(first, std::min(first + n, st.particles));
    if (planes.end_plane > planes.first_plane)
      inside = lattice_points_inside(mesh, lattice, planes.first_plane, planes.end_plane);
    before = planes.before;
  }
  ps.resize(n);
  ps.n_real = n;
  ExtraField& normal = ps.add_field("normal", 3, "1", true, true);
  const double mass = options.rho0 * std::pow(options.dx, st.dim);
  const double h = options.h_factor * options.dx;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = first + k;  // index in the whole spray
    const bool wall = i >= st.particles;
    const Vec3 x = wall ? surface.x[i - st.particles] : lattice.point(inside.index[i - before]);
    for (int d = 0; d < 3; ++d) ps.x[d][k] = x[d];
    if (wall)
      for (int d = 0; d < 3; ++d) normal.data[3 * k + d] = surface.normal[i - st.particles][d];
    ps.m[k] = mass;
    ps.rho[k] = options.rho0;
    ps.h[k] = h;
    ps.material[k] = options.material;
    ps.kind[k] = wall ? Kind::wall : Kind::fluid;
    ps.id[k] = i;
  }
  st.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace armando::geometry
