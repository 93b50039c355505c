// Smoothing length following the density rate (SLE 2; Benz 1990, Liu & Liu 2003 eq. 4.81):
//   dh_i/dt = -(h_i / (dim rho_i)) drho_i/dt,
// which keeps h proportional to rho^(-1/dim). It reads rates.drhodt, which the simulation
// fills from the continuity form whenever this update is chosen (also with summation
// density). Over a step the relative rate drho/(dim rho) is taken constant and integrated
// exactly, h <- h exp(-dt drho/dt / (dim rho)): first order like the explicit update of the
// legacy code, but h can never change sign however large the step.
#include <algorithm>
#include <cmath>

#include "armando/smoothing.hpp"

namespace armando {
namespace {

class RateSmoothing final : public SmoothingUpdate {
 public:
  static std::vector<ParamSpec> parameters() { return {}; }
  RateSmoothing(const Params&, const ModelContext&) {}
  bool needs_density_rate() const override { return true; }

  void update(ParticleSet& ps, const Rates& rates, double dt) override {
    const double inv_dim = 1.0 / ps.dim;
    const std::size_t n = std::min(ps.n_real, rates.drhodt.size());
    for (std::size_t i = 0; i < n; ++i) {
      const double rho = ps.rho[i];
      if (rho > 0.0) ps.h[i] *= std::exp(-dt * inv_dim * rates.drhodt[i] / rho);
    }
  }
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::RateSmoothing, "rate",
                 "dh/dt = -(h/(dim rho)) drho/dt, h follows rho^(-1/dim) (SLE 2)")
