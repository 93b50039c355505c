// Wendland's C2 kernel (Wendland 1995; Dehnen & Aly 2012, table 1) as an out-of-tree kernel
// plugin, support q < 2:
//   w(q) = alpha (1 - q/2)^4 (2 q + 1),   dw/dq = -5 alpha q (1 - q/2)^3,
// with alpha = 7 / (4 pi) in 2D and 21 / (16 pi) in 3D (the integral of w over the plane
// or space is one). The 1D C2 function is another polynomial, so 1D cases are refused.
#include <numbers>
#include <vector>

#include "armando/kernel.hpp"
#include "armando/kernel_dimension.hpp"

namespace mylab {

class WendlandC2Kernel final : public armando::Kernel {
 public:
  static std::vector<armando::ParamSpec> parameters() { return {}; }

  WendlandC2Kernel(const armando::Params&, const armando::ModelContext& ctx)
      : Kernel(armando::kernels::checked_dimension(ctx, "wendland_c2_example", 2, 3)),
        alpha_(dim() == 2 ? 7.0 / (4.0 * std::numbers::pi) : 21.0 / (16.0 * std::numbers::pi)) {}

  double support() const override { return 2.0; }

  double w(double q) const override {
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return alpha_ * t * t * t * t * (2.0 * q + 1.0);
  }

  double dw(double q) const override {
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * alpha_ * q * t * t * t;
  }

  // w and dw/q for a whole block at once: one polynomial, no branch but the clamp at the
  // support, so the loop vectorises (and dw/q = -5 alpha t^3 is finite at q = 0).
  bool shape_batch(const double* q, double* w, double* gq, std::size_t n) const override {
    for (std::size_t k = 0; k < n; ++k) {
      const double t = q[k] < 2.0 ? 1.0 - 0.5 * q[k] : 0.0;
      const double t3 = t * t * t;
      w[k] = alpha_ * t3 * t * (2.0 * q[k] + 1.0);
      gq[k] = -5.0 * alpha_ * t3;
    }
    return true;
  }

 private:
  double alpha_;
};

}  // namespace mylab

ARMANDO_REGISTER(mylab::WendlandC2Kernel, "wendland_c2_example",
                 "Wendland C2 kernel (out-of-tree example), support 2h, 2D and 3D")
ARMANDO_PLUGIN_LIBRARY()
