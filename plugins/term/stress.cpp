// Momentum and energy equations with the full stress sigma = -p I + S (S the deviatoric
// stress of materials with a strength model, strength.hpp; zero for fluids), and the Jaumann
// rate of S (Libersky & Petschek 1991; Gray, Monaghan & Swift 2001):
//   a_i^a    =  sum_j m_j T_ij^ab  d_b W_ij
//   de_i/dt  = -1/2 sum_j m_j T_ij^ab (v_i - v_j)^a  d_b W_ij
// with T_ij = sigma_i/rho_i^2 + sigma_j/rho_j^2 (form: squares) or (sigma_i + sigma_j)/
// (rho_i rho_j) (form: product) -- the `pressure` term's two forms, which this term replaces
// (for sigma = -p I it is that term). T_ij is symmetric in i, j and grad_i W_ij antisymmetric:
// momentum and total energy are conserved pair by pair.
//
// Stress rate. The prepass gives every particle its velocity gradient
//   L_i^ab = d v^a / d x^b = sum_j V_j (v_j - v_i)^a d_b W_ij       (velocity_gradient: plain)
// or the same with grad W corrected by Bonet & Lok (1999) (bonet_lok: L = G L_c^T, exact
// for a linear velocity field on any particle arrangement, free surfaces included). With
// eps = (L + L^T)/2 and Omega = (L - L^T)/2 (Omega x = the spin's rotation velocity),
//   dS/dt = 2 G (eps - tr(eps)/3 I) + Omega S - S Omega,
// the 3x3 tensors with the entries beyond `dim` zero (plane strain in 2D, uniaxial strain in
// 1D: S_zz, S_yy follow from -tr(eps)/3). The rate goes to Rates::fields; the integrators
// advance S, the material's strength model returns it to its yield surface after the step.
// Rates::strain_rate gets sqrt(2/3 eps':eps') for rate-dependent strength.
//
// Artificial stress (Monaghan 2000; Gray, Monaghan & Swift 2001), against the tensile
// instability: in the principal frame of sigma_i, R'^aa = -eps_as sigma'^aa/rho_i^2 where
// sigma'^aa > 0 (tension), else 0; rotated back to R_i, it adds f_ij^n (R_i + R_j) to T_ij,
// f_ij = W(r_ij)/W(dp), dp the particle spacing (m/rho)^(1/dim) (W(dp) of the pair: the mean
// of W(dp_i, h_i) and W(dp_j, h_j), symmetric in i, j). It enters the
// energy equation with T_ij (total energy stays conserved).
//
// correction: bonet_lok replaces grad_i W_ij by (L_i + L_j)/2 grad_i W_ij in the momentum and
// energy sums (L the Bonet & Lok 1999 correction, kernel_correction.hpp; the pair mean keeps
// the pair gradient antisymmetric, so momentum and total energy stay conserved pair by pair,
// angular momentum no longer exactly): the stress divergence is consistent at a free surface,
// where the plain sums see part of the kernel and make a thin body soft (a free rod 6
// particles wide carries its pulse 16 % below sqrt(E/rho), tests/validation/free_rod_test.cpp;
// with velocity_gradient: bonet_lok as well, -1.4 %). The corrected operators damp particle
// modes less: that test needs artificial viscosity alpha 1, beta 2 to stay stable.
//
// Damage D (strength.hpp; tensile failure) scales S and a negative pressure by 1 - D.
//
// Time step: the longitudinal wave c_L^2 = c^2 + 4 G/(3 rho) is faster than the bulk sound
// speed the CFL rule reads, so the term limits dt to courant h/(c_L + |v|).
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "armando/error.hpp"
#include "armando/kernel_correction.hpp"
#include "armando/pair_sum.hpp"
#include "armando/parallel_errors.hpp"
#include "armando/strength.hpp"
#include "armando/symmetric_eigen.hpp"
#include "armando/term.hpp"
#include "solid_stress.hpp"

