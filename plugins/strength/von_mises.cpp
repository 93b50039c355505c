// Elastic-perfectly plastic von Mises solid: Hooke's law below the yield stress Y0, radial
// return onto sigma_eq = Y0 above it (von_mises_return.hpp).
#include "armando/strength.hpp"
#include "tensile_failure.hpp"
#include "von_mises_return.hpp"

namespace armando {
namespace {

class VonMisesStrength final : public Strength {
 public:
  static std::vector<ParamSpec> parameters() {
    std::vector<ParamSpec> s = {
        ParamSpec::real("shear_modulus", "Pa", "shear modulus G").positive(),
        ParamSpec::real("yield_stress", "Pa", "yield stress Y0 (uniaxial)").positive()};
    strength::TensileFailure::declare(s);
    return s;
  }
  VonMisesStrength(const Params& p, const ModelContext&)
      : g_(p.real("shear_modulus")), y0_(p.real("yield_stress")), failure_(p) {}
  double shear_modulus() const override { return g_; }

  void return_to_yield(std::span<const Index> idx, const StressArrays& a) const override {
    for (const Index i : idx) {
      const double s = strength::von_mises_stress(a, i);
      if (s > y0_) strength::scale_to_yield(a, i, s, y0_, (s - y0_) / (3.0 * g_));
      if (failure_.active()) failure_.apply(a, i);
    }
  }

 private:
  double g_, y0_;
  strength::TensileFailure failure_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::VonMisesStrength, "von_mises",
                 "elastic-perfectly plastic, von Mises yield stress Y0, radial return")
