// Monaghan (1992) artificial viscosity, as in Liu & Liu 2003 eqs. 4.66-4.67:
//   mu_ij = h_ij v_ij.x_ij / (r_ij^2 + eta2 h_ij^2)           for v_ij.x_ij < 0, else Pi = 0
//   Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij        (bars: pair means)
//   a_i     += - sum_j m_j Pi_ij grad_i W_ij
//   de_i/dt += 1/2 sum_j m_j Pi_ij v_ij . grad_i W_ij
// with v_ij = v_i - v_j, x_ij = x_i - x_j, h_ij, c_ij, rho_ij arithmetic means.
//
// max_dt: Monaghan's (1992) condition with the viscous signal speed,
//   dt <= courant * min_i h_i / (c_i + 0.6 (alpha c_i + beta max_j |mu_ij|)),
// taken over the real particles; max |mu_ij| is recorded per particle during accumulate()
// (each particle writes its own slot, so the pair loop stays parallel).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "armando/term.hpp"

namespace armando {
namespace {

class ArtificialViscosity final : public Term {
 public:
  static std::vector<ParamSpec> parameters() {
    return {
        ParamSpec::real("alpha", "", "linear (bulk) coefficient").def(1.0).at_least(0.0),
        ParamSpec::real("beta", "", "quadratic (von Neumann-Richtmyer) coefficient")
            .def(2.0)
            .at_least(0.0),
        ParamSpec::real("eta2", "", "eta^2: keeps mu_ij finite as r_ij -> 0, in units of h_ij^2")
            .def(0.01)
            .positive(),
        ParamSpec::real("courant", "", "factor C of the time-step limit (max_dt)")
            .def(0.3)
            .positive()};
  }
  ArtificialViscosity(const Params& p, const ModelContext&)
      : alpha_(p.real("alpha")),
        beta_(p.real("beta")),
        eta2_(p.real("eta2")),
        courant_(p.real("courant")) {}

  void begin(const StepContext& ctx) override { mu_max_.assign(ctx.ps.size(), 0.0); }

  void accumulate(std::size_t i, const NeighbourBlock& b, const StepContext& ctx,
                  ParticleRates& r) const override {
    const ParticleSet& ps = ctx.ps;
    const auto& v = ps.v;
    const double* m = ps.m.data();
    const double* rho = ps.rho.data();
    const double* c = ps.c.data();
    const double* h = ps.h.data();
    const double vxi = v[0][i], vyi = v[1][i], vzi = v[2][i];
    double ax = 0.0, ay = 0.0, az = 0.0, de = 0.0, mu_max = 0.0;
    for (std::size_t k = 0; k < b.n; ++k) {
      const Index j = b.j[k];
      const double vx = vxi - v[0][j], vy = vyi - v[1][j], vz = vzi - v[2][j];
      const double vr = vx * b.dx[k] + vy * b.dy[k] + vz * b.dz[k];
      if (vr >= 0.0) continue;  // separating pairs feel no viscosity
      const double hij = 0.5 * (h[i] + h[j]);
      const double mu = hij * vr / (b.r[k] * b.r[k] + eta2_ * hij * hij);
      const double cij = 0.5 * (c[i] + c[j]);
      const double rhoij = 0.5 * (rho[i] + rho[j]);
      const double mpi = m[j] * (beta_ * mu - alpha_ * cij) * mu / rhoij;
      ax -= mpi * b.gx[k];
      ay -= mpi * b.gy[k];
      az -= mpi * b.gz[k];
      de += mpi * (vx * b.gx[k] + vy * b.gy[k] + vz * b.gz[k]);
      mu_max = std::max(mu_max, -mu);
    }
    r.a[0] += ax;
    r.a[1] += ay;
    r.a[2] += az;
    r.dedt += 0.5 * de;
    if (i < mu_max_.size()) mu_max_[i] = mu_max;
  }

  double max_dt(const StepContext& ctx, const Rates&) const override {
    const ParticleSet& ps = ctx.ps;
    double dt = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      const double mu = i < mu_max_.size() ? mu_max_[i] : 0.0;
      const double speed = ps.c[i] + 0.6 * (alpha_ * ps.c[i] + beta_ * mu);
      if (speed > 0.0) dt = std::min(dt, courant_ * ps.h[i] / speed);
    }
    return dt;
  }

 private:
  double alpha_, beta_, eta2_, courant_;
  // Largest |mu_ij| seen by each particle in the last evaluation (slot i written by i only).
  mutable std::vector<double> mu_max_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::ArtificialViscosity, "artificial_viscosity",
                 "Monaghan (1992) artificial viscosity for approaching pairs (ART_VISC)")
