#include "setup_checks.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>

#include "armando/error.hpp"

namespace armando {

namespace {

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string where(const ParticleSet& ps, std::size_t i) {
  std::string s = "particle " + std::to_string(ps.id[i]) + " at (";
  for (int k = 0; k < ps.dim; ++k) {
    if (k) s += ", ";
    s += g(ps.x[static_cast<std::size_t>(k)][i]);
  }
  return s + ")";
}

[[noreturn]] void refuse(const Case& c, const std::string& msg) {
  throw InputError(SourceLocation{c.file.string(), 0, 0}, "particles: " + msg);
}

void check_finite(const Case& c, const ParticleSet& ps) {
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    for (int k = 0; k < ps.dim; ++k)
      if (!std::isfinite(ps.x[static_cast<std::size_t>(k)][i]))
        refuse(c, "particle " + std::to_string(ps.id[i]) + " has a non-finite position");
    if (!std::isfinite(ps.h[i]) || !(ps.h[i] > 0))
      refuse(c, where(ps, i) + " has smoothing length h = " + g(ps.h[i]) +
                    " (must be positive and finite)");
  }
}

// Extent and scale: the neighbour grid needs a finite extent, and a spacing a double can
// resolve at the positions' magnitude (at |x| = 1e15 m doubles are 0.125 m apart).
void check_extent(const Case& c, const ParticleSet& ps, double min_dx) {
  for (int k = 0; k < ps.dim; ++k) {
    const auto& x = ps.x[static_cast<std::size_t>(k)];
    const auto [lo, hi] = std::minmax_element(x.begin(), x.begin() + static_cast<long>(ps.n_real));
    const double extent = *hi - *lo;
    const char axis = static_cast<char>('x' + k);
    if (!std::isfinite(extent))
      refuse(c, std::string("the particles span ") + axis + " from " + g(*lo) + " to " + g(*hi) +
                    " m, more than a double can hold");
    const double mag = std::max(std::fabs(*lo), std::fabs(*hi));
    if (min_dx > 0 && mag > 1e11 * min_dx)
      refuse(c, std::string("positions reach |") + axis + "| = " + g(mag) +
                    " m with a spacing dx = " + g(min_dx) + " m: a double resolves only " +
                    g(mag * 2.2e-16) +
                    " m there, so the lattice cannot be represented; move the origin near the "
                    "particles");
  }
}

void check_coincident(const Case& c, const ParticleSet& ps) {
  std::vector<std::size_t> order(ps.n_real);
  std::iota(order.begin(), order.end(), std::size_t{0});
  auto key = [&](std::size_t i) {
    return std::array<double, 3>{ps.x[0][i], ps.x[1][i], ps.x[2][i]};
  };
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  std::size_t same = 0, first_a = 0, first_b = 0;
  for (std::size_t k = 1; k < order.size(); ++k)
    if (key(order[k]) == key(order[k - 1])) {
      if (same == 0) {
        first_a = order[k - 1];
        first_b = order[k];
      }
      ++same;
    }
  if (same > 0)
    refuse(c, std::to_string(same) + " particles sit exactly on another particle (first: " +
                  where(ps, first_a) + " and particle " + std::to_string(ps.id[first_b]) +
                  "): SPH cannot tell them apart; check overlapping regions or the particle file");
}

void check_smoothing(const Case& c, const std::vector<double>& dx_of_region) {
  for (std::size_t r = 0; r < c.regions.size() && r < dx_of_region.size(); ++r) {
    const double dx = dx_of_region[r];
    if (!(dx > 0)) continue;
    const Params& p = c.regions[r];
    const double h = p.real("h") > 0 ? p.real("h") : p.real("h_factor") * dx;
    const double ratio = h / dx;
    const std::string key = p.real("h") > 0 ? "h" : "h_factor";
    if (ratio < 0.1 || ratio > 100)
      p.fail(key, "h = " + g(h) + " m is " + g(ratio) + " dx: " +
                      (ratio < 0.1 ? "no particle would have a neighbour inside its kernel"
                                   : "every particle would see thousands of neighbours") +
                      " (SPH uses h of about 1 to 2 dx)");
    if (ratio < 0.5 || ratio > 4)
      spdlog::warn(
          "particles[{}]: h = {} m is {} dx; SPH kernels are made for h of about 1 to 2 dx", r,
          g(h), g(ratio));
  }
}

}  // namespace

void check_particle_setup(const Case& c, const ParticleSet& ps,
                          const std::vector<double>& dx_of_region) {
  if (ps.n_real == 0) return;
  check_finite(c, ps);
  double min_dx = 0;
  for (double dx : dx_of_region)
    if (dx > 0) min_dx = min_dx > 0 ? std::min(min_dx, dx) : dx;
  check_extent(c, ps, min_dx);
  check_smoothing(c, dx_of_region);
  check_coincident(c, ps);
  std::size_t moving = 0;
  for (std::size_t i = 0; i < ps.n_real; ++i)
    if (ps.kind[i] == Kind::fluid) ++moving;
  if (moving == 0)
    refuse(c, "every one of the " + std::to_string(ps.n_real) +
                  " particles is a wall particle: nothing would move (mark the moving regions "
                  "kind: fluid)");
}

}  // namespace armando
