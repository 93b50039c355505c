// Helpers shared by the integrators of this library: their saved state lives in extra
// particle fields so that checkpoints carry it and reordering permutes it.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "armando/integrator.hpp"

namespace armando::integrators {

// Saved rates of the real particles (a, de/dt, drho/dt), interleaved a as 3 components.
inline void save_rates(ParticleSet& ps, const Rates& r, const std::string& prefix) {
  auto& a = ps.field(prefix + "a").data;
  auto& de = ps.field(prefix + "dedt").data;
  auto& dr = ps.field(prefix + "drhodt").data;
  const std::size_t n = ps.n_real;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) a[3 * i + static_cast<std::size_t>(k)] = r.a[k][i];
    de[i] = r.dedt[i];
    dr[i] = r.drhodt[i];
  }
}

inline void register_rate_fields(ParticleSet& ps, const std::string& prefix) {
  ps.add_field(prefix + "a", 3, "m/s^2", true, false);
  ps.add_field(prefix + "dedt", 1, "W/kg", true, false);
  ps.add_field(prefix + "drhodt", 1, "kg/(m^3 s)", true, false);
}

}  // namespace armando::integrators
