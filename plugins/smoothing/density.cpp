// Smoothing length from the particle's own volume (SLE 1): h_i = factor (m_i/rho_i)^(1/dim).
// Particles without mass or density (legacy virtual particles may have m = 0) keep their h,
// since a zero h would make the kernel singular.
#include <cmath>

#include "armando/smoothing.hpp"

namespace armando {
namespace {

class DensitySmoothing final : public SmoothingUpdate {
 public:
  static std::vector<ParamSpec> parameters() {
    return {ParamSpec::real("factor", "", "h in units of the particle spacing (m/rho)^(1/dim)")
                .def(1.2)
                .positive()};
  }
  DensitySmoothing(const Params& p, const ModelContext&) : factor_(p.real("factor")) {}

  void update(ParticleSet& ps, const Rates&, double) override {
    const double inv_dim = 1.0 / ps.dim;
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      const double m = ps.m[i], rho = ps.rho[i];
      if (m > 0.0 && rho > 0.0) ps.h[i] = factor_ * std::pow(m / rho, inv_dim);
    }
  }

 private:
  double factor_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::DensitySmoothing, "density",
                 "h = factor (m/rho)^(1/dim) from the current density (SLE 1)")
