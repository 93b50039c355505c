// Signal-velocity artificial viscosity (Monaghan 1997, "SPH and Riemann solvers") with the
// artificial thermal conductivity of Price (2008, J. Comput. Phys. 227, 10040):
//   w_ij    = v_ij . x_ij / r_ij                 (v_ij = v_i - v_j, x_ij = x_i - x_j)
//   v_sig   = c_i + c_j - beta w_ij              (approaching pairs, w_ij < 0)
//   Pi_ij   = -(alpha/2) v_sig w_ij / rho_ij     (rho_ij the pair mean)
//   a_i     += - sum_j m_j Pi_ij grad_i W_ij
//   de_i/dt += 1/2 sum_j m_j Pi_ij v_ij . grad_i W_ij
//   de_i/dt += sum_j m_j alpha_u vsig_u (e_i - e_j) (x_ij . grad_i W_ij) / (r_ij rho_ij),
//   vsig_u  = sqrt(|p_i - p_j| / rho_ij)         (every pair, separating ones too)
// Why this and not the Monaghan (1992) form: there mu_ij ~ h_ij w_ij / r_ij, so a pair closer
// than h is damped h/r times harder; with a fixed h that spans many particles (the Liu & Liu
// tube has h = 8 dx on its dense side) the shock and rarefaction are over-smeared. Here the
// dissipation scales with the jump in velocity only, like the upwind part of a Riemann
// solver. The conductivity removes the pressure blip at a contact (the "wall heating" of SPH)
// and is driven by the pressure jump, so it switches itself off where p is smooth.
// Both pair sums are antisymmetric in i, j: momentum and total energy are conserved.
#include <cmath>

#include "armando/term.hpp"

namespace armando {
namespace {

class SignalViscosity final : public Term {
 public:
  static std::vector<ParamSpec> parameters() {
    return {ParamSpec::real("alpha", "", "viscosity coefficient (Monaghan 1997: 1)")
                .def(1.0)
                .at_least(0.0),
            ParamSpec::real("beta", "", "weight of the approach speed in v_sig (Monaghan 1997: 2)")
                .def(2.0)
                .at_least(0.0),
            ParamSpec::real("alpha_u", "",
                            "artificial conductivity coefficient (Price 2008: 1); "
                            "0 switches it off")
                .def(1.0)
                .at_least(0.0)};
  }
  SignalViscosity(const Params& p, const ModelContext&)
      : alpha_(p.real("alpha")), beta_(p.real("beta")), alpha_u_(p.real("alpha_u")) {}

  void accumulate(std::size_t i, const NeighbourBlock& b, const StepContext& ctx,
                  ParticleRates& r) const override {
    const ParticleSet& ps = ctx.ps;
    const auto& v = ps.v;
    const double* m = ps.m.data();
    const double* rho = ps.rho.data();
    const double* c = ps.c.data();
    const double* p = ps.p.data();
    const double* e = ps.e.data();
    const double vxi = v[0][i], vyi = v[1][i], vzi = v[2][i];
    double ax = 0.0, ay = 0.0, az = 0.0, de = 0.0, heat = 0.0;
    for (std::size_t k = 0; k < b.n; ++k) {
      const Index j = b.j[k];
      const double rr = b.r[k];
      if (rr <= 0.0) continue;  // coincident particles: no direction, no signal
      const double rhoij = 0.5 * (rho[i] + rho[j]);
      const double vx = vxi - v[0][j], vy = vyi - v[1][j], vz = vzi - v[2][j];
      const double w = (vx * b.dx[k] + vy * b.dy[k] + vz * b.dz[k]) / rr;
      if (w < 0.0) {
        const double vsig = c[i] + c[j] - beta_ * w;
        const double mpi = -0.5 * alpha_ * m[j] * vsig * w / rhoij;
        ax -= mpi * b.gx[k];
        ay -= mpi * b.gy[k];
        az -= mpi * b.gz[k];
        de += mpi * (vx * b.gx[k] + vy * b.gy[k] + vz * b.gz[k]);
      }
      if (alpha_u_ > 0.0) {
        const double vsig_u = std::sqrt(std::abs(p[i] - p[j]) / rhoij);
        // x_ij . grad_i W_ij / r_ij = dW/dr <= 0: heat flows from the hotter particle.
        const double dwdr = (b.dx[k] * b.gx[k] + b.dy[k] * b.gy[k] + b.dz[k] * b.gz[k]) / rr;
        heat += m[j] * vsig_u * (e[i] - e[j]) * dwdr / rhoij;
      }
    }
    r.a[0] += ax;
    r.a[1] += ay;
    r.a[2] += az;
    r.dedt += 0.5 * de + alpha_u_ * heat;
  }

 private:
  double alpha_, beta_, alpha_u_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::SignalViscosity, "signal_viscosity",
                 "Monaghan (1997) signal-velocity viscosity with Price (2008) artificial "
                 "conductivity")
