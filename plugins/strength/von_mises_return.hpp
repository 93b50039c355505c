// The von Mises yield surface and the radial return onto it (Wilkins 1964), shared by the
// strength models of this library. With the full 3x3 deviator S (its xz, yz zero below 3D),
//   sigma_eq = sqrt(3/2 S:S).
// A trial stress with sigma_eq > Y is scaled by Y/sigma_eq: the closest point of the yield
// surface, exact for perfect plasticity. The plastic strain of the return is
//   d eps_p = (sigma_eq - Y)/(3G),  and its work per unit mass  d w_p = Y d eps_p / rho,
// which equals S_returned : (S_trial - S_returned)/(2G rho) exactly.
#pragma once

#include <cmath>

#include "armando/strength.hpp"

namespace armando::strength {

inline double von_mises_stress(const StressArrays& a, Index i) {
  const double xx = a.s[0][i], yy = a.s[1][i], zz = a.s[2][i], xy = a.s[3][i];
  const double xz = a.s[4] ? a.s[4][i] : 0.0, yz = a.s[5] ? a.s[5][i] : 0.0;
  const double ss = xx * xx + yy * yy + zz * zz + 2.0 * (xy * xy + xz * xz + yz * yz);
  return std::sqrt(1.5 * ss);
}

// Scale particle i's S onto yield stress y >= 0 when it lies outside; plastic strain and
// work grow by d_eps (the given plastic strain increment) and y d_eps / rho.
inline void scale_to_yield(const StressArrays& a, Index i, double sigma_eq, double y,
                           double d_eps) {
  const double f = sigma_eq > 0 ? y / sigma_eq : 0.0;
  for (int k = 0; k < 6; ++k)
    if (a.s[k]) a.s[k][i] *= f;
  a.plastic_strain[i] += d_eps;
  a.plastic_work[i] += y * d_eps / a.rho[i];
}

}  // namespace armando::strength
