// Johnson & Cook (1983) flow stress with von Mises radial return:
//   Y = (A + B eps_p^n) (1 + C ln(max(rate/rate0, 1))) (1 - T*^m),
//   T* = (T - T_ref)/(T_melt - T_ref) clamped to [0, 1]   (Y = 0 at and above T_melt),
// eps_p the equivalent plastic strain, rate the equivalent strain rate of the step, T the
// temperature from e and the material's specific heat (temperature.hpp). The return solves
// sigma_trial - 3 G d = Y(eps_p + d) for the plastic strain increment d (bracketed Newton),
// so hardening during the step is taken at the end of the step, not lagged.
#include <algorithm>
#include <cmath>

#include "armando/error.hpp"
#include "armando/strength.hpp"
#include "tensile_failure.hpp"
#include "von_mises_return.hpp"

namespace armando {
namespace {

class JohnsonCookStrength final : public Strength {
 public:
  static std::vector<ParamSpec> parameters() {
    std::vector<ParamSpec> s = {
        ParamSpec::real("shear_modulus", "Pa", "shear modulus G").positive(),
        ParamSpec::real("A", "Pa", "initial yield stress").positive(),
        ParamSpec::real("B", "Pa", "hardening modulus").at_least(0.0),
        ParamSpec::real("n", "", "hardening exponent").positive(),
        ParamSpec::real("C", "", "strain-rate coefficient").at_least(0.0),
        ParamSpec::real("m", "", "thermal-softening exponent").positive(),
        ParamSpec::real("reference_strain_rate", "1/s", "reference strain rate rate0")
            .def(1.0)
            .positive(),
        ParamSpec::real("T_melt", "K", "melting temperature").positive(),
        ParamSpec::real("T_ref", "K", "reference (room) temperature").def(293.15).positive()};
    strength::TensileFailure::declare(s);
    return s;
  }
  JohnsonCookStrength(const Params& p, const ModelContext&)
      : g_(p.real("shear_modulus")),
        a_(p.real("A")),
        b_(p.real("B")),
        n_(p.real("n")),
        c_(p.real("C")),
        m_(p.real("m")),
        rate0_(p.real("reference_strain_rate")),
        tm_(p.real("T_melt")),
        tr_(p.real("T_ref")),
        failure_(p) {
    if (!(tm_ > tr_)) throw InputError("strength 'johnson_cook': T_melt must exceed T_ref");
  }
  double shear_modulus() const override { return g_; }
  bool needs_temperature() const override { return true; }

  // Y at plastic strain eps, for the rate and temperature factors of the particle.
  double flow_stress(double eps, double factor) const {
    return (a_ + b_ * std::pow(eps, n_)) * factor;
  }

  void return_to_yield(std::span<const Index> idx, const StressArrays& a) const override {
    for (const Index i : idx) {
      const double rate = a.strain_rate ? a.strain_rate[i] : 0.0;
      const double ts = std::clamp((a.temperature[i] - tr_) / (tm_ - tr_), 0.0, 1.0);
      const double factor =
          (1.0 + c_ * std::log(std::max(rate / rate0_, 1.0))) * (1.0 - std::pow(ts, m_));
      const double s = strength::von_mises_stress(a, i);
      const double eps0 = a.plastic_strain[i];
      if (s > flow_stress(eps0, factor)) plastic_return(a, i, s, eps0, factor);
      if (failure_.active()) failure_.apply(a, i);
    }
  }

 private:
  void plastic_return(const StressArrays& a, Index i, double s, double eps0, double factor) const {
    // f(d) = s - 3 G d - Y(eps0 + d): f(0) > 0, f(hi) <= 0 (Y grows with eps).
    double lo = 0.0, hi = (s - flow_stress(eps0, factor)) / (3.0 * g_), d = hi;
    for (int it = 0; it < 60; ++it) {
      const double f = s - 3.0 * g_ * d - flow_stress(eps0 + d, factor);
      if (f > 0)
        lo = d;
      else
        hi = d;
      const double e = eps0 + d;
      const double dy = e > 0 ? b_ * n_ * std::pow(e, n_ - 1.0) * factor : 0.0;
      double next = d + f / (3.0 * g_ + dy);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (std::abs(next - d) <= 1e-14 * (eps0 + d) + 1e-300) {
        d = next;
        break;
      }
      d = next;
    }
    strength::scale_to_yield(a, i, s, std::max(0.0, s - 3.0 * g_ * d), d);
  }

  double g_, a_, b_, n_, c_, m_, rate0_, tm_, tr_;
  strength::TensileFailure failure_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::JohnsonCookStrength, "johnson_cook",
                 "Johnson-Cook flow stress (strain, strain rate, temperature), radial return")
