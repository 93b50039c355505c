#include "armando/setup.hpp"

#include <spdlog/spdlog.h>

#include <array>
#include <cmath>
#include <limits>

#include "armando/io/plane_chunks.hpp"
#include "armando/parallel/comm.hpp"
#include "hydrostatic_start.hpp"
#include "region_shape.hpp"
#include "setup_checks.hpp"
#include "setup_external.hpp"
#include "velocity_profile.hpp"

namespace armando {

using setup::dot;
using setup::Shape;
using setup::Vec;
using setup::vec3;

namespace {

// The regions' particles (this rank's part of each, `share`) with their initial fields and
// their ids in the whole set; `dx_of_region`: the lattice spacing, 0 for files and meshes.
// The ranks of a distributed setup count a lattice's or a mesh's points together (each its
// chunks of planes, one sum: PlaneChunks); before each such count they agree on the errors
// their own parts met so far (a particle file's row, a hydrostatic density), so a rank that
// failed alone never leaves the others in the count: all stop with the lowest rank's error.
// An error after the last count is thrown on its rank alone (make_particles agrees on it).
void add_regions(const Case& c, const std::vector<std::shared_ptr<Eos>>& eos, RowShare share,
                 ParticleSet& ps, std::vector<double>& dx_of_region) {
  const int dim = c.dim;
  const bool part_only = share.parts > 1;
  // Every rank counts its own chunks when the parts are the ranks; a process making one part
  // of several alone (tests) counts them all.
  const PlaneChunks::SumParts sum_parts =
      part_only && parallel::size() == share.parts && parallel::rank() == share.part
          ? PlaneChunks::SumParts([](std::span<double> v) { parallel::sum_all(v); })
          : PlaneChunks::SumParts{};
  std::vector<Shape> previous;
  std::size_t id_base = 0;  // the region's first id: the particles of the regions before it
  std::string failed;       // this rank's error (a part only), until the ranks agree on it
  bool agreed = false;      // every rank holds the same error

  for (std::size_t ri = 0; ri < c.regions.size(); ++ri) {
    const Params& r = c.regions[ri];
    const std::string& shape = r.string("shape");
    if (sum_parts && shape != "file" && !agreed) {
      failed = parallel::first_of_ranks(failed);
      agreed = !failed.empty();
    }
    if (!failed.empty()) continue;
    try {
      const std::size_t first = ps.size();
      RegionPart part;  // the region's count, and this part's first index in it

      int mat = 0;
      if (!r.string("material").empty()) {
        const auto names = c.material_names();
        const auto it = std::find(names.begin(), names.end(), r.string("material"));
        if (it == names.end())
          r.fail("material",
                 "'" + r.string("material") + "' is not defined; materials: " + join(names));
        mat = static_cast<int>(it - names.begin());
      } else if (c.materials.size() > 1 && shape != "file")
        r.fail("material", "name the region's material (the case defines several)");
      const double rho0 = r.real("rho") > 0
                              ? r.real("rho")
                              : eos[static_cast<std::size_t>(mat)]->reference_density();

      if (shape == "file" || shape == "mesh") {
        if (r.string("path").empty()) r.fail("path", "a " + shape + " region needs path");
        std::filesystem::path path = r.string("path");
        if (path.is_relative()) path = c.dir / path;
        part = load_external(shape, path, r, c, mat, rho0, ps, share, sum_parts);
        dx_of_region.push_back(shape == "mesh" ? r.real("dx") : 0.0);
      } else {
        const double dx = r.real("dx");
        if (!(dx > 0)) r.fail("dx", "a lattice region needs dx > 0");
        const Shape s = setup::make_shape(r, dim);
        const double half = r.string("offset") == "cell" ? 0.5 : 0.0;
        // The counts were checked against the memory before (estimate_setup), so they fit.
        const auto nd = setup::lattice_counts(s, dim, dx, half);
        const std::array<long, 3> n{static_cast<long>(nd[0]), static_cast<long>(nd[1]),
                                    static_cast<long>(nd[2])};
        std::size_t overlapping = 0;
        const double h = r.real("h") > 0 ? r.real("h") : r.real("h_factor") * dx;
        const double mass = r.real("mass") > 0 ? r.real("mass") : rho0 * std::pow(dx, dim);
        const bool exclusive = r.boolean("exclusive");
        // The points the region keeps in planes [p0, p1) across the slowest axis (dim - 1), in
        // the one order of every rank and of a serial run (x fastest), until `f` returns false;
        // `taken`: inside an earlier region.
        const int slow = dim - 1;
        auto each_point = [&](long p0, long p1, auto&& f) {
          std::array<long, 3> from{0, 0, 0}, to = n;
          from[static_cast<std::size_t>(slow)] = p0;
          to[static_cast<std::size_t>(slow)] = p1;
          for (long iz = from[2]; iz < to[2]; ++iz)
            for (long iy = from[1]; iy < to[1]; ++iy)
              for (long ix = from[0]; ix < to[0]; ++ix) {
                const std::array<long, 3> idx{ix, iy, iz};
                Vec p{0, 0, 0};
                for (int k = 0; k < dim; ++k)
                  p[k] = s.lo[k] + (static_cast<double>(idx[k]) + half) * dx;
                if (!s.inside(p)) continue;
                bool taken = false;
                for (const auto& prev : previous) taken = taken || prev.inside(p);
                if (taken && exclusive) continue;
                if (!f(p, taken)) return;
              }
        };
        const long planes = n[static_cast<std::size_t>(slow)];
        std::size_t lo = 0, hi = std::numeric_limits<std::size_t>::max(), k = 0;
        long p0 = 0;
        if (part_only) {
          // A part: the points counted in chunks of planes, each rank its own chunks (a
          // collective sum), then only the planes of the part's block are walked.
          const PlaneChunks chunks(
              planes, share,
              [&](std::int64_t a, std::int64_t b) {
                PlaneChunks::Count cnt;
                each_point(a, b, [&](const Vec&, bool taken) {
                  ++cnt.points;
                  cnt.overlapping += taken ? 1 : 0;
                  return true;
                });
                return cnt;
              },
              sum_parts);
          part.count = static_cast<std::size_t>(chunks.points());
          overlapping = static_cast<std::size_t>(chunks.overlapping());
          lo = share.first(part.count);
          hi = lo + share.count(part.count);
          const PlaneChunks::Planes mine = chunks.planes_holding(lo, hi);
          p0 = mine.first_plane;
          k = mine.before;
        }
        part.first = lo;
        if (lo < hi)
          each_point(p0, planes, [&](const Vec& p, bool taken) {
            if (!part_only) {
              ++part.count;
              overlapping += taken ? 1 : 0;
            }
            if (k >= lo && k < hi) {
              const std::size_t i = ps.add_real();
              for (int d = 0; d < 3; ++d) ps.x[d][i] = p[d];
              ps.m[i] = mass;
              ps.rho[i] = rho0;
              ps.h[i] = h;
              ps.material[i] = mat;
            }
            return ++k < hi;
          });
        previous.push_back(s);
        if (overlapping > 0)
          spdlog::warn(
              "particles[{}] ({}): {} particles lie inside an earlier region and are kept "
              "(exclusive: false): there the two regions' masses add up",
              ri, shape, overlapping);
        dx_of_region.push_back(dx);
      }
      for (std::size_t i = first; i < ps.size(); ++i) ps.id[i] = id_base + part.first + (i - first);
      id_base += part.count;
      if (part.count == 0)
        r.fail("shape", "particles[" + std::to_string(ri) + "] (" + shape +
                            ") holds no particle (is dx larger than the region?)");

      // Per-region initial fields.
      const Vec v0 = r.reals("v").empty() ? Vec{0, 0, 0} : vec3(r.reals("v"), dim, r, "v");
      const double cv = c.materials[static_cast<std::size_t>(mat)].props.real("specific_heat");
      auto need_cv = [&](const char* key) {
        if (!(cv > 0))
          r.fail(key, "needs the material's specific_heat to turn a temperature into energy");
      };
      double e_uniform = r.real("e");
      if (r.real("temperature_rise") != 0.0) {
        need_cv("temperature_rise");
        e_uniform += cv * r.real("temperature_rise");
      }
      double peak = r.real("heat_peak_e");
      if (r.real("heat_peak_temperature") != 0.0) {
        need_cv("heat_peak_temperature");
        peak += cv * r.real("heat_peak_temperature");
      }
      Vec hc{0, 0, 0}, ha{0, 0, 0};
      bool axis = false;
      const double sigma = r.real("heat_sigma");
      if (peak != 0.0) {
        if (!(sigma > 0)) r.fail("heat_sigma", "Gaussian heating needs heat_sigma > 0");
        if (!r.reals("heat_centre").empty())
          hc = vec3(r.reals("heat_centre"), dim, r, "heat_centre");
        if (!r.reals("heat_axis").empty()) {
          ha = vec3(r.reals("heat_axis"), dim, r, "heat_axis");
          const double n = std::sqrt(dot(ha, ha));
          if (!(n > 0)) r.fail("heat_axis", "must not be zero");
          for (auto& x : ha) x /= n;
          axis = true;
        }
      }
      const Kind kind = r.string("kind") == "wall" ? Kind::wall : Kind::fluid;
      for (std::size_t i = first; i < ps.size(); ++i) {
        ps.kind[i] = kind;
        if (kind == Kind::fluid && !r.reals("v").empty())
          for (int k = 0; k < 3; ++k) ps.v[k][i] = v0[k];
        double e = e_uniform;
        if (peak != 0.0) {
          Vec d{ps.x[0][i] - hc[0], ps.x[1][i] - hc[1], ps.x[2][i] - hc[2]};
          if (axis) {
            const double t = dot(d, ha);
            for (int k = 0; k < 3; ++k) d[k] -= t * ha[k];
          }
          e += peak * std::exp(-0.5 * dot(d, d) / (sigma * sigma));
        }
        if (shape == "file" && !r.given("e") && peak == 0.0 && r.real("temperature_rise") == 0.0)
          continue;  // keep the file's energy
        ps.e[i] = e;
      }
      if (kind == Kind::fluid) apply_velocity_profile(r, dim, first, ps);
      if (r.given("hydrostatic_level"))
        set_hydrostatic_density(ps, first, ps.size(), *eos[static_cast<std::size_t>(mat)], rho0,
                                r.real("hydrostatic_level"), r.real("hydrostatic_g"), dim - 1, r);
    } catch (const InputError& e) {
      if (!part_only) throw;
      failed = e.what();
    }
  }
  if (!failed.empty()) throw InputError(failed);
}

}  // namespace

ParticleSet make_particles(const Case& c, const std::vector<std::shared_ptr<Eos>>& eos,
                           RowShare share) {
  ParticleSet ps;
  ps.dim = c.dim;
  std::vector<double> dx_of_region;
  if (share.parts <= 1) {
    add_regions(c, eos, share, ps, dx_of_region);
    check_particle_setup(c, ps, dx_of_region);
    return ps;
  }
  // A bad value in one rank's part (a particle file's row, a hydrostatic density the EOS
  // cannot give) stops every rank alike, before the checks' reductions.
  std::string bad;
  try {
    add_regions(c, eos, share, ps, dx_of_region);
  } catch (const InputError& e) {
    bad = e.what();
  }
  bad = parallel::first_of_ranks(bad);
  if (!bad.empty()) throw InputError(bad);
  check_particle_setup(c, ps, dx_of_region, true);
  return ps;
}

}  // namespace armando
