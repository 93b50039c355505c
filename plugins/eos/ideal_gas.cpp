// Ideal gas: p = (gamma - 1) rho e + pressure_shift.
//
// The shift is added, as in the original ARMANDO code and Autodyn's ideal gas, so that the
// pressure-shift value of a legacy MAT line (materials 1-10, third parameter) means the same
// here.
// Sound speed from the thermodynamic derivative of this p, shift included:
//   c^2 = (gamma-1) e + p (gamma-1)/rho = gamma (gamma-1) e + (gamma-1) shift / rho.
// The shift enters because the energy equation does work with this same p (de = p/rho^2 drho
// along the model's isentrope); with no shift it is the physical gamma (gamma-1) e (not the
// (gamma-1) e of the book code). c^2 < 0 (e < 0 or a large shift) gives c = 0.
// Temperature: T = e/c_v (e is the absolute thermal energy; the material's t0 is not used).
#include "pointwise_eos.hpp"

namespace armando {
namespace {

class IdealGasEos final : public eos_support::PointwiseEos<IdealGasEos> {
 public:
  static constexpr const char* config_name = "ideal_gas";

  static std::vector<ParamSpec> parameters() {
    ParamSpec gamma = ParamSpec::real("gamma", "", "ratio of specific heats cp/cv").def(1.4);
    gamma.min = 1.0;
    gamma.min_exclusive = true;
    return {std::move(gamma),
            ParamSpec::real("rho0", "kg/m^3", "reference density (used for particle setup)")
                .def(1.0)
                .positive(),
            ParamSpec::real("pressure_shift", "Pa",
                            "added: p = (gamma-1) rho e + pressure_shift (the original code's "
                            "and Autodyn's sign)")
                .def(0.0),
            eos_support::min_pressure_spec(), eos_support::viscosity_spec()};
  }

  IdealGasEos(const Params& p, const ModelContext&)
      : PointwiseEos(p), gm1_(p.real("gamma") - 1.0), shift_(p.real("pressure_shift")) {}

  bool raw_state(double rho, double e, double& p, double& c2) const {
    p = gm1_ * rho * e + shift_;
    c2 = eos_support::sound_speed_squared(gm1_ * e, gm1_ * rho, p, rho);
    return true;
  }
  [[noreturn]] void reject(double, double) const { throw RunError("ideal_gas: invalid state"); }

  // e is the absolute thermal energy c_v T: the reference state is e = c_v t0 at every
  // density, so T = e/c_v (adiabatic compression of a gas heats it, and shows).
  void reference_energy(std::span<const Index> idx, const double*, double cv_t0,
                        double* e_ref) const override {
    for (const Index i : idx) e_ref[i] = cv_t0;
  }

 private:
  double gm1_;    // gamma - 1
  double shift_;  // [Pa]
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::IdealGasEos, "ideal_gas",
                 "ideal gas p = (gamma-1) rho e + pressure_shift; temperature e/c_v")
