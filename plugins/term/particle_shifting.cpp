// Particle shifting (Lind, Xu, Stansby & Rogers 2012), in the velocity form of Skillen,
// Lind, Stansby & Rogers (2013): particles are carried with v + dv_i, where
//   dv_i   = -A h_i |v_i| grad C_i,
//   grad C_i = sum_j (m_j/rho_j) [1 + R (W_ij / W(dp_i))^n] grad_i W_ij,
// the per-step shift dr = -D grad C with Skillen's D = A h |v| dt, as a drift velocity. On a
// regular arrangement grad C = 0; where particles bunch or open gaps (the streamlines of a
// vortex, the stagnation corners of a cavity) it moves them down the gradient of their
// concentration, and Lind's factor (R = 0.2, n = 4, dp_i = (m_i/rho_i)^(1/dim)) keeps pairs
// from forming. The drift goes through the XSPH channel (the integrator moves x with v + dv);
// v itself is not re-interpolated to the shifted position, an error first order in the shift.
// Next to a free surface the concentration gradient is the surface's, not disorder's: a
// particle whose kernel sum sum_j (m_j/rho_j) W_ij (with itself) is below `surface` is not
// shifted. Ghost (mirror) particles in the block push particles off the walls they mirror.
#include <cmath>

#include "armando/term.hpp"

namespace armando {
namespace {

class ParticleShiftingTerm final : public Term {
 public:
  bool drifts_particles() const override { return true; }
  static std::vector<ParamSpec> parameters() {
    return {ParamSpec::real("A", "", "shift coefficient: dr = -A h |v| dt grad C (Skillen 2013: 2)")
                .def(2.0)
                .positive(),
            ParamSpec::real("R", "", "anti-pairing weight of (W_ij/W(dp))^n (Lind 2012: 0.2)")
                .def(0.2)
                .at_least(0.0),
            ParamSpec::real("n", "", "anti-pairing exponent (Lind 2012: 4)").def(4.0).positive(),
            ParamSpec::real("surface", "",
                            "no shift where the kernel sum falls below this (a free surface)")
                .def(0.9)
                .range(0.0, 1.0)};
  }
  ParticleShiftingTerm(const Params& p, const ModelContext& ctx)
      : A_(p.real("A")),
        R_(p.real("R")),
        n_(p.real("n")),
        surface_(p.real("surface")),
        dim_(ctx.dim) {}

  bool drifts() const override { return true; }

  void accumulate(std::size_t i, const NeighbourBlock& b, const StepContext& ctx,
                  ParticleRates& r) const override {
    const ParticleSet& ps = ctx.ps;
    const double* m = ps.m.data();
    const double* rho = ps.rho.data();
    const double h = ps.h[i], vi = m[i] / rho[i];
    double g = 0;
    const double w_self = ctx.kernel.eval(0.0, h, g);
    const double w_dp = ctx.kernel.eval(std::pow(vi, 1.0 / dim_), h, g);
    double sum = vi * w_self, cx = 0, cy = 0, cz = 0;
    for (std::size_t k = 0; k < b.n; ++k) {
      const Index j = b.j[k];
      const double vj = m[j] / rho[j];
      sum += vj * b.w[k];
      const double f = vj * (1.0 + R_ * std::pow(b.w[k] / w_dp, n_));
      cx += f * b.gx[k];
      cy += f * b.gy[k];
      cz += f * b.gz[k];
    }
    if (sum < surface_) return;
    const double speed =
        std::sqrt(ps.v[0][i] * ps.v[0][i] + ps.v[1][i] * ps.v[1][i] + ps.v[2][i] * ps.v[2][i]);
    const double d = -A_ * h * speed;
    r.xsph[0] += d * cx;
    r.xsph[1] += d * cy;
    r.xsph[2] += d * cz;
  }

 private:
  double A_, R_, n_, surface_;
  int dim_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::ParticleShiftingTerm, "particle_shifting",
                 "Lind et al. (2012) particle shifting as a drift velocity -A h |v| grad C "
                 "(Skillen et al. 2013): keeps the particles of confined flows evenly spread")
