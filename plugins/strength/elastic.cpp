// Linear elastic (Hooke) deviatoric response: dS/dt = 2 G eps' + rotation, no yield.
#include "armando/strength.hpp"
#include "tensile_failure.hpp"

namespace armando {
namespace {

class ElasticStrength final : public Strength {
 public:
  static std::vector<ParamSpec> parameters() {
    std::vector<ParamSpec> s = {
        ParamSpec::real("shear_modulus", "Pa", "shear modulus G").positive()};
    strength::TensileFailure::declare(s);
    return s;
  }
  ElasticStrength(const Params& p, const ModelContext&)
      : g_(p.real("shear_modulus")), failure_(p) {}
  double shear_modulus() const override { return g_; }

  void return_to_yield(std::span<const Index> idx, const StressArrays& a) const override {
    if (failure_.active())
      for (const Index i : idx) failure_.apply(a, i);
  }

 private:
  double g_;
  strength::TensileFailure failure_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::ElasticStrength, "elastic",
                 "linear elastic deviatoric stress (shear modulus G), no yield; tensile failure")
