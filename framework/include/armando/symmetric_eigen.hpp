// Eigen-decomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations (accurate to
// rounding, a handful of sweeps), for principal stresses.
#pragma once

#include <cmath>

namespace armando {

// a: symmetric (only read), on return lambda holds the eigenvalues and q's columns the
// eigenvectors: a = q diag(lambda) q^T.
inline void symmetric_eigen(const double (&a)[3][3], double (&lambda)[3], double (&q)[3][3]) {
  double m[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      m[i][j] = a[i][j];
      q[i][j] = i == j ? 1.0 : 0.0;
    }
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = m[0][1] * m[0][1] + m[0][2] * m[0][2] + m[1][2] * m[1][2];
    const double diag = m[0][0] * m[0][0] + m[1][1] * m[1][1] + m[2][2] * m[2][2];
    if (off <= 1e-32 * diag || off == 0.0) break;
    for (int p = 0; p < 2; ++p)
      for (int r = p + 1; r < 3; ++r) {
        if (m[p][r] == 0.0) continue;
        const double theta = (m[r][r] - m[p][p]) / (2.0 * m[p][r]);
        const double t =
            (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; ++k) {  // m <- m J
          const double mkp = m[k][p], mkr = m[k][r];
          m[k][p] = c * mkp - s * mkr;
          m[k][r] = s * mkp + c * mkr;
        }
        for (int k = 0; k < 3; ++k) {  // m <- J^T m
          const double mpk = m[p][k], mrk = m[r][k];
          m[p][k] = c * mpk - s * mrk;
          m[r][k] = s * mpk + c * mrk;
        }
        for (int k = 0; k < 3; ++k) {  // q <- q J
          const double qkp = q[k][p], qkr = q[k][r];
          q[k][p] = c * qkp - s * qkr;
          q[k][r] = s * qkp + c * qkr;
        }
      }
  }
  for (int i = 0; i < 3; ++i) lambda[i] = m[i][i];
}

}  // namespace armando
