#include "armando/neighbours.hpp"

#include <cmath>

namespace armando {

void NeighbourBlock::reserve(std::size_t k) {
  j.reserve(k);
  for (auto* a : {&dx, &dy, &dz, &r, &w, &gx, &gy, &gz}) a->reserve(k);
}

void NeighbourBlock::push(Index jj, double ddx, double ddy, double ddz, double rr, double ww,
                          double g) {
  if (n == j.size()) {
    const std::size_t cap = n < 32 ? 64 : 2 * n;
    j.resize(cap);
    for (auto* a : {&dx, &dy, &dz, &r, &w, &gx, &gy, &gz}) a->resize(cap);
  }
  j[n] = jj;
  dx[n] = ddx;
  dy[n] = ddy;
  dz[n] = ddz;
  r[n] = rr;
  w[n] = ww;
  gx[n] = ddx * g;
  gy[n] = ddy * g;
  gz[n] = ddz * g;
  ++n;
}

void fill_block(const ParticleSet& ps, const KernelTable& kt, std::size_t i,
                const std::vector<Index>& cand, NeighbourBlock& block) {
  block.clear();
  const double kappa = kt.support();
  const double xi = ps.x[0][i], yi = ps.x[1][i], zi = ps.x[2][i], hi = ps.h[i];
  for (const Index j : cand) {
    const double ddx = xi - ps.x[0][j], ddy = yi - ps.x[1][j], ddz = zi - ps.x[2][j];
    const double r2 = ddx * ddx + ddy * ddy + ddz * ddz;
    const double hij = 0.5 * (hi + ps.h[j]);
    const double s = kappa * hij;
    if (r2 >= s * s || j == i) continue;
    const double r = std::sqrt(r2);
    double g = 0.0;
    const double w = kt.eval(r, hij, g);
    block.push(j, ddx, ddy, ddz, r, w, g);
  }
}

}  // namespace armando
