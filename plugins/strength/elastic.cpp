// Linear elastic (Hooke) deviatoric response: dS/dt = 2 G eps' + rotation, no yield.
#include "armando/strength.hpp"

namespace armando {
namespace {

class ElasticStrength final : public Strength {
 public:
  static std::vector<ParamSpec> parameters() {
    return {ParamSpec::real("shear_modulus", "Pa", "shear modulus G").positive()};
  }
  ElasticStrength(const Params& p, const ModelContext&) : g_(p.real("shear_modulus")) {}
  double shear_modulus() const override { return g_; }

 private:
  double g_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::ElasticStrength, "elastic",
                 "linear elastic deviatoric stress (shear modulus G), no yield")
