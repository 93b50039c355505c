// XSPH velocity correction (Monaghan 1989; Liu & Liu 2003 eq. 4.89):
//   xsph_i = epsilon sum_j (m_j / rho_ij) (v_j - v_i) W_ij,   rho_ij = (rho_i + rho_j)/2.
// The integrator moves particles with v + xsph; v itself is unchanged. The pair sum is
// antisymmetric, so sum_i m_i xsph_i = 0 (the correction moves no net mass).
#include "armando/pair_sum.hpp"
#include "armando/term.hpp"

namespace armando {
namespace {

class XsphTerm final : public Term {
 public:
  bool drifts_particles() const override { return true; }
  static std::vector<ParamSpec> parameters() {
    return {ParamSpec::real("epsilon", "",
                            "weight of the neighbour-averaged velocity. Default 0.5: Monaghan's "
                            "value (1989, 1994 free-surface flows); the Liu & Liu book code and "
                            "legacy AVG_VEL cases use 0.3: set it to reproduce them")
                .def(0.5)
                .range(0.0, 1.0)};
  }
  XsphTerm(const Params& p, const ModelContext&) : epsilon_(p.real("epsilon")) {}

  void accumulate(std::size_t i, const NeighbourBlock& b, const StepContext& ctx,
                  ParticleRates& r) const override {
    const ParticleSet& ps = ctx.ps;
    const auto& v = ps.v;
    const double* m = ps.m.data();
    const double* rho = ps.rho.data();
    const double vxi = v[0][i], vyi = v[1][i], vzi = v[2][i], rhoi = rho[i];
    double sx = 0.0, sy = 0.0, sz = 0.0;
    for (std::size_t k = 0; k < b.n; ++k) {
      const Index j = b.j[k];
      const double f = 2.0 * m[j] * b.w[k] / (rhoi + rho[j]);
      sx += f * (v[0][j] - vxi);
      sy += f * (v[1][j] - vyi);
      sz += f * (v[2][j] - vzi);
    }
    r.xsph[0] += epsilon_ * sx;
    r.xsph[1] += epsilon_ * sy;
    r.xsph[2] += epsilon_ * sz;
  }

  // Each pair once: xsph_i = -sum_j m_j s_ij v_ij with s_ij = 2 epsilon W_ij / (rho_i + rho_j),
  // symmetric: the drift part of a pair form.
  bool symmetric_pair() const override { return true; }
  unsigned pair_parts() const override { return kPairDrift; }
  void pair_drift(std::size_t i, const NeighbourBlock& block, const StepContext& ctx,
                  double* s) const override {
    const double* rho = ctx.ps.rho.data();
    const BlockView b(block);
    const double rhoi = rho[i], two_eps = 2.0 * epsilon_;
    add_pair_values(b.n, s, [&](std::size_t k) { return two_eps * b.w[k] / (rhoi + rho[b.j[k]]); });
  }

 private:
  double epsilon_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::XsphTerm, "xsph",
                 "Monaghan's XSPH: particles move with the neighbour-averaged velocity (AVG_VEL); "
                 "default epsilon 0.5, the book code's 0.3 for legacy cases")
