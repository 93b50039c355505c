// Smoothing length from the particle's own volume (SLE 1): h_i = factor (m_i/rho_i)^(1/dim).
// The default factor 1.2 differs from the book code's 2.0 (see the parameter's doc): an
// imported legacy case must set it.
// Particles without mass or density (legacy virtual particles may have m = 0) keep their h,
// since a zero h would make the kernel singular.
#include <cmath>

#include "armando/smoothing.hpp"

namespace armando {
namespace {

class DensitySmoothing final : public SmoothingUpdate {
 public:
  static std::vector<ParamSpec> parameters() {
    return {ParamSpec::real("factor", "",
                            "h in units of the particle spacing (m/rho)^(1/dim). Default 1.2: "
                            "the usual cubic-spline choice (Monaghan 2005, 1.2-1.3), ~57 "
                            "neighbours in 3D; the book code and legacy SLE 1 cases use 2.0 "
                            "(4.6x the pairs in 3D): set factor 2.0 to reproduce them")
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
                 "h = factor (m/rho)^(1/dim) from the current density (SLE 1); default factor 1.2, "
                 "the book code's 2.0 for legacy cases")
