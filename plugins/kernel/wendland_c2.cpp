// Wendland C2 kernel (Wendland 1995), support q < 2, with the normalisations of Dehnen & Aly
// (2012, table 1) for support radius H = 2h. With u = q/2:
//   2D, 3D: w = alpha (1 - u)^4 (1 + 4u),  alpha = 7/(4 pi), 21/(16 pi)
//   1D:     w = alpha (1 - u)^3 (1 + 3u),  alpha = 5/8
// (1D takes the C2 function of one dimension lower order: the 2D/3D one is not positive
// definite there). dw/q has no 1/q: 2D/3D -5 alpha (1-u)^3, 1D -3 alpha (1-u)^2.
// Unlike the B-splines its Fourier transform is positive, so it resists pairing at large
// neighbour numbers (Dehnen & Aly 2012); DualSPHysics's default kernel.
#include <numbers>

#include "armando/kernel.hpp"
#include "armando/kernel_dimension.hpp"

namespace armando {
namespace {

class WendlandC2Kernel final : public Kernel {
 public:
  static std::vector<ParamSpec> parameters() { return {}; }

  WendlandC2Kernel(const Params&, const ModelContext& ctx)
      : Kernel(kernels::checked_dimension(ctx, "wendland_c2")), alpha_(norm(dim())) {}

  double support() const override { return 2.0; }

  double w(double q) const override {
    if (q >= 2.0) return 0.0;
    const double u = 0.5 * q, t = 1.0 - u;
    if (dim() == 1) return alpha_ * t * t * t * (1.0 + 3.0 * u);
    return alpha_ * (t * t) * (t * t) * (1.0 + 4.0 * u);
  }

  double dw(double q) const override {
    if (q >= 2.0) return 0.0;
    const double u = 0.5 * q, t = 1.0 - u;
    if (dim() == 1) return -3.0 * alpha_ * q * t * t;
    return -5.0 * alpha_ * q * t * t * t;
  }

  // One polynomial over the whole support: no selects but the clamp at q = 2.
  bool shape_batch(const double* q, double* w, double* gq, std::size_t n) const override {
    const double a = alpha_;
    if (dim() == 1) {
      for (std::size_t k = 0; k < n; ++k) {
        const double u = 0.5 * q[k], t = u < 1.0 ? 1.0 - u : 0.0, t2 = t * t;
        w[k] = a * t2 * t * (1.0 + 3.0 * u);
        gq[k] = -3.0 * a * t2;
      }
    } else {
      for (std::size_t k = 0; k < n; ++k) {
        const double u = 0.5 * q[k], t = u < 1.0 ? 1.0 - u : 0.0, t3 = t * t * t;
        w[k] = a * t3 * t * (1.0 + 4.0 * u);
        gq[k] = -5.0 * a * t3;
      }
    }
    return true;
  }

 private:
  static double norm(int dim) {
    constexpr double pi = std::numbers::pi;
    return dim == 1 ? 5.0 / 8.0 : dim == 2 ? 7.0 / (4.0 * pi) : 21.0 / (16.0 * pi);
  }
  double alpha_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::WendlandC2Kernel, "wendland_c2",
                 "Wendland C2 (Wendland 1995; Dehnen & Aly 2012 normalisation), support 2h")
