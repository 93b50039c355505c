// Leap-frog of Liu & Liu (2003) and the 2008 report: velocity, energy (and density when it
// comes from the continuity equation) live at half steps, positions at whole steps.
//   first step:  q^{1/2} = q^0 + dt/2 f(0);                x^1 = x^0 + dt v^{1/2}
//   later:       q^n ~ q^{n-1/2} + dt/2 f(n-1)  (state the rates are evaluated on)
//                q^{n+1/2} = q^{n-1/2} + dt f(n);           x^{n+1} = x^n + dt v^{n+1/2}
// XSPH moves particles with v + xsph without changing v.
#include <cstddef>

#include "armando/integrator.hpp"
#include "state_copy.hpp"

namespace armando {
namespace {

class LeapFrog final : public Integrator {
 public:
  static std::vector<ParamSpec> parameters() { return {}; }
  LeapFrog(const Params&, const ModelContext&) {}

  void register_fields(ParticleSet& ps) override {
    integrators::register_rate_fields(ps, "leapfrog.");
  }

  void step(Driver& d, double t, double dt, bool first) override {
    ParticleSet& ps = d.particles();
    const std::size_t n = ps.n_real;
    const bool rate_rho = d.density_from_rate();
    // Half-step values q^{n-1/2}, kept while the rates are evaluated at t_n.
    v_half_.resize(3 * n);
    e_half_.resize(n);
    rho_half_.resize(n);
    if (!first) {
      const auto& a = ps.field("leapfrog.a").data;
      const auto& de = ps.field("leapfrog.dedt").data;
      const auto& dr = ps.field("leapfrog.drhodt").data;
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        e_half_[i] = ps.e[i];
        ps.e[i] += 0.5 * dt * de[i];
        if (rate_rho) {
          rho_half_[i] = ps.rho[i];
          ps.rho[i] += 0.5 * dt * dr[i];
        }
        for (int k = 0; k < 3; ++k) {
          v_half_[3 * i + static_cast<std::size_t>(k)] = ps.v[k][i];
          if (moves(ps.kind[i])) ps.v[k][i] += 0.5 * dt * a[3 * i + static_cast<std::size_t>(k)];
        }
      }
    }
    d.evaluate(t, dt);
    const Rates& r = d.rates();
    const double f = first ? 0.5 * dt : dt;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const double e0 = first ? ps.e[i] : e_half_[i];
      ps.e[i] = e0 + f * r.dedt[i];
      if (rate_rho) {
        const double r0 = first ? ps.rho[i] : rho_half_[i];
        ps.rho[i] = r0 + f * r.drhodt[i];
      }
      if (!moves(ps.kind[i])) continue;
      for (int k = 0; k < 3; ++k) {
        const double v0 = first ? ps.v[k][i] : v_half_[3 * i + static_cast<std::size_t>(k)];
        ps.v[k][i] = v0 + f * r.a[k][i];
        ps.x[k][i] += dt * (ps.v[k][i] + r.xsph[k][i]);
      }
    }
    integrators::save_rates(ps, r, "leapfrog.");
    d.update_smoothing(dt);
  }

 private:
  std::vector<double> v_half_, e_half_, rho_half_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::LeapFrog, "leapfrog",
                 "leap-frog of Liu & Liu (2003): v, e at half steps, x at whole steps, "
                 "one evaluation per step")
