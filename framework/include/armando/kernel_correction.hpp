// Kernel gradient correction of Bonet & Lok (1999) (also Randles & Libersky 1996):
//   grad~_i W_ij = L_i grad_i W_ij,   L_i = A_i^-1,   A_i = sum_j V_j grad_i W_ij (x_j - x_i)^T,
// with V_j = m_j / rho_j. Then sum_j V_j (f_j - f_i) grad~_i W_ij is the exact gradient of
// any linear f, on any particle arrangement and at a truncated support (a free surface),
// wherever A_i is invertible: first-order consistency. The corrected gradient is no longer
// antisymmetric in i, j, so a pair force built on it does not conserve momentum exactly.
// Computed per particle from its neighbour block (one pair_sums pass, 9 sums).
#pragma once

#include <cmath>

#include "armando/neighbours.hpp"
#include "armando/pair_sum.hpp"

namespace armando {

struct GradientCorrection {
  double L[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  bool applied = false;  // false: A_i was (nearly) singular, L is the identity

  // L g for one pair's gradient, in place.
  void apply(double& gx, double& gy, double& gz) const {
    const double x = L[0][0] * gx + L[0][1] * gy + L[0][2] * gz;
    const double y = L[1][0] * gx + L[1][1] * gy + L[1][2] * gz;
    const double z = L[2][0] * gx + L[2][1] * gy + L[2][2] * gz;
    gx = x, gy = y, gz = z;
  }
};

// L = A^-1 in `dim` dimensions (row-major A; the other axes keep the identity). |det A|
// below 1e-6 of the product of its diagonal magnitudes (a particle with too few neighbours)
// leaves L = I and returns false. Shared by the neighbour-block correction below and the
// total-Lagrangian reference gradients.
inline bool invert_in_dim(const double (&A9)[9], int dim, double (&L)[3][3]) {
  const auto A = [&](int a, int c) { return A9[3 * a + c]; };
  double det = 0.0, diag = 1.0;
  for (int a = 0; a < dim; ++a) diag *= std::abs(A(a, a));
  if (dim == 1) {
    det = A(0, 0);
    if (!(std::abs(det) > 1e-6 * diag) || diag == 0.0) return false;
    L[0][0] = 1.0 / det;
  } else if (dim == 2) {
    det = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
    if (!(std::abs(det) > 1e-6 * diag) || diag == 0.0) return false;
    L[0][0] = A(1, 1) / det, L[0][1] = -A(0, 1) / det;
    L[1][0] = -A(1, 0) / det, L[1][1] = A(0, 0) / det;
  } else {
    // Inverse by cofactors.
    const double c00 = A(1, 1) * A(2, 2) - A(1, 2) * A(2, 1);
    const double c01 = A(1, 2) * A(2, 0) - A(1, 0) * A(2, 2);
    const double c02 = A(1, 0) * A(2, 1) - A(1, 1) * A(2, 0);
    det = A(0, 0) * c00 + A(0, 1) * c01 + A(0, 2) * c02;
    if (!(std::abs(det) > 1e-6 * diag) || diag == 0.0) return false;
    const double inv = 1.0 / det;
    L[0][0] = c00 * inv;
    L[1][0] = c01 * inv;
    L[2][0] = c02 * inv;
    L[0][1] = (A(0, 2) * A(2, 1) - A(0, 1) * A(2, 2)) * inv;
    L[1][1] = (A(0, 0) * A(2, 2) - A(0, 2) * A(2, 0)) * inv;
    L[2][1] = (A(0, 1) * A(2, 0) - A(0, 0) * A(2, 1)) * inv;
    L[0][2] = (A(0, 1) * A(1, 2) - A(0, 2) * A(1, 1)) * inv;
    L[1][2] = (A(0, 2) * A(1, 0) - A(0, 0) * A(1, 2)) * inv;
    L[2][2] = (A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0)) * inv;
  }
  return true;
}

// L_i for particle i of a `dim`-dimensional case from its block (invert_in_dim of A_i).
inline GradientCorrection bonet_lok_correction(const ParticleSet& ps, std::size_t i,
                                               const NeighbourBlock& block, int dim) {
  (void)i;
  const double *m = ps.m.data(), *rho = ps.rho.data();
  const BlockView b(block);
  // A_ab = sum_j V_j g_a (x_j - x_i)_b = - sum_j V_j g_a dx_b.
  const auto s = pair_sums<9>(b.n, [&](std::size_t k, double(&t)[9]) {
    const double v = -m[b.j[k]] / rho[b.j[k]];
    const double g[3] = {v * b.gx[k], v * b.gy[k], v * b.gz[k]};
    const double d[3] = {b.dx[k], b.dy[k], b.dz[k]};
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) t[3 * a + c] = g[a] * d[c];
  });
  double A[9];
  for (std::size_t q = 0; q < 9; ++q) A[q] = s[q];
  GradientCorrection out;
  out.applied = invert_in_dim(A, dim, out.L);  // nothing written when it fails: L = I
  return out;
}

}  // namespace armando
