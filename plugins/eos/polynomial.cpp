// Mie-Grueneisen polynomial EOS (the Autodyn "polynomial" form), mu = rho/rho0 - 1:
//   mu >= 0: p = a1 mu + a2 mu^2 + a3 mu^3 + (b0 + b1 mu) rho0 e
//   mu <  0: p = t1 mu + t2 mu^2 + b0 rho0 e
// t1 = 0, the default, means t1 = a1 (Autodyn's convention: left out, the tension branch has
// the compression bulk modulus, so the slope does not jump at mu = 0; a zero default rather
// than "none" keeps `check --print` output re-readable); t2 defaults to 0. With only a1 = rho0 c0^2
// this is the linear weakly-compressible EOS of the dam break. p is continuous at mu = 0 for any
// coefficients; its slope is continuous when t1 = a1 and b1 e = 0.
// Temperature: T = t0 + (e - e_s(rho))/c_v with e_s the isentrope through (rho0, e = 0)
// (PointwiseEos::reference_energy), so reversible compression is not counted as heating.
#include <cmath>

#include "pointwise_eos.hpp"

namespace armando {
namespace {

class PolynomialEos final : public eos_support::PointwiseEos<PolynomialEos> {
 public:
  static constexpr const char* config_name = "polynomial";

  static std::vector<ParamSpec> parameters() {
    return {eos_support::rho0_spec(),
            ParamSpec::real("a1", "Pa", "linear coefficient (bulk modulus) in compression"),
            ParamSpec::real("a2", "Pa", "quadratic coefficient in compression").def(0.0),
            ParamSpec::real("a3", "Pa", "cubic coefficient in compression").def(0.0),
            ParamSpec::real("b0", "", "energy coefficient (Grueneisen gamma at rho0)").def(0.0),
            ParamSpec::real("b1", "", "energy coefficient, linear in mu (compression)").def(0.0),
            ParamSpec::real("t1", "Pa", "linear coefficient in tension; 0 means a1").def(0.0),
            ParamSpec::real("t2", "Pa", "quadratic coefficient in tension").def(0.0),
            eos_support::min_pressure_spec(),
            eos_support::viscosity_spec()};
  }

  PolynomialEos(const Params& p, const ModelContext&)
      : PointwiseEos(p),
        a1_(p.real("a1")),
        a2_(p.real("a2")),
        a3_(p.real("a3")),
        b0_(p.real("b0")),
        b1_(p.real("b1")),
        t1_(p.real("t1") != 0.0 ? p.real("t1") : p.real("a1")),
        t2_(p.real("t2")) {}

  bool raw_state(double rho, double e, double& p, double& c2) const {
    const double mu = rho / rho0_ - 1.0;
    double dp_dmu, dp_de;
    if (mu >= 0.0) {
      p = mu * (a1_ + mu * (a2_ + mu * a3_)) + (b0_ + b1_ * mu) * rho0_ * e;
      dp_dmu = a1_ + mu * (2.0 * a2_ + 3.0 * mu * a3_) + b1_ * rho0_ * e;
      dp_de = (b0_ + b1_ * mu) * rho0_;
    } else {
      p = mu * (t1_ + mu * t2_) + b0_ * rho0_ * e;
      dp_dmu = t1_ + 2.0 * mu * t2_;
      dp_de = b0_ * rho0_;
    }
    c2 = eos_support::sound_speed_squared(dp_dmu / rho0_, dp_de, p, rho);
    return true;
  }
  [[noreturn]] void reject(double, double) const { throw RunError("polynomial: invalid state"); }

 private:
  double a1_, a2_, a3_, b0_, b1_, t1_, t2_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::PolynomialEos, "polynomial",
                 "Mie-Grueneisen polynomial EOS (separate compression and tension branches); "
                 "temperature above the isentrope through (rho0, e = 0)")
