// PUFF EOS, the three-region form of hydrocodes such as Autodyn (mu = rho/rho0 - 1,
// eta = rho/rho0):
//   compression     mu >= 0:          p = (a1 mu + a2 mu^2 + a3 mu^3)(1 - Gamma mu/2) + Gamma rho e
//   cold expansion  mu < 0, e <  es:  p = (t1 mu + t2 mu^2)(1 - Gamma mu/2) + Gamma rho e
//   hot expansion   mu < 0, e >= es:  p = rho [h0 + (gamma0 - h0) sqrt(eta)]
//                                           [e - es (1 - exp(N (eta - 1)/eta^2))]
// with Gamma rho = gamma0 rho0 in the first two branches (as in the shock EOS: then the
// (1 - Gamma mu/2) factor is exactly the Mie-Grueneisen shift from the Hugoniot
// a1 mu + a2 mu^2 + a3 mu^3), and N = a1 / (gamma0 rho0 es) constant, the value that makes the
// hot branch's zero-energy curve start with bulk modulus a1 at eta = 1. The hot branch's
// Grueneisen gamma goes from gamma0 at rho0 to h0 at vanishing density. t1 = 0 (the
// default) means t1 = a1, as in the polynomial EOS.
//
// Continuity: p is continuous across mu = 0 for every e (all three branches give
// gamma0 rho0 e there). Across e = es at mu < 0 the published model itself jumps; the jump
// vanishes linearly as mu -> 0 (it is about mu (a1 - t1 + rho0 es (3 gamma0 - h0)/2)).
// The original code tested e < es twice, so its hot branch never ran; here it does.
// Temperature: T = t0 + (e - e_s(rho))/c_v with e_s the isentrope through (rho0, e = 0)
// (PointwiseEos::reference_energy), so reversible compression is not counted as heating.
#include <cmath>

#include "pointwise_eos.hpp"

namespace armando {
namespace {

class PuffEos final : public eos_support::PointwiseEos<PuffEos> {
 public:
  static constexpr const char* config_name = "puff";

  static std::vector<ParamSpec> parameters() {
    return {
        eos_support::rho0_spec(),
        ParamSpec::real("a1", "Pa", "linear coefficient (bulk modulus) in compression").positive(),
        ParamSpec::real("a2", "Pa", "quadratic coefficient in compression").def(0.0),
        ParamSpec::real("a3", "Pa", "cubic coefficient in compression").def(0.0),
        ParamSpec::real("gamma0", "", "Grueneisen gamma at rho0").positive(),
        ParamSpec::real("h0", "", "Grueneisen gamma of the hot expanded state as rho -> 0")
            .at_least(0.0),
        ParamSpec::real("es", "J/kg", "specific sublimation energy").positive(),
        ParamSpec::real("t1", "Pa", "linear coefficient in cold expansion; 0 means a1").def(0.0),
        ParamSpec::real("t2", "Pa", "quadratic coefficient in cold expansion").def(0.0),
        eos_support::min_pressure_spec(),
        eos_support::viscosity_spec()};
  }

  PuffEos(const Params& p, const ModelContext&)
      : PointwiseEos(p),
        a1_(p.real("a1")),
        a2_(p.real("a2")),
        a3_(p.real("a3")),
        gamma0_(p.real("gamma0")),
        h0_(p.real("h0")),
        es_(p.real("es")),
        t1_(p.real("t1") != 0.0 ? p.real("t1") : a1_),
        t2_(p.real("t2")),
        n_(a1_ / (gamma0_ * rho0_ * es_)) {}

  bool raw_state(double rho, double e, double& p, double& c2) const {
    const double eta = rho / rho0_;
    const double mu = eta - 1.0;
    const double g_rho = gamma0_ * rho0_;
    double dp_deta, dp_de;
    if (mu >= 0.0 || e < es_) {
      // Polynomial on the reference curve times (1 - gamma0 mu / (2 (1 + mu))).
      double poly, dpoly;
      if (mu >= 0.0) {
        poly = mu * (a1_ + mu * (a2_ + mu * a3_));
        dpoly = a1_ + mu * (2.0 * a2_ + 3.0 * mu * a3_);
      } else {
        poly = mu * (t1_ + mu * t2_);
        dpoly = t1_ + 2.0 * mu * t2_;
      }
      const double shift = 1.0 - 0.5 * gamma0_ * mu / eta;
      const double dshift = -0.5 * gamma0_ / (eta * eta);
      p = poly * shift + g_rho * e;
      dp_deta = dpoly * shift + poly * dshift;
      dp_de = g_rho;
    } else {
      const double root = std::sqrt(eta);
      const double g = h0_ + (gamma0_ - h0_) * root;  // hot-branch Grueneisen gamma
      const double dg = 0.5 * (gamma0_ - h0_) / root;
      const double x = std::exp(n_ * mu / (eta * eta));
      const double dx = x * n_ * (2.0 - eta) / (eta * eta * eta);
      const double excess = e - es_ * (1.0 - x);  // energy above the cold expansion curve
      p = rho * g * excess;
      // p = rho0 eta g(eta) excess(eta): product rule in eta.
      dp_deta = rho0_ * ((g + eta * dg) * excess + eta * g * es_ * dx);
      dp_de = rho * g;
    }
    c2 = eos_support::sound_speed_squared(dp_deta / rho0_, dp_de, p, rho);
    return true;
  }
  [[noreturn]] void reject(double, double) const { throw RunError("puff: invalid state"); }

 private:
  double a1_, a2_, a3_, gamma0_, h0_, es_, t1_, t2_;
  double n_;  // a1 / (gamma0 rho0 es)
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::PuffEos, "puff",
                 "PUFF EOS: compression, cold expansion and hot (sublimating) expansion; "
                 "temperature above the isentrope through (rho0, e = 0)")
