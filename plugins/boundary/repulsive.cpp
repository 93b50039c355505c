// Repulsive walls: the Lennard-Jones-like boundary force of Monaghan (1994) in the form of
// Liu & Liu (2003, eq. 4.93), acting on every fluid particle within r0 of a wall particle or
// of a wall surface:
//   a_i += D [(r0/r)^n1 - (r0/r)^n2] x_ij / r^2      (r < r0; zero beyond)
// with x_ij from the wall point j to i, r = |x_ij|. Both powers exceed 1, so the force grows
// without bound as r -> 0: no particle reaches the wall. The force derives from a potential,
// so a particle bounces elastically. D [m^2/s^2] should be of the order of the square of the
// largest speed (5 g H for a dam break); r0 about the initial particle spacing. The
// defaults are the book's (its shear-driven cavity, dx = 2.5e-5 m): D = 0.01, r0 = 1.25e-5 m,
// n1 = 12, n2 = 4.
//
// shape: particles (default) pushes away from the case's wall particles (kind: wall regions,
// boundary/fixed_particles); any other shape pushes along the wall normal from the closest
// surface point (wall_shape.hpp), and may move (wall_motion.hpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "armando/boundary.hpp"
#include "wall_motion.hpp"
#include "wall_shape.hpp"

namespace armando {
namespace {

using walls::Vec;

class RepulsiveWall final : public Boundary {
 public:
  static std::vector<ParamSpec> parameters() {
    std::vector<ParamSpec> specs{
        ParamSpec::real("D", "m^2/s^2", "strength (about the square of the largest speed)")
            .def(0.01)
            .positive(),
        ParamSpec::real("r0", "m", "cut-off distance (about the initial particle spacing)")
            .def(1.25e-5)
            .positive(),
        ParamSpec::real("n1", "", "repulsive exponent").def(12.0).positive(),
        ParamSpec::real("n2", "", "second exponent (n1 > n2)").def(4.0).positive(),
    };
    for (auto& s : walls::WallShape::parameters()) {
      if (s.name == "shape") {
        s.choices.insert(s.choices.begin(), "particles");
        s.default_value = std::string("particles");
        s.doc = "particles: the case's wall particles; or a wall surface: " + s.doc;
      }
      specs.push_back(std::move(s));
    }
    for (auto& s : walls::Motion::parameters()) specs.push_back(std::move(s));
    return specs;
  }

  RepulsiveWall(const Params& p, const ModelContext& ctx)
      : D_(p.real("D")),
        r0_(p.real("r0")),
        n1_(p.real("n1")),
        n2_(p.real("n2")),
        motion_(p, ctx.dim) {
    if (!(n1_ > n2_)) p.fail("n1", "must exceed n2");
    if (p.string("shape") != "particles") shape_.emplace(p, ctx);
  }

  void apply(const StepContext& ctx, Rates& rates) const override {
    const ParticleSet& ps = ctx.ps;
    const std::size_t n = std::min(ps.n_real, rates.a[0].size());
    if (shape_) {
      const Vec disp = motion_.displacement(ctx.t);
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        if (ps.kind[i] != Kind::fluid) continue;
        walls::WallPoint w[walls::WallShape::max_walls];
        const int k = shape_->near(Vec{ps.x[0][i], ps.x[1][i], ps.x[2][i]}, r0_, disp, w);
        for (int q = 0; q < k; ++q) {
          const double f = force_over_r(w[q].d) * w[q].d;
          for (int a = 0; a < 3; ++a) rates.a[a][i] += f * w[q].n[a];
        }
      }
      return;
    }
    // Wall particles on cells of edge r0 (walls may move: hashed anew each evaluation).
    std::unordered_map<std::int64_t, std::vector<Index>> cells;
    for (std::size_t j = 0; j < ps.n_real; ++j)
      if (ps.kind[j] == Kind::wall) cells[key(ps, j, 0, 0, 0)].push_back(static_cast<Index>(j));
    if (cells.empty()) return;
    const int sz = ps.dim >= 3 ? 1 : 0, sy = ps.dim >= 2 ? 1 : 0;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (ps.kind[i] != Kind::fluid) continue;
      double acc[3] = {0, 0, 0};
      for (int ox = -1; ox <= 1; ++ox)
        for (int oy = -sy; oy <= sy; ++oy)
          for (int oz = -sz; oz <= sz; ++oz) {
            const auto it = cells.find(key(ps, i, ox, oy, oz));
            if (it == cells.end()) continue;
            for (const Index j : it->second) {
              const double dx[3] = {ps.x[0][i] - ps.x[0][j], ps.x[1][i] - ps.x[1][j],
                                    ps.x[2][i] - ps.x[2][j]};
              const double r = std::sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]);
              if (!(r < r0_) || r == 0.0) continue;
              const double f = force_over_r(r);
              for (int a = 0; a < 3; ++a) acc[a] += f * dx[a];
            }
          }
      for (int a = 0; a < 3; ++a) rates.a[a][i] += acc[a];
    }
  }

 private:
  // D [(r0/r)^n1 - (r0/r)^n2] / r^2 for r < r0.
  double force_over_r(double r) const {
    if (!(r < r0_) || !(r > 0)) return 0.0;
    const double s = r0_ / r;
    return D_ * (std::pow(s, n1_) - std::pow(s, n2_)) / (r * r);
  }

  std::int64_t key(const ParticleSet& ps, std::size_t i, int ox, int oy, int oz) const {
    const auto c = [&](int a, int o) {
      return static_cast<std::int64_t>(std::floor(ps.x[a][i] / r0_)) + o;
    };
    return walls::cell_key(c(0, ox), c(1, oy), c(2, oz));
  }

  double D_, r0_, n1_, n2_;
  walls::Motion motion_;
  std::optional<walls::WallShape> shape_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::RepulsiveWall, "repulsive",
                 "Lennard-Jones-like wall force of Monaghan (1994) as in Liu & Liu (2003), from "
                 "wall particles or a wall surface")
