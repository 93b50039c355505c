// Pressure gradient in the momentum and energy equations (Liu & Liu 2003 eqs. 4.42-4.43,
// 4.60; the 2008 report's PA_SPH):
//   a_i     = - sum_j m_j F_ij grad_i W_ij
//   de_i/dt = 1/2 sum_j m_j F_ij (v_i - v_j) . grad_i W_ij
// with F_ij = p_i/rho_i^2 + p_j/rho_j^2   (form: squares, PA_SPH 1)
//   or F_ij = (p_i + p_j)/(rho_i rho_j)  (form: product, PA_SPH 0).
// F_ij is symmetric and grad_i W_ij antisymmetric, so momentum, angular momentum and total
// energy (kinetic + internal) are conserved pair by pair.
// correction: bonet_lok replaces grad_i W_ij by L_i grad_i W_ij (armando/kernel_correction.hpp,
// Bonet & Lok 1999): gradients first-order consistent near free surfaces and on disordered
// particles, at the price of exact momentum and energy conservation. L_i is linear, so the
// force sums stay those of the plain form and L_i is applied once per particle.
#include <string>
#include <vector>

#include "armando/kernel_correction.hpp"
#include "armando/pair_sum.hpp"
#include "armando/term.hpp"

namespace armando {
namespace {

class PressureTerm final : public Term {
 public:
  static std::vector<ParamSpec> parameters() {
    return {ParamSpec::choice("form", {"squares", "product"},
                              "symmetrisation: squares p_i/rho_i^2 + p_j/rho_j^2 (PA_SPH 1), "
                              "product (p_i + p_j)/(rho_i rho_j) (PA_SPH 0)")
                .def("squares"),
            ParamSpec::choice("correction", {"none", "bonet_lok"},
                              "kernel gradient correction: none, or Bonet & Lok 1999 (first-order "
                              "consistent; momentum no longer conserved exactly)")
                .def("none")};
  }
  PressureTerm(const Params& p, const ModelContext& ctx)
      : squares_(p.string("form") == "squares"),
        corrected_(p.string("correction") == "bonet_lok"),
        dim_(ctx.dim) {}

  bool adds_pressure_force() const override { return true; }

  // F_ij = P_i + P_j with P = p/rho^2 (squares), or (p_i + p_j)/(rho_i rho_j) = Q_i Q_j
  // (p_i + p_j) with Q = 1/rho (product): per-particle factors, no division per pair.
  void begin(const StepContext& ctx) override {
    begin_size(ctx);
    const std::size_t n = ctx.ps.size(), chunk = 4096;
#pragma omp parallel for schedule(static)
    for (std::size_t lo = 0; lo < n; lo += chunk) begin_range(ctx, lo, std::min(n, lo + chunk));
  }
  bool splits_begin() const override { return true; }
  void begin_size(const StepContext& ctx) override { factor_.resize(ctx.ps.size()); }
  void begin_range(const StepContext& ctx, std::size_t lo, std::size_t hi) override {
    const double* p = ctx.ps.p.data();
    const double* rho = ctx.ps.rho.data();
    double* __restrict f = factor_.data();
    if (squares_)
      for (std::size_t i = lo; i < hi; ++i) f[i] = p[i] / (rho[i] * rho[i]);
    else
      for (std::size_t i = lo; i < hi; ++i) f[i] = 1.0 / rho[i];
  }

  // The plain form's sums are m_j F_ij grad W and m_j F_ij dv . grad W with F_ij symmetric:
  // the once-per-pair pass takes F_ij. The corrected form's L_i is per particle: gather.
  bool symmetric_pair() const override { return !corrected_; }
  void pair_factors(std::size_t i, const NeighbourBlock& block, const StepContext& ctx, double* q,
                    double*) const override {
    const double* fac = factor_.data();
    const double* p = ctx.ps.p.data();
    const Index* J = block.j.data();
    const double fi = fac[i], pi = p[i];
    const std::size_t n = block.n;
    double* __restrict qs = q;  // no alias checks in the way of vectorising
    if (squares_) {
      for (std::size_t k = 0; k < n; ++k) qs[k] += fi + fac[J[k]];
    } else {
      for (std::size_t k = 0; k < n; ++k) qs[k] += fi * fac[J[k]] * (pi + p[J[k]]);
    }
  }

  void accumulate(std::size_t i, const NeighbourBlock& b, const StepContext& ctx,
                  ParticleRates& r) const override {
    if (corrected_) {
      if (squares_)
        run<true, true>(i, b, ctx, r);
      else
        run<false, true>(i, b, ctx, r);
    } else if (squares_) {
      run<true, false>(i, b, ctx, r);
    } else {
      run<false, false>(i, b, ctx, r);
    }
  }

 private:
  // Plain: a = -S, S = sum m_j F_ij grad W, and the work sum m_j F_ij dv . grad W.
  // Corrected: a = -L S, and the work sum m_j F_ij dv . L grad W = sum_ab L_ab T_ab with
  // T_ab = sum m_j F_ij dv_a g_b (9 sums instead of 1).
  template <bool Squares, bool Corrected>
  void run(std::size_t i, const NeighbourBlock& block, const StepContext& ctx,
           ParticleRates& r) const {
    constexpr std::size_t S = Corrected ? 12 : 4;
    const FieldView f(ctx.ps);
    const BlockView b(block);
    const double* fac = factor_.data();
    const double fi = fac[i], pi = f.p[i];
    const auto s = pair_sums<S>(b.n, [&](std::size_t k, double(&t)[S]) {
      const Index j = b.j[k];
      const double fij = Squares ? fi + fac[j] : fi * fac[j] * (pi + f.p[j]);
      const double mf = f.m[j] * fij;
      const double g[3] = {mf * b.gx[k], mf * b.gy[k], mf * b.gz[k]};
      const double dv[3] = {b.dvx[k], b.dvy[k], b.dvz[k]};
      for (std::size_t a = 0; a < 3; ++a) t[a] = g[a];
      if constexpr (Corrected) {
        for (std::size_t a = 0; a < 3; ++a)
          for (std::size_t c = 0; c < 3; ++c) t[3 + 3 * a + c] = dv[a] * g[c];
      } else {
        t[3] = mf * (b.dvx[k] * b.gx[k] + b.dvy[k] * b.gy[k] + b.dvz[k] * b.gz[k]);
      }
    });
    double acc[3] = {s[0], s[1], s[2]}, work = s[3];
    if constexpr (Corrected) {
      const GradientCorrection L = bonet_lok_correction(ctx.ps, i, block, dim_);
      L.apply(acc[0], acc[1], acc[2]);
      work = 0.0;
      for (std::size_t a = 0; a < 3; ++a)
        for (std::size_t c = 0; c < 3; ++c) work += L.L[a][c] * s[3 + 3 * a + c];
    }
    for (int d = 0; d < 3; ++d) r.a[d] -= acc[d];
    r.dedt += 0.5 * work;
  }

  // p/rho^2 (squares) or 1/rho (product) of every particle, ghosts included (begin()).
  std::vector<double> factor_;
  bool squares_;
  bool corrected_;
  int dim_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::PressureTerm, "pressure",
                 "pressure gradient force and p dV work, squares or product symmetrisation")
