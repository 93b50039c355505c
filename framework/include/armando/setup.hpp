// Initial particles from a case's `particles:` regions: lattices filling boxes, cylinders and
// spheres (unions of them), particle files, meshes; with initial fields per region.
#pragma once

#include <memory>
#include <vector>

#include "armando/case.hpp"
#include "armando/eos.hpp"
#include "armando/particles.hpp"

namespace armando {

// `eos` by material index (for rho0 when a region gives no density).
ParticleSet make_particles(const Case& c, const std::vector<std::shared_ptr<Eos>>& eos);

}  // namespace armando
