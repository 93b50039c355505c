// Laminar (Newtonian, incompressible-flow) viscosity of Morris, Fox & Zhu (1997, eq. 8):
//   a_i += sum_j m_j (mu_i + mu_j)/(rho_i rho_j) F_ij v_ij,
//   F_ij = (x_ij . grad_i W_ij) / (r_ij^2 + eta^2 h_ij^2)   (<= 0),   v_ij = v_i - v_j
//   de_i/dt += -1/2 sum_j m_j (mu_i + mu_j)/(rho_i rho_j) F_ij |v_ij|^2   (>= 0)
// A second derivative made with one kernel gradient: unlike the nested first derivatives of
// term 'viscosity', it has no odd-even null space, so shear profiles between walls come out
// smooth (Couette, Poiseuille). The energy rate is half the pair's work, so kinetic plus
// internal energy is conserved. Divergence (bulk) viscosity is not represented: use it for
// nearly incompressible flow. max_dt: the viscous diffusion limit 0.125 h^2 / nu.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "armando/eos.hpp"
#include "armando/integrator.hpp"
#include "armando/term.hpp"

namespace armando {
namespace {

class LaminarViscosity final : public Term {
 public:
  static std::vector<ParamSpec> parameters() {
    return {
        ParamSpec::real("eta", "", "eta of the r^2 + eta^2 h^2 regulariser").def(0.1).positive(),
        ParamSpec::real("courant", "", "factor C of the diffusion limit dt <= C h^2/nu")
            .def(0.125)
            .positive()};
  }
  LaminarViscosity(const Params& p, const ModelContext&)
      : eta2_(p.real("eta") * p.real("eta")), courant_(p.real("courant")) {}

  void begin(const StepContext& ctx) override {
    mu_.assign(ctx.eos.size(), 0.0);
    for (std::size_t k = 0; k < ctx.eos.size(); ++k)
      if (ctx.eos[k]) mu_[k] = ctx.eos[k]->viscosity();
  }

  void accumulate(std::size_t i, const NeighbourBlock& b, const StepContext& ctx,
                  ParticleRates& r) const override {
    const ParticleSet& ps = ctx.ps;
    const double mui = mu_[static_cast<std::size_t>(ps.material[i])];
    const double rhoi = ps.rho[i], hi = ps.h[i];
    double ax = 0, ay = 0, az = 0, de = 0;
    for (std::size_t k = 0; k < b.n; ++k) {
      const Index j = b.j[k];
      const double mu = mui + mu_[static_cast<std::size_t>(ps.material[j])];
      const double hij = 0.5 * (hi + ps.h[j]);
      const double xg = b.dx[k] * b.gx[k] + b.dy[k] * b.gy[k] + b.dz[k] * b.gz[k];
      const double f =
          ps.m[j] * mu / (rhoi * ps.rho[j]) * xg / (b.r[k] * b.r[k] + eta2_ * hij * hij);
      ax += f * b.dvx[k];
      ay += f * b.dvy[k];
      az += f * b.dvz[k];
      de -= 0.5 * f * (b.dvx[k] * b.dvx[k] + b.dvy[k] * b.dvy[k] + b.dvz[k] * b.dvz[k]);
    }
    r.a[0] += ax;
    r.a[1] += ay;
    r.a[2] += az;
    r.dedt += de;
  }

  double max_dt(const StepContext& ctx, const Rates&) const override {
    const ParticleSet& ps = ctx.ps;
    double dt = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      const double nu =
          mu_.empty() ? 0.0 : mu_[static_cast<std::size_t>(ps.material[i])] / ps.rho[i];
      if (nu > 0 && moves(ps.kind[i])) dt = std::min(dt, courant_ * ps.h[i] * ps.h[i] / nu);
    }
    return dt;
  }

 private:
  double eta2_, courant_;
  std::vector<double> mu_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::LaminarViscosity, "laminar_viscosity",
                 "Newtonian viscosity of Morris, Fox & Zhu (1997): one kernel gradient, "
                 "smooth shear profiles")