namespace armando {
namespace {

using solid::sym_a;
using solid::sym_b;

class StressTerm final : public Term {
 public:
  static std::vector<ParamSpec> parameters() {
    return {
        ParamSpec::choice("form", {"squares", "product"},
                          "symmetrisation: squares sigma_i/rho_i^2 + sigma_j/rho_j^2 (PA_SPH 1), "
                          "product (sigma_i + sigma_j)/(rho_i rho_j) (PA_SPH 0)")
            .def("squares"),
        ParamSpec::choice("velocity_gradient", {"plain", "bonet_lok"},
                          "velocity gradient of the stress rate: plain SPH sum, or corrected "
                          "by Bonet & Lok 1999 (exact for linear fields, free surfaces too)")
            .def("plain"),
        ParamSpec::choice("correction", {"none", "bonet_lok"},
                          "kernel gradient correction of the momentum and energy sums: none, or "
                          "Bonet & Lok 1999 as the pair mean (L_i + L_j)/2 (consistent at free "
                          "surfaces; momentum and energy still conserved)")
            .def("none"),
        ParamSpec::real("artificial_stress", "",
                        "artificial stress factor eps (Gray, Monaghan & Swift 2001 use 0.3); "
                        "0 = off")
            .def(0.0)
            .at_least(0.0),
        ParamSpec::real("artificial_stress_exponent", "", "exponent n of f_ij = W(r)/W(dp)")
            .def(4.0)
            .positive(),
        ParamSpec::real("courant", "",
                        "Courant number of the elastic-wave limit dt <= C h/(c_L + |v|)")
            .def(0.3)
            .positive(),
    };
  }
  StressTerm(const Params& p, const ModelContext& ctx)
      : squares_(p.string("form") == "squares"),
        corrected_(p.string("velocity_gradient") == "bonet_lok"),
        force_corrected_(p.string("correction") == "bonet_lok"),
        eps_as_(p.real("artificial_stress")),
        n_as_(p.real("artificial_stress_exponent")),
        courant_(p.real("courant")),
        dim_(ctx.dim) {}

  bool evolves_stress() const override { return true; }
  bool adds_pressure_force() const override { return true; }  // sigma = -p I + S
  bool needs_prepass() const override { return solids_ || force_corrected_; }

  void begin(const StepContext& ctx) override {
    const ParticleSet& ps = ctx.ps;
    const std::size_t n = ps.size();
    solids_ = ctx.strength != nullptr;
    g_ = solid::shear_moduli(ctx.strength, ctx.eos.size());
    const solid::StressFields fields = solids_ ? solid::StressFields(ps) : solid::StressFields();
    factor_.resize(6 * n);
    inv_rho_.resize(n);
    const bool as = eps_as_ > 0;
    art_.assign(as ? 6 * n : 0, 0.0);
    w_ref_.assign(as ? n : 0, 0.0);
    if (solids_) grad_.assign(9 * n, 0.0);
    corr_.assign(force_corrected_ ? 9 * n : 0, 0.0);
    ParallelErrors errors;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      errors.capture(i, [&] {
        double sig[6];
        solid::cauchy_stress(fields, ps.p[i], i, sig);
        const double rho = ps.rho[i];
        const double f = squares_ ? 1.0 / (rho * rho) : 1.0;
        for (int k = 0; k < 6; ++k) factor_[6 * i + static_cast<std::size_t>(k)] = f * sig[k];
        inv_rho_[i] = 1.0 / rho;
        if (as) artificial(ctx, i, sig);
      });
    errors.rethrow();
  }

