#include "armando/temperature.hpp"

#include <cstddef>

namespace armando {

bool has_temperature(const std::vector<MaterialChoice>& materials) {
  for (const auto& m : materials)
    if (m.props.real("specific_heat") > 0) return true;
  return false;
}

void add_temperature_fields(ParticleSet& ps) {
  ps.add_field("temperature", 1, "K", false, true);
  ps.add_field("temperature_rise", 1, "K", false, true);
}

void fill_temperature(ParticleSet& ps, const std::vector<MaterialChoice>& materials,
                      const std::vector<const Eos*>& eos) {
  auto& T = ps.field("temperature").data;
  auto& rise = ps.field("temperature_rise").data;
  const std::size_t n = ps.n_real;
  std::vector<std::vector<Index>> by_material(materials.size());
  for (std::size_t i = 0; i < n; ++i)
    by_material[static_cast<std::size_t>(ps.material[i])].push_back(static_cast<Index>(i));
  // e_ref lives in `rise` until it is replaced by the rise itself.
  for (std::size_t mi = 0; mi < materials.size(); ++mi) {
    const auto& idx = by_material[mi];
    const double cv = materials[mi].props.real("specific_heat");
    const double t0 = materials[mi].props.real("t0");
    if (!(cv > 0)) {
      for (const Index i : idx) T[i] = rise[i] = 0.0;
      continue;
    }
    eos[mi]->reference_energy(idx, ps.rho.data(), cv * t0, rise.data());
    for (const Index i : idx) {
      rise[i] = (ps.e[i] - rise[i]) / cv;
      T[i] = t0 + rise[i];
    }
  }
}

}  // namespace armando
