#include "hydrostatic_start.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>

namespace armando {

void set_hydrostatic_density(ParticleSet& ps, std::size_t first, std::size_t last, const Eos& eos,
                             double rho0, double level, double g, int axis, const Params& region) {
  for (std::size_t i = first; i < last; ++i) {
    double rho = rho0, p = 0, c = 0;
    eos.state(rho0, ps.e[i], p, c);  // the free surface's state: any background pressure stays
    const double depth = std::max(0.0, level - ps.x[static_cast<std::size_t>(axis)][i]);
    const double target = p + rho0 * g * depth;
    bool done = false;
    for (int k = 0; k < 100 && !done; ++k) {
      eos.state(rho, ps.e[i], p, c);
      const double miss = p - target;
      // rho0 c^2 1e-12: the pressure of a 1e-12 relative density change (round-off in rho/rho0 - 1)
      done = std::abs(miss) <= 1e-12 * (std::abs(target) + rho0 * c * c);
      if (!done) {
        if (!(c > 0) || !std::isfinite(p)) break;
        rho -= miss / (c * c);  // c^2 >= dp/drho at fixed e: the step never overshoots far
      }
    }
    if (!done || !(rho > 0))
      region.fail("hydrostatic_level",
                  "the material's EOS gives no density with p = " + std::to_string(target) +
                      " Pa (particle at height " +
                      std::to_string(ps.x[static_cast<std::size_t>(axis)][i]) + " m)");
    ps.rho[i] = rho;
  }
}

}  // namespace armando
