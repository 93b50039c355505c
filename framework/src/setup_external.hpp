// Regions whose particles come from outside: an HDF5 particle file or a sprayed mesh.
#pragma once

#include <filesystem>
#include <string>

#include "armando/case.hpp"
#include "armando/particles.hpp"

namespace armando {

// Append the particles of a `file` or `mesh` region to ps (real particles, before ghosts).
void load_external(const std::string& shape, const std::filesystem::path& path, const Params& r,
                   const Case& c, int material, double rho0, ParticleSet& ps);

}  // namespace armando
