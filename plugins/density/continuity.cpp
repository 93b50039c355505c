// Continuity density (Monaghan 1992; Liu & Liu 2003 eq. 4.31):
//   d rho_i/dt = sum_j m_j (v_i - v_j) . grad_i W_ij.
// Uses velocity differences, so a rigid translation gives exactly zero.
#include "armando/density.hpp"
#include "armando/pair_sum.hpp"

namespace armando {
namespace {

class ContinuityDensity final : public DensityScheme {
 public:
  static std::vector<ParamSpec> parameters() { return {}; }
  ContinuityDensity(const Params&, const ModelContext&) {}

  bool is_summation() const override { return false; }

  double rate(std::size_t, const NeighbourBlock& b, const StepContext& ctx) const override {
    return continuity_sum(ctx.ps, b);  // v_i - v_j is in the block
  }
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::ContinuityDensity, "continuity",
                 "d rho_i/dt = sum_j m_j v_ij . grad_i W_ij (DENS_METHOD 0)")
