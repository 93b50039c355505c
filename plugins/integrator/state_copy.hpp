// Helpers shared by the integrators of this library: their saved state lives in extra
// particle fields so that checkpoints carry it and reordering permutes it.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "armando/integrator.hpp"

namespace armando::integrators {

// The evolved extra fields (ExtraField::evolved: the deviatoric stress), advanced like e.
inline std::vector<std::string> evolved_fields(const ParticleSet& ps) {
  std::vector<std::string> out;
  for (const auto& [name, f] : ps.extras())
    if (f.evolved) out.push_back(name);
  return out;
}

// Where the integrator keeps the saved rate of evolved field `name`.
inline std::string saved_rate_name(const std::string& prefix, const std::string& name) {
  return prefix + "rate." + name;
}

// Saved rates of the evolved fields (the real particles'); a, de/dt and drho/dt are the
// driver's (Integrator::reads_last_rates()).
inline void save_rates(ParticleSet& ps, const Rates& r, const std::string& prefix) {
  const std::size_t n = ps.n_real;
  for (const auto& name : evolved_fields(ps)) {
    auto& saved = ps.field(saved_rate_name(prefix, name)).data;
    const auto& rate = r.fields.at(name);
    std::copy(rate.begin(),
              rate.begin() + static_cast<std::ptrdiff_t>(
                                 n * static_cast<std::size_t>(ps.field(name).components)),
              saved.begin());
  }
}

inline void register_rate_fields(ParticleSet& ps, const std::string& prefix) {
  for (const auto& name : evolved_fields(ps)) {
    const ExtraField& f = ps.field(name);
    ps.add_field(saved_rate_name(prefix, name), f.components, f.unit + "/s", true, false);
  }
}

// q = q0 + f * rate over the first n particles' values of every evolved field; q0 is the
// field itself when `from` has no entry for it.
inline void advance_fields(ParticleSet& ps, const std::map<std::string, std::vector<double>>& rate,
                           const std::map<std::string, std::vector<double>>& from, double f,
                           std::size_t n) {
  for (const auto& name : evolved_fields(ps)) {
    ExtraField& fl = ps.field(name);
    const std::size_t m = n * static_cast<std::size_t>(fl.components);
    const double* r = rate.at(name).data();
    const auto it = from.find(name);
    const double* q0 = it == from.end() ? fl.data.data() : it->second.data();
    double* q = fl.data.data();
    // An axpy: threads pay only for large sets (a team per field and step costs more than
    // the loop on a small one).
#pragma omp parallel for schedule(static) if (m > 65536)
    for (std::size_t k = 0; k < m; ++k) q[k] = q0[k] + f * r[k];
  }
}

// Copies of the first n particles' values of every evolved field.
inline void copy_fields(const ParticleSet& ps, std::map<std::string, std::vector<double>>& out,
                        std::size_t n) {
  for (const auto& name : evolved_fields(ps)) {
    const ExtraField& fl = ps.field(name);
    const auto m = static_cast<std::ptrdiff_t>(n * static_cast<std::size_t>(fl.components));
    out[name].assign(fl.data.begin(), fl.data.begin() + m);
  }
}

}  // namespace armando::integrators
