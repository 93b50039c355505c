// Cubic B-spline kernel of Monaghan & Lattanzio (1985), support q < 2.
#include <numbers>

#include "armando/kernel.hpp"
#include "armando/kernel_dimension.hpp"

namespace armando {
namespace {

class CubicSplineKernel final : public Kernel {
 public:
  static std::vector<ParamSpec> parameters() { return {}; }

  CubicSplineKernel(const Params&, const ModelContext& ctx)
      : Kernel(kernels::checked_dimension(ctx, "cubic_spline")), alpha_(norm(dim())) {}

  double support() const override { return 2.0; }

  double w(double q) const override {
    if (q < 1.0) return alpha_ * (2.0 / 3.0 - q * q + 0.5 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return alpha_ * t * t * t / 6.0;
    }
    return 0.0;
  }

  // Both pieces for every q and a select, so the loop vectorises; t is clamped at the
  // support, where q may land by rounding.
  bool shape_batch(const double* q, double* w, double* gq, std::size_t n) const override {
    const double a = alpha_;
    for (std::size_t k = 0; k < n; ++k) {
      const double x = q[k];
      const double t = x < 2.0 ? 2.0 - x : 0.0;
      const bool inner = x < 1.0;
      const double w_in = 2.0 / 3.0 - x * x + 0.5 * x * x * x, w_out = t * t * t / 6.0;
      const double g_in = -2.0 + 1.5 * x, g_out = -0.5 * t * t / (inner ? 1.0 : x);
      w[k] = a * (inner ? w_in : w_out);
      gq[k] = a * (inner ? g_in : g_out);
    }
    return true;
  }

  double dw(double q) const override {
    if (q < 1.0) return alpha_ * (-2.0 * q + 1.5 * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -alpha_ * 0.5 * t * t;
    }
    return 0.0;
  }

 private:
  // Factors that make the integral of w over R^dim equal one.
  static double norm(int dim) {
    constexpr double pi = std::numbers::pi;
    return dim == 1 ? 1.0 : dim == 2 ? 15.0 / (7.0 * pi) : 3.0 / (2.0 * pi);
  }
  double alpha_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::CubicSplineKernel, "cubic_spline",
                 "cubic B-spline (Monaghan & Lattanzio 1985), support 2h")
