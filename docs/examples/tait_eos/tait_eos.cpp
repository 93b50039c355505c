// Tait equation of state for weakly compressible liquids (Monaghan 1994; Batchelor 1967):
//   p = B [(rho/rho0)^gamma - 1],  B = rho0 c0^2 / gamma,
// independent of the specific energy. Sound speed from the derivative:
//   c^2 = dp/drho = c0^2 (rho/rho0)^(gamma-1).
// This file is the whole plugin: the model, its declared parameters, its registration and
// the library's entry point. armando has a built-in `tait` (plugins/eos/tait.cpp); this
// example registers its own under another name, `tait_example`, since two models with one
// name are an error.
#include <algorithm>
#include <cmath>

#include "armando/eos.hpp"

namespace tait {

class TaitEos final : public armando::Eos {
 public:
  static std::vector<armando::ParamSpec> parameters() {
    using armando::ParamSpec;
    return {ParamSpec::real("rho0", "kg/m^3", "reference density").positive(),
            ParamSpec::real("c0", "m/s", "sound speed at rho0").positive(),
            ParamSpec::real("gamma", "", "Tait exponent (7 for water)").def(7.0).positive(),
            ParamSpec::real("min_pressure", "Pa", "tensile limit").def(-1e300),
            ParamSpec::real("viscosity", "Pa s", "dynamic viscosity").def(0.0).at_least(0.0)};
  }

  TaitEos(const armando::Params& p, const armando::ModelContext&)
      : rho0_(p.real("rho0")),
        c0_(p.real("c0")),
        gamma_(p.real("gamma")),
        pmin_(p.real("min_pressure")),
        mu_(p.real("viscosity")) {}

  void compute(std::span<const armando::Index> idx, const double* rho, const double* e, double* p,
               double* c) const override {
    (void)e;
    const double B = rho0_ * c0_ * c0_ / gamma_;
    for (const armando::Index i : idx) {
      const double eta = rho[i] / rho0_;
      p[i] = std::max(pmin_, B * (std::pow(eta, gamma_) - 1.0));
      c[i] = c0_ * std::sqrt(std::pow(eta, gamma_ - 1.0));
    }
  }
  double reference_density() const override { return rho0_; }
  double min_pressure() const override { return pmin_; }
  double viscosity() const override { return mu_; }

 private:
  double rho0_, c0_, gamma_, pmin_, mu_;
};

}  // namespace tait

ARMANDO_REGISTER(tait::TaitEos, "tait_example",
                 "Tait EOS p = B((rho/rho0)^gamma - 1) (out-of-tree example plugin)")
ARMANDO_PLUGIN_LIBRARY()
