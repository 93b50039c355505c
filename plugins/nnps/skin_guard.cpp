#include "skin_guard.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace armando::nnps {

namespace {

std::uint64_t mix(std::uint64_t z) {  // splitmix64's finaliser
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Order-dependent (each value mixed with its slot and axis), summed mod 2^64: the same on any
// thread count.
std::uint64_t fingerprint(const ParticleSet& ps, std::size_t n) {
  std::uint64_t sum = 0;
  const double *x = ps.x[0].data(), *y = ps.x[1].data(), *z = ps.x[2].data();
#pragma omp parallel for schedule(static) reduction(+ : sum) if (n > 4096)
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint64_t key = 0x9e3779b97f4a7c15ULL * (3 * k + 1);
    sum += mix(std::bit_cast<std::uint64_t>(x[k]) ^ key) +
           mix(std::bit_cast<std::uint64_t>(y[k]) ^ (key + 1)) +
           mix(std::bit_cast<std::uint64_t>(z[k]) ^ (key + 2));
  }
  return sum;
}

}  // namespace

double max_h(const ParticleSet& ps, std::size_t count) {
  double hm = 0.0;
  const double* h = ps.h.data();
#pragma omp parallel for schedule(static) reduction(max : hm) if (count > 4096)
  for (std::size_t i = 0; i < count; ++i)
    if (h[i] > hm) hm = h[i];
  return hm;
}

void SkinGuard::record(const ParticleSet& ps, double kappa, double skin, double h_max,
                       bool positions) {
  const std::size_t n = ps.size();
  count_ = n;
  h_max_ = h_max;
  skin_ = skin;
  kappa_ = kappa;
  if (!positions) {
    for (auto& a : x0_) std::vector<double>().swap(a);
    fingerprint_ = fingerprint(ps, n);
    return;
  }
  for (auto& a : x0_) a.resize(n);
  const double *x = ps.x[0].data(), *y = ps.x[1].data(), *z = ps.x[2].data();
  double *x0 = x0_[0].data(), *y0 = x0_[1].data(), *z0 = x0_[2].data();
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::size_t k = 0; k < n; ++k) {
    x0[k] = x[k];
    y0[k] = y[k];
    z0[k] = z[k];
  }
}

bool SkinGuard::holds(const ParticleSet& ps) const {
  const std::size_t n = ps.size();
  if (n != count()) return false;
  if (x0_[0].size() != n)  // a fingerprint: unmoved or not
    return fingerprint(ps, n) == fingerprint_ && 0.5 * kappa_ * (max_h(ps, n) - h_max_) <= skin_;
  double d2max = 0.0;
#pragma omp parallel for schedule(static) reduction(max : d2max) if (n > 4096)
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = ps.x[0][k] - x0_[0][k];
    const double dy = ps.x[1][k] - x0_[1][k];
    const double dz = ps.x[2][k] - x0_[2][k];
    const double d2 = dx * dx + dy * dy + dz * dz;
    // Written so that NaN counts as "moved too far".
    if (!(d2 <= d2max)) d2max = std::isnan(d2) ? std::numeric_limits<double>::infinity() : d2;
  }
  const double growth = 0.5 * kappa_ * (max_h(ps, n) - h_max_);
  return 2.0 * std::sqrt(d2max) + growth <= skin_;
}

}  // namespace armando::nnps
