// Pressure gradient in the momentum and energy equations (Liu & Liu 2003 eqs. 4.42-4.43,
// 4.60; the 2008 report's PA_SPH):
//   a_i     = - sum_j m_j F_ij grad_i W_ij
//   de_i/dt = 1/2 sum_j m_j F_ij (v_i - v_j) . grad_i W_ij
// with F_ij = p_i/rho_i^2 + p_j/rho_j^2   (form: squares, PA_SPH 1)
//   or F_ij = (p_i + p_j)/(rho_i rho_j)  (form: product, PA_SPH 0).
// F_ij is symmetric and grad_i W_ij antisymmetric, so momentum, angular momentum and total
// energy (kinetic + internal) are conserved pair by pair.
#include <string>

#include "armando/term.hpp"

namespace armando {
namespace {

class PressureTerm final : public Term {
 public:
  static std::vector<ParamSpec> parameters() {
    return {ParamSpec::choice("form", {"squares", "product"},
                              "symmetrisation: squares p_i/rho_i^2 + p_j/rho_j^2 (PA_SPH 1), "
                              "product (p_i + p_j)/(rho_i rho_j) (PA_SPH 0)")
                .def("squares")};
  }
  PressureTerm(const Params& p, const ModelContext&) : squares_(p.string("form") == "squares") {}

  void accumulate(std::size_t i, const NeighbourBlock& b, const StepContext& ctx,
                  ParticleRates& r) const override {
    if (squares_)
      run<true>(i, b, ctx, r);
    else
      run<false>(i, b, ctx, r);
  }

 private:
  template <bool Squares>
  static void run(std::size_t i, const NeighbourBlock& b, const StepContext& ctx,
                  ParticleRates& r) {
    const ParticleSet& ps = ctx.ps;
    const auto& v = ps.v;
    const double* m = ps.m.data();
    const double* p = ps.p.data();
    const double* rho = ps.rho.data();
    const double pi = p[i], rhoi = rho[i], pi_rho2 = pi / (rhoi * rhoi);
    const double vxi = v[0][i], vyi = v[1][i], vzi = v[2][i];
    double ax = 0.0, ay = 0.0, az = 0.0, de = 0.0;
    for (std::size_t k = 0; k < b.n; ++k) {
      const Index j = b.j[k];
      const double f = Squares ? pi_rho2 + p[j] / (rho[j] * rho[j]) : (pi + p[j]) / (rhoi * rho[j]);
      const double mf = m[j] * f;
      ax -= mf * b.gx[k];
      ay -= mf * b.gy[k];
      az -= mf * b.gz[k];
      de +=
          mf * ((vxi - v[0][j]) * b.gx[k] + (vyi - v[1][j]) * b.gy[k] + (vzi - v[2][j]) * b.gz[k]);
    }
    r.a[0] += ax;
    r.a[1] += ay;
    r.a[2] += az;
    r.dedt += 0.5 * de;
  }

  bool squares_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::PressureTerm, "pressure",
                 "pressure gradient force and p dV work, squares or product symmetrisation")
