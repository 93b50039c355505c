// A region's initial velocity profile: v(x) = v f(s), s = x . axis (the position along a unit
// axis through the origin), f linear between tabulated points (s_k, f_k) and constant beyond
// the ends. For a mode shape (a cantilever's first bending mode) or any measured profile.
#pragma once

#include <cstddef>

#include "armando/case.hpp"
#include "armando/particles.hpp"

namespace armando {

// Multiplies the velocity of particles [first, ps.size()) by f(s) when the region gives
// v_profile_s (InputError at the region's key for a malformed table).
void apply_velocity_profile(const Params& r, int dim, std::size_t first, ParticleSet& ps);

}  // namespace armando
