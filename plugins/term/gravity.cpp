// Uniform gravity: a_i += g for every real fluid particle (walls and ghosts do not move).
// Default: 9.81 m/s^2 downwards along the last axis of the case (z in 3D, y in 2D, x in 1D),
// i.e. "up" is the highest coordinate the case has. Components of a given g beyond the
// case's dimension must be zero (they could never act).
#include <algorithm>
#include <string>
#include <vector>

#include "armando/term.hpp"

namespace armando {
namespace {

class GravityTerm final : public Term {
 public:
  static std::vector<ParamSpec> parameters() {
    return {ParamSpec::reals("g", "m/s^2",
                             "acceleration [gx, gy, gz]; if not given, -9.81 along the case's "
                             "last axis (z in 3D, y in 2D, x in 1D)",
                             3)
                .def(std::vector<double>{0.0, 0.0, -9.81})};
  }
  GravityTerm(const Params& p, const ModelContext& ctx) {
    const int dim = ctx.dim;
    if (p.given("g")) {
      const auto& g = p.reals("g");
      for (int d = 0; d < 3; ++d) {
        if (d >= dim && g[d] != 0.0)
          p.fail("g", "component " + std::to_string(d + 1) + " is nonzero but the case is " +
                          std::to_string(dim) + "D");
        g_[d] = g[d];
      }
    } else if (dim >= 1 && dim <= 3) {
      g_[dim - 1] = -9.81;
    }
  }

  bool pairwise() const override { return false; }

  void apply(const StepContext& ctx, Rates& rates) const override {
    const ParticleSet& ps = ctx.ps;
    const std::size_t n = std::min(ps.n_real, rates.a[0].size());
    for (int d = 0; d < 3; ++d) {
      if (g_[d] == 0.0) continue;
      double* a = rates.a[d].data();
      const double g = g_[d];
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < n; ++i)
        if (ps.kind[i] == Kind::fluid) a[i] += g;
    }
  }

  // The field a = g is -grad(-g.x): the fluid particles' potential energy is -sum m g.x.
  double potential_energy(const ParticleSet& ps) const override {
    double u = 0.0;
    for (std::size_t i = 0; i < ps.n_real; ++i)
      if (ps.kind[i] == Kind::fluid)
        u -= ps.m[i] * (g_[0] * ps.x[0][i] + g_[1] * ps.x[1][i] + g_[2] * ps.x[2][i]);
    return u;
  }

 private:
  double g_[3] = {0.0, 0.0, 0.0};
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::GravityTerm, "gravity",
                 "uniform gravitational acceleration on fluid particles (GRAVITY)")
