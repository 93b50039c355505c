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

  double rate(std::size_t i, const NeighbourBlock& block, const StepContext& ctx) const override {
    const FieldView f(ctx.ps);
    const BlockView b(block);
    (void)i;  // v_i - v_j is in the block
    return pair_sums<1>(b.n, [&](std::size_t k, double(&t)[1]) {
      t[0] = f.m[b.j[k]] * (b.dvx[k] * b.gx[k] + b.dvy[k] * b.gy[k] + b.dvz[k] * b.gz[k]);
    })[0];
  }
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::ContinuityDensity, "continuity",
                 "d rho_i/dt = sum_j m_j v_ij . grad_i W_ij (DENS_METHOD 0)")
