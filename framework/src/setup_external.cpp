#include "setup_external.hpp"

#include <algorithm>
#include <cmath>

#include "armando/error.hpp"
#include "armando/geometry/read_mesh.hpp"
#include "armando/geometry/spray.hpp"
#include "armando/io/particle_file.hpp"

namespace armando {

namespace {

// Append the real particles of `src` to `ps`, mapping material names onto the case's.
void append_particles(ParticleSet& ps, const ParticleSet& src,
                      const std::vector<std::string>& names, const Case& c, int region_material,
                      bool keep_file_material, const std::filesystem::path& path) {
  if (src.dim != ps.dim)
    throw InputError("particle file " + path.string() + " is " + std::to_string(src.dim) +
                     "D but the case is " + std::to_string(ps.dim) + "D");
  for (std::size_t k = 0; k < src.n_real; ++k) {
    const std::size_t i = ps.add_real();
    for (int d = 0; d < 3; ++d) {
      ps.x[d][i] = src.x[d][k];
      ps.v[d][i] = src.v[d][k];
    }
    ps.rho[i] = src.rho[k];
    ps.p[i] = src.p[k];
    ps.e[i] = src.e[k];
    ps.m[i] = src.m[k];
    ps.h[i] = src.h[k];
    ps.kind[i] = src.kind[k] == Kind::ghost ? Kind::fluid : src.kind[k];
    int mat = region_material;
    if (keep_file_material) {
      const auto fm = static_cast<std::size_t>(src.material[k]);
      const std::string name = fm < names.size() ? names[fm] : std::to_string(src.material[k]);
      mat = c.material_index(name, SourceLocation{path.string(), 0, 0});
    }
    ps.material[i] = mat;
  }
  // Extra fields the file carries (a wall's surface normal, ...) come along.
  const std::size_t first = ps.size() - src.n_real;
  for (const auto& [name, f] : src.extras()) {
    ExtraField& dst = ps.add_field(name, f.components, f.unit, f.checkpoint, f.output);
    const auto nc = static_cast<std::size_t>(f.components);
    std::copy(f.data.begin(), f.data.begin() + static_cast<std::ptrdiff_t>(src.n_real * nc),
              dst.data.begin() + static_cast<std::ptrdiff_t>(first * nc));
  }
}

// A value the file holds that no particle can have: the dataset and index named (`first`:
// the file row of src's first particle). Zero density, mass or h means "not in the file"
// (missing datasets read as zero).
void check_file_values(const ParticleSet& src, const std::filesystem::path& path,
                       std::size_t first) {
  auto bad = [&](const char* dataset, std::size_t k, double v, const char* why) {
    throw InputError("particle file " + path.string() + ": dataset '" + dataset + "' holds " +
                     std::to_string(v) + " at index " + std::to_string(first + k) + " (" + why +
                     ")");
  };
  for (std::size_t k = 0; k < src.n_real; ++k) {
    if (!(src.rho[k] >= 0) || !std::isfinite(src.rho[k]))
      bad("rho", k, src.rho[k], "a density is positive");
    if (!(src.m[k] >= 0) || !std::isfinite(src.m[k])) bad("m", k, src.m[k], "a mass is positive");
    if (!(src.h[k] >= 0) || !std::isfinite(src.h[k]))
      bad("h", k, src.h[k], "a smoothing length is positive");
    if (!std::isfinite(src.e[k])) bad("e", k, src.e[k], "a specific energy is finite");
    for (int d = 0; d < 3; ++d) {
      if (!std::isfinite(src.x[d][k])) bad("position", k, src.x[d][k], "a position is finite");
      if (!std::isfinite(src.v[d][k])) bad("velocity", k, src.v[d][k], "a velocity is finite");
    }
  }
}

}  // namespace

RegionPart load_external(const std::string& shape, const std::filesystem::path& path,
                         const Params& r, const Case& c, int material, double rho0, ParticleSet& ps,
                         RowShare share, const PlaneChunks::SumParts& sum_parts) {
  if (shape == "file") {
    std::vector<std::string> names;
    std::size_t rows = 0;
    const std::size_t real = share.parts > 1 ? particle_file_count(path, &rows) : 0;
    const ParticleSet src = read_particle_file(path, &names, share);
    // The part's rows are share.first(rows) on; the file's real particles come first.
    const RegionPart part{share.parts > 1 ? real : src.n_real, share.first(rows)};
    check_file_values(src, path, part.first);
    // A region that names a material overrides the file's; otherwise file names map by name.
    append_particles(ps, src, names, c, material, r.string("material").empty(), path);
    const double dx = r.real("dx");
    for (std::size_t i = ps.size() - src.n_real; i < ps.size(); ++i) {
      if (r.real("rho") > 0 || !(ps.rho[i] > 0)) ps.rho[i] = rho0;
      if (r.real("h") > 0)
        ps.h[i] = r.real("h");
      else if (dx > 0 && r.given("h_factor"))
        ps.h[i] = r.real("h_factor") * dx;
      if (!(ps.h[i] > 0)) r.fail("h", "the particle file holds no smoothing length; give h or dx");
      if (r.real("mass") > 0) ps.m[i] = r.real("mass");
      if (!(ps.m[i] > 0)) r.fail("mass", "the particle file holds no mass; give mass");
    }
    return part;
  }
  // mesh: a lattice sprayed into a tetrahedral (3D) or triangle (2D) mesh, lengths scaled
  // from the mesh's unit to metres.
  geometry::Mesh mesh = geometry::read_mesh(path);
  geometry::scale_mesh(mesh, r.real("scale"));
  if (mesh.dim() != ps.dim)
    r.fail("path", "the mesh is " + std::to_string(mesh.dim()) + "D but the case is " +
                       std::to_string(ps.dim) + "D");
  geometry::SprayOptions o;
  o.dx = r.real("dx");
  if (!(o.dx > 0)) r.fail("dx", "a mesh region needs dx > 0");
  o.rho0 = rho0;
  o.h_factor = r.real("h") > 0 ? r.real("h") / o.dx : r.real("h_factor");
  o.material = material;
  o.offset =
      r.string("offset") == "node" ? geometry::LatticeOffset::node : geometry::LatticeOffset::cell;
  o.rows = share;
  o.sum_parts = sum_parts;
  const geometry::SprayResult res = geometry::spray(mesh, o);
  append_particles(ps, res.particles, {}, c, material, false, path);
  if (r.real("mass") > 0)
    for (std::size_t i = ps.size() - res.particles.n_real; i < ps.size(); ++i)
      ps.m[i] = r.real("mass");
  const std::size_t total = res.stats.particles + res.stats.virtual_particles;
  return RegionPart{total, share.first(total)};
}

}  // namespace armando
