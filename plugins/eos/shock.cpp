// Mie-Grueneisen EOS with the linear shock Hugoniot (U_s = c0 + s u_p) as reference curve,
// mu = rho/rho0 - 1, Gamma rho = gamma0 rho0:
//   p_H = rho0 c0^2 mu (1 + mu) / [1 - (s-1) mu]^2
//   e_H = p_H mu / (2 rho0 (1 + mu))
//   p   = p_H + gamma0 rho0 (e - e_H)
//       = rho0 c0^2 [mu + (1 - gamma0/2) mu^2] / D^2 + gamma0 rho0 e,   D = 1 - (s-1) mu.
// The same expression serves tension (mu < 0), as in the original code.
// Temperature: T = t0 + (e - e_s(rho))/c_v with e_s the isentrope through (rho0, e = 0)
// (PointwiseEos::reference_energy), so reversible compression is not counted as heating.
//
// For s > 1 the Hugoniot pressure diverges at D = 0, i.e. rho = rho0 s/(s-1) (1.955 rho0 for
// mercury): no shock reaches that density. A particle at or beyond it is a RunError naming the
// limit, rather than a clamp that would hide a broken run behind a finite pressure.
#include <cmath>
#include <sstream>

#include "pointwise_eos.hpp"

namespace armando {
namespace {

class ShockEos final : public eos_support::PointwiseEos<ShockEos> {
 public:
  static constexpr const char* config_name = "shock";

  static std::vector<ParamSpec> parameters() {
    return {
        eos_support::rho0_spec(),
        ParamSpec::real("c0", "m/s", "bulk sound speed (intercept of U_s = c0 + s u_p)").positive(),
        ParamSpec::real("gamma0", "", "Grueneisen gamma at rho0 (Gamma rho = gamma0 rho0)")
            .at_least(0.0),
        ParamSpec::real("s", "", "slope of U_s = c0 + s u_p").at_least(0.0),
        eos_support::min_pressure_spec(),
        eos_support::viscosity_spec()};
  }

  ShockEos(const Params& p, const ModelContext&)
      : PointwiseEos(p),
        k_(rho0_ * p.real("c0") * p.real("c0")),
        gamma0_(p.real("gamma0")),
        sm1_(p.real("s") - 1.0) {}

  bool raw_state(double rho, double e, double& p, double& c2) const {
    const double mu = rho / rho0_ - 1.0;
    const double d = 1.0 - sm1_ * mu;
    if (!(d > 0.0)) return false;
    const double f = mu + (1.0 - 0.5 * gamma0_) * mu * mu;  // p_H (1 - Gamma mu/2) / k
    const double df = 1.0 + (2.0 - gamma0_) * mu;
    const double inv_d2 = 1.0 / (d * d);
    const double g_rho = gamma0_ * rho0_;  // (dp/de)_rho
    p = k_ * f * inv_d2 + g_rho * e;
    const double dp_dmu = k_ * inv_d2 * (df + 2.0 * sm1_ * f / d);
    c2 = eos_support::sound_speed_squared(dp_dmu / rho0_, g_rho, p, rho);
    return true;
  }

  [[noreturn]] void reject(double rho, double) const {
    std::ostringstream m;
    m.precision(10);
    m << "eos 'shock': density " << rho
      << " kg/m^3 reaches the Hugoniot limit rho0 s/(s-1) = " << rho0_ * (sm1_ + 1.0) / sm1_
      << " kg/m^3, where the shock pressure diverges";
    throw RunError(m.str());
  }

 private:
  double k_;       // rho0 c0^2 [Pa]
  double gamma0_;  // Grueneisen gamma at rho0
  double sm1_;     // s - 1
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::ShockEos, "shock",
                 "Mie-Grueneisen EOS with the shock Hugoniot as reference curve; temperature above "
                 "the isentrope through (rho0, e = 0)")
