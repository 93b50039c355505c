// Gaussian kernel (Gingold & Monaghan 1977) cut at q = truncation (default 3).
//
// The plain Gaussian normalisation (pi^(-d/2)) leaves out the tail beyond the cut, a relative
// deficit at q = 3 of 2.2e-5 (1D), 1.2e-4 (2D) and 4.4e-4 (3D). Here the constant is computed on
// the truncated support itself, so that the integral of w over the ball q < truncation is exactly
// one in each dimension:
//   1D: 1 / (sqrt(pi) erf(T))
//   2D: 1 / (pi (1 - exp(-T^2)))
//   3D: 1 / (pi^(3/2) erf(T) - 2 pi T exp(-T^2))
// The kernel still jumps from alpha exp(-T^2) to zero at the cut (1.2e-4 of its peak for T = 3).
#include <cmath>
#include <numbers>

#include "armando/kernel.hpp"
#include "armando/kernel_dimension.hpp"

namespace armando {
namespace {

class GaussianKernel final : public Kernel {
 public:
  static std::vector<ParamSpec> parameters() {
    return {ParamSpec::real("truncation", "", "support radius in units of h (w = 0 beyond)")
                .def(3.0)
                .range(1.0, 10.0)};
  }

  GaussianKernel(const Params& p, const ModelContext& ctx)
      : Kernel(kernels::checked_dimension(ctx, "gaussian")),
        cut_(p.real("truncation")),
        alpha_(norm(dim(), cut_)) {}

  double support() const override { return cut_; }

  double w(double q) const override { return q < cut_ ? alpha_ * std::exp(-q * q) : 0.0; }
  double dw(double q) const override {
    return q < cut_ ? -2.0 * q * alpha_ * std::exp(-q * q) : 0.0;
  }

 private:
  static double norm(int dim, double t) {
    constexpr double pi = std::numbers::pi;
    const double tail = std::exp(-t * t);
    if (dim == 1) return 1.0 / (std::sqrt(pi) * std::erf(t));
    if (dim == 2) return 1.0 / (pi * (1.0 - tail));
    return 1.0 / (pi * std::sqrt(pi) * std::erf(t) - 2.0 * pi * t * tail);
  }
  double cut_;
  double alpha_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::GaussianKernel, "gaussian",
                 "Gaussian (Gingold & Monaghan 1977), truncated at q = truncation and "
                 "renormalised on that support")