  void prepass(std::size_t i, const NeighbourBlock& block, const StepContext& ctx) override {
    const ParticleSet& ps = ctx.ps;
    const bool real = i < ps.n_real;  // only real particles get a stress rate
    const bool need_l = force_corrected_ || (corrected_ && real);
    const GradientCorrection lc =
        need_l ? bonet_lok_correction(ps, i, block, dim_) : GradientCorrection{};
    if (force_corrected_)
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) corr_[9 * i + static_cast<std::size_t>(3 * a + c)] = lc.L[a][c];
    if (!solids_ || !real) return;
    const double *m = ps.m.data(), *rho = ps.rho.data();
    const BlockView b(block);
    // G^ac = sum_j V_j (v_j - v_i)^a g^c = - sum_j V_j dv^a g^c.
    const auto s = pair_sums<9>(b.n, [&](std::size_t k, double(&t)[9]) {
      const double vol = -m[b.j[k]] / rho[b.j[k]];
      const double dv[3] = {vol * b.dvx[k], vol * b.dvy[k], vol * b.dvz[k]};
      const double g[3] = {b.gx[k], b.gy[k], b.gz[k]};
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) t[3 * a + c] = dv[a] * g[c];
    });
    double* L = &grad_[9 * i];
    if (corrected_) {
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) {
          double sum = 0.0;
          for (int d = 0; d < 3; ++d) sum += s[static_cast<std::size_t>(3 * a + d)] * lc.L[c][d];
          L[3 * a + c] = sum;
        }
    } else {
      for (std::size_t q = 0; q < 9; ++q) L[q] = s[q];
    }
  }

  // The momentum sums read the neighbours' correction; the velocity gradient is i's own.
  bool prepass_results(std::vector<PrepassArray>& out) override {
    if (force_corrected_) out.push_back({corr_, 9});
    return true;
  }

  void accumulate(std::size_t i, const NeighbourBlock& block, const StepContext& ctx,
                  ParticleRates& r) const override {
    const bool as = eps_as_ > 0;
    if (force_corrected_)
      dispatch<true>(as, i, block, ctx, r);
    else
      dispatch<false>(as, i, block, ctx, r);
  }

  // The Jaumann rate of S of every real particle of a solid.
  void apply(const StepContext& ctx, Rates& rates) const override {
    if (!solids_) return;
    const ParticleSet& ps = ctx.ps;
    const std::size_t n = ps.n_real;
    const solid::StressRates out(ps, rates);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const double G = g_[static_cast<std::size_t>(ps.material[i])];
      if (G != 0.0) out.set(i, &grad_[9 * i], G);
    }
  }

  double max_dt(const StepContext& ctx, const Rates&) const override {
    if (!solids_) return std::numeric_limits<double>::infinity();
    return solid::elastic_wave_dt(ctx.ps, g_, courant_);
  }

 private:
  // R_i from the principal stresses of sigma_i (tension only), and W(dp_i).
  void artificial(const StepContext& ctx, std::size_t i, const double (&sig)[6]) {
    const ParticleSet& ps = ctx.ps;
    double a[3][3], lambda[3], q[3][3];
    for (int k = 0; k < 6; ++k) a[sym_a[k]][sym_b[k]] = a[sym_b[k]][sym_a[k]] = sig[k];
    symmetric_eigen(a, lambda, q);
    const double rho2 = ps.rho[i] * ps.rho[i];
    double rp[3];
    for (int k = 0; k < 3; ++k) rp[k] = lambda[k] > 0 ? -eps_as_ * lambda[k] / rho2 : 0.0;
    for (int k = 0; k < 6; ++k) {
      const int x = sym_a[k], y = sym_b[k];
      double sum = 0.0;
      for (int c = 0; c < 3; ++c) sum += q[x][c] * rp[c] * q[y][c];
      art_[6 * i + static_cast<std::size_t>(k)] = sum;
    }
    const double dp = std::pow(ps.m[i] / ps.rho[i], 1.0 / dim_);
    double gf = 0.0;
    w_ref_[i] = ctx.kernel.eval(dp, ps.h[i], gf);
  }

  template <bool Corrected>
  void dispatch(bool as, std::size_t i, const NeighbourBlock& block, const StepContext& ctx,
                ParticleRates& r) const {
    if (as) {
      if (squares_)
        run<true, true, Corrected>(i, block, ctx, r);
      else
        run<false, true, Corrected>(i, block, ctx, r);
    } else if (squares_) {
      run<true, false, Corrected>(i, block, ctx, r);
    } else {
      run<false, false, Corrected>(i, block, ctx, r);
    }
  }

  template <bool Squares, bool Artificial, bool Corrected>
  void run(std::size_t i, const NeighbourBlock& block, const StepContext& ctx,
           ParticleRates& r) const {
    const FieldView f(ctx.ps);
    const BlockView b(block);
    const double* fac = factor_.data();
    const double* fi = &fac[6 * i];
    const double qi = inv_rho_[i];
    const double* wref = w_ref_.data();
    const double* ri = Artificial ? &art_[6 * i] : nullptr;
    const double* Li = Corrected ? &corr_[9 * i] : nullptr;
    const auto s = pair_sums<4>(b.n, [&](std::size_t k, double(&t)[4]) {
      const Index j = b.j[k];
      const double* fj = &fac[6 * static_cast<std::size_t>(j)];
      const double scale = Squares ? f.m[j] : f.m[j] * qi * inv_rho_[j];
      double T[6];
      for (int c = 0; c < 6; ++c) T[c] = scale * (fi[c] + fj[c]);
      if constexpr (Artificial) {
        const double* rj = &art_[6 * static_cast<std::size_t>(j)];
        // W(dp) of the pair: the mean of both particles', so that f_ij = f_ji.
        const double fr = std::pow(2.0 * b.w[k] / (wref[i] + wref[j]), n_as_) * f.m[j];
        for (int c = 0; c < 6; ++c) T[c] += fr * (ri[c] + rj[c]);
      }
      double gx = b.gx[k], gy = b.gy[k], gz = b.gz[k];
      if constexpr (Corrected) {
        // (L_i + L_j)/2: the pair gradient stays antisymmetric (momentum and energy kept).
        const double* Lj = &corr_[9 * static_cast<std::size_t>(j)];
        double L[9];
        for (int c = 0; c < 9; ++c) L[c] = 0.5 * (Li[c] + Lj[c]);
        const double x = L[0] * gx + L[1] * gy + L[2] * gz;
        const double y = L[3] * gx + L[4] * gy + L[5] * gz;
        gz = L[6] * gx + L[7] * gy + L[8] * gz;
        gx = x, gy = y;
      }
      const double ax = T[0] * gx + T[3] * gy + T[4] * gz;
      const double ay = T[3] * gx + T[1] * gy + T[5] * gz;
      const double az = T[4] * gx + T[5] * gy + T[2] * gz;
      t[0] = ax, t[1] = ay, t[2] = az;
      t[3] = b.dvx[k] * ax + b.dvy[k] * ay + b.dvz[k] * az;
    });
    for (int d = 0; d < 3; ++d) r.a[d] += s[static_cast<std::size_t>(d)];
    r.dedt -= 0.5 * s[3];
  }

  // sigma/rho^2 (squares) or sigma (product), xx yy zz xy xz yz, every particle.
  std::vector<double> factor_;
  std::vector<double> inv_rho_;
  std::vector<double> art_;    // R_i (already / rho_i^2), xx yy zz xy xz yz
  std::vector<double> w_ref_;  // W(dp_i, h_i)
  std::vector<double> grad_;   // L_i = dv^a/dx^b, row-major, real particles
  std::vector<double> corr_;   // L_i of the momentum sums (correction: bonet_lok), row-major
  std::vector<double> g_;      // shear modulus by material (0: fluid)
  bool squares_, corrected_, force_corrected_;
  double eps_as_, n_as_, courant_;
  int dim_;
  bool solids_ = true;  // set by begin(): some material has strength
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::StressTerm, "stress",
                 "full stress -p I + S in momentum and energy (replaces pressure), Jaumann "
                 "rate of S, optional artificial stress")
