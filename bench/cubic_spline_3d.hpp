// The 3D cubic spline (Monaghan & Lattanzio 1985, normalisation 1/pi) as a local kernel, so
// the micro-benchmarks measure the framework's table and loops without loading a plugin.
#pragma once

#include "armando/kernel.hpp"

namespace armando::bench {

class CubicSpline3 final : public Kernel {
 public:
  CubicSpline3() : Kernel(3) {}
  double support() const override { return 2.0; }
  double w(double q) const override {
    constexpr double s = 0.31830988618379067;  // 1/pi
    if (q < 1.0) return s * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) return s * 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q);
    return 0.0;
  }
  double dw(double q) const override {
    constexpr double s = 0.31830988618379067;
    if (q < 1.0) return s * (-3.0 * q + 2.25 * q * q);
    if (q < 2.0) return -s * 0.75 * (2.0 - q) * (2.0 - q);
    return 0.0;
  }
};

}  // namespace armando::bench
