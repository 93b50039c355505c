// Wendland C4 kernel (Wendland 1995), support q < 2, with the normalisations of Dehnen & Aly
// (2012, table 1) for support radius H = 2h. With u = q/2:
//   2D, 3D: w = alpha (1 - u)^6 (1 + 6u + 35/3 u^2),  alpha = 9/(4 pi), 495/(256 pi)
//   1D:     w = alpha (1 - u)^5 (1 + 5u + 8u^2),       alpha = 3/4
// dw/q without a 1/q: 2D/3D -(14/3) alpha (1 + 5u) (1-u)^5, 1D -(7/2) alpha (1 + 4u) (1-u)^4.
// Smoother than C2 (one more continuous derivative) at about twice the neighbours for the
// same resolution; Dehnen & Aly recommend it over C2 above ~100 neighbours in 3D.
#include <numbers>

#include "armando/kernel.hpp"
#include "armando/kernel_dimension.hpp"

namespace armando {
namespace {

class WendlandC4Kernel final : public Kernel {
 public:
  static std::vector<ParamSpec> parameters() { return {}; }

  WendlandC4Kernel(const Params&, const ModelContext& ctx)
      : Kernel(kernels::checked_dimension(ctx, "wendland_c4")), alpha_(norm(dim())) {}

  double support() const override { return 2.0; }

  double w(double q) const override {
    if (q >= 2.0) return 0.0;
    const double u = 0.5 * q, t = 1.0 - u, t2 = t * t;
    if (dim() == 1) return alpha_ * t2 * t2 * t * (1.0 + u * (5.0 + 8.0 * u));
    return alpha_ * t2 * t2 * t2 * (1.0 + u * (6.0 + 35.0 / 3.0 * u));
  }

  double dw(double q) const override {
    if (q >= 2.0) return 0.0;
    const double u = 0.5 * q, t = 1.0 - u, t2 = t * t;
    if (dim() == 1) return -3.5 * alpha_ * q * (1.0 + 4.0 * u) * t2 * t2;
    return -14.0 / 3.0 * alpha_ * q * (1.0 + 5.0 * u) * t2 * t2 * t;
  }

  bool shape_batch(const double* q, double* w, double* gq, std::size_t n) const override {
    const double a = alpha_;
    if (dim() == 1) {
      for (std::size_t k = 0; k < n; ++k) {
        const double u = 0.5 * q[k], t = u < 1.0 ? 1.0 - u : 0.0, t4 = (t * t) * (t * t);
        w[k] = a * t4 * t * (1.0 + u * (5.0 + 8.0 * u));
        gq[k] = -3.5 * a * (1.0 + 4.0 * u) * t4;
      }
    } else {
      for (std::size_t k = 0; k < n; ++k) {
        const double u = 0.5 * q[k], t = u < 1.0 ? 1.0 - u : 0.0, t5 = (t * t) * (t * t) * t;
        w[k] = a * t5 * t * (1.0 + u * (6.0 + 35.0 / 3.0 * u));
        gq[k] = -14.0 / 3.0 * a * (1.0 + 5.0 * u) * t5;
      }
    }
    return true;
  }

 private:
  static double norm(int dim) {
    constexpr double pi = std::numbers::pi;
    return dim == 1 ? 0.75 : dim == 2 ? 9.0 / (4.0 * pi) : 495.0 / (256.0 * pi);
  }
  double alpha_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::WendlandC4Kernel, "wendland_c4",
                 "Wendland C4 (Wendland 1995; Dehnen & Aly 2012 normalisation), support 2h")
