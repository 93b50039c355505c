// Temperature of the particles, for output: T = t0 + (e - e_ref(rho)) / c_v per material, with
// t0 the material's reference temperature, c_v its specific heat, and e_ref the reference
// state's energy that its EOS states (Eos::reference_energy: the isentrope through
// (rho0, e = 0) for the condensed-matter models, so reversible compression is not counted as
// heating; c_v t0 for the ideal gas, whose T is e/c_v). temperature_rise = T - t0.
#pragma once

#include <vector>

#include "armando/case.hpp"
#include "armando/eos.hpp"
#include "armando/particles.hpp"

namespace armando {

// True when some material has a specific heat, i.e. the temperature fields mean something.
bool has_temperature(const std::vector<MaterialChoice>& materials);
// Register the output fields "temperature" and "temperature_rise" (K).
void add_temperature_fields(ParticleSet& ps);
// Fill them for the real particles; a material without specific_heat gets 0 in both.
void fill_temperature(ParticleSet& ps, const std::vector<MaterialChoice>& materials,
                      const std::vector<const Eos*>& eos);

}  // namespace armando
