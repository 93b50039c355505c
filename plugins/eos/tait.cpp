// Tait equation of state for weakly compressible liquids (Cole 1948; Batchelor 1967, as
// Monaghan 1994 uses it for free-surface SPH):
//   p = B [(rho/rho0)^gamma - 1] + background_pressure,   B = rho0 c0^2 / gamma,
// independent of the specific energy, so c^2 = dp/drho = c0^2 (rho/rho0)^(gamma - 1).
// c0 is a numerical choice in weakly compressible SPH: about ten times the fastest flow
// speed keeps density variations near 1 %. p does not depend on e, so the reference
// isentrope (the temperature's e_ref) is the compression work of p alone.
#include <cmath>

#include "pointwise_eos.hpp"

namespace armando {
namespace {

class TaitEos final : public eos_support::PointwiseEos<TaitEos> {
 public:
  static constexpr const char* config_name = "tait";

  static std::vector<ParamSpec> parameters() {
    return {
        eos_support::rho0_spec(),
        ParamSpec::real("c0", "m/s", "sound speed at rho0").positive(),
        ParamSpec::real("gamma", "", "Tait exponent (7 for water)").def(7.0).positive(),
        ParamSpec::real("background_pressure", "Pa", "added to p (keeps p > 0 if set)").def(0.0),
        eos_support::min_pressure_spec(),
        eos_support::viscosity_spec()};
  }

  TaitEos(const Params& p, const ModelContext&)
      : PointwiseEos(p),
        c0sq_(p.real("c0") * p.real("c0")),
        gamma_(p.real("gamma")),
        b_(rho0_ * c0sq_ / gamma_),
        p_back_(p.real("background_pressure")) {}

  bool raw_state(double rho, double, double& p, double& c2) const {
    const double eta = rho / rho0_;
    const double eta_gm1 = std::pow(eta, gamma_ - 1.0);
    p = b_ * (eta_gm1 * eta - 1.0) + p_back_;
    c2 = c0sq_ * eta_gm1;
    return true;
  }
  [[noreturn]] void reject(double, double) const { throw RunError("tait: invalid state"); }

 private:
  double c0sq_;    // c0^2 [m^2/s^2]
  double gamma_;   // exponent
  double b_;       // rho0 c0^2 / gamma [Pa]
  double p_back_;  // [Pa]
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::TaitEos, "tait",
                 "Tait EOS for liquids p = B((rho/rho0)^gamma - 1), B = rho0 c0^2/gamma")
