// Quintic spline kernel of Morris (1996), support q < 3.
//
// Normalisation: 1/120, 7/(478 pi), 1/(120 pi) in 1D, 2D, 3D. The 3D constant often quoted,
// 3/(359 pi) (e.g. Liu & Liu 2003), integrates to 360/359; 1/(120 pi) follows exactly from
// the integral of q^2 (a - q)^5 over [0, a], which is a^8 / 168.
#include <numbers>

#include "armando/kernel.hpp"
#include "armando/kernel_dimension.hpp"

namespace armando {
namespace {

double pow4(double x) { return (x * x) * (x * x); }
double pow5(double x) { return pow4(x) * x; }

class QuinticKernel final : public Kernel {
 public:
  static std::vector<ParamSpec> parameters() { return {}; }

  QuinticKernel(const Params&, const ModelContext& ctx)
      : Kernel(kernels::checked_dimension(ctx, "quintic")), alpha_(norm(dim())) {}

  double support() const override { return 3.0; }

  // Sum of the truncated powers (3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5, each present while positive.
  double w(double q) const override {
    if (q >= 3.0) return 0.0;
    double s = pow5(3.0 - q);
    if (q < 2.0) s -= 6.0 * pow5(2.0 - q);
    if (q < 1.0) s += 15.0 * pow5(1.0 - q);
    return alpha_ * s;
  }

  // The three truncated powers with their steps as selects, so the loop vectorises.
  bool shape_batch(const double* q, double* w, double* gq, std::size_t n) const override {
    const double a = alpha_;
    for (std::size_t k = 0; k < n; ++k) {
      const double x = q[k];
      const double t3 = x < 3.0 ? 3.0 - x : 0.0, t2 = x < 2.0 ? 2.0 - x : 0.0,
                   t1 = x < 1.0 ? 1.0 - x : 0.0;
      const double s3 = t3 * t3 * t3 * t3, s2 = t2 * t2 * t2 * t2, s1 = t1 * t1 * t1 * t1;
      w[k] = a * (s3 * t3 - 6.0 * s2 * t2 + 15.0 * s1 * t1);
      // dw/q; dw vanishes at q = 0, and the floor keeps coincident particles (zero
      // gradient anyway, dx = 0) finite.
      const double xs = x > 1e-6 ? x : 1e-6;
      gq[k] = a * (-5.0 * s3 + 30.0 * s2 - 75.0 * s1) / xs;
    }
    return true;
  }

  double dw(double q) const override {
    if (q >= 3.0) return 0.0;
    double s = -5.0 * pow4(3.0 - q);
    if (q < 2.0) s += 30.0 * pow4(2.0 - q);
    if (q < 1.0) s -= 75.0 * pow4(1.0 - q);
    return alpha_ * s;
  }

 private:
  static double norm(int dim) {
    constexpr double pi = std::numbers::pi;
    return dim == 1 ? 1.0 / 120.0 : dim == 2 ? 7.0 / (478.0 * pi) : 1.0 / (120.0 * pi);
  }
  double alpha_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::QuinticKernel, "quintic", "quintic spline (Morris 1996), support 3h")
