// A region that starts in hydrostatic balance (`hydrostatic_level`): each particle's density is
// the EOS's at the pressure of the water column above it, so a weakly compressible liquid at
// rest does not first fall and ring (a column started at rho0 swings its floor pressure
// between 0 and 2 rho g H, hardly damped).
#pragma once

#include <cstddef>

#include "armando/eos.hpp"
#include "armando/params.hpp"
#include "armando/particles.hpp"

namespace armando {

// Sets rho of particles [first, last) so that eos.p(rho, e) = eos.p(rho0, e) + rho0 g
// max(0, level - x[axis]) (Newton on rho, the sound speed as the slope; the surface keeps any
// background pressure). InputError at the region's key when the EOS
// has no such density (e.g. a pressure beyond a table).
void set_hydrostatic_density(ParticleSet& ps, std::size_t first, std::size_t last, const Eos& eos,
                             double rho0, double level, double g, int axis, const Params& region);

}  // namespace armando
