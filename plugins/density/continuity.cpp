// Continuity density (Monaghan 1992; Liu & Liu 2003 eq. 4.31):
//   d rho_i/dt = sum_j m_j (v_i - v_j) . grad_i W_ij.
// Uses velocity differences, so a rigid translation gives exactly zero.
#include "armando/density.hpp"

namespace armando {
namespace {

class ContinuityDensity final : public DensityScheme {
 public:
  static std::vector<ParamSpec> parameters() { return {}; }
  ContinuityDensity(const Params&, const ModelContext&) {}

  bool is_summation() const override { return false; }

  double rate(std::size_t i, const NeighbourBlock& b, const StepContext& ctx) const override {
    const auto& v = ctx.ps.v;
    const double* m = ctx.ps.m.data();
    const double vxi = v[0][i], vyi = v[1][i], vzi = v[2][i];
    double drho = 0.0;
    for (std::size_t k = 0; k < b.n; ++k) {
      const Index j = b.j[k];
      drho += m[j] *
              ((vxi - v[0][j]) * b.gx[k] + (vyi - v[1][j]) * b.gy[k] + (vzi - v[2][j]) * b.gz[k]);
    }
    return drho;
  }
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::ContinuityDensity, "continuity",
                 "d rho_i/dt = sum_j m_j v_ij . grad_i W_ij (DENS_METHOD 0)")
