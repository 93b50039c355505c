// Summation density (Monaghan 1992; Liu & Liu 2003 eq. 4.26):
//   rho_i = m_i W(0, h_i) + sum_j m_j W_ij.
#include "armando/density.hpp"

namespace armando {
namespace {

class SummationDensity final : public DensityScheme {
 public:
  static std::vector<ParamSpec> parameters() { return {}; }
  SummationDensity(const Params&, const ModelContext&) {}

  bool is_summation() const override { return true; }

  double summation(std::size_t i, const NeighbourBlock& b, const StepContext& ctx) const override {
    const double* m = ctx.ps.m.data();
    double g = 0.0;
    double rho = m[i] * ctx.kernel.eval(0.0, ctx.ps.h[i], g);
    for (std::size_t k = 0; k < b.n; ++k) rho += m[b.j[k]] * b.w[k];
    return rho;
  }
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::SummationDensity, "summation",
                 "rho_i = sum_j m_j W_ij with the self term (DENS_METHOD 1)")
