// Regions whose particles come from outside: an HDF5 particle file or a sprayed mesh.
#pragma once

#include <filesystem>
#include <string>

#include "armando/case.hpp"
#include "armando/io/plane_chunks.hpp"
#include "armando/io/row_share.hpp"
#include "armando/particles.hpp"

namespace armando {

// How many particles a region holds, and where the part a rank made starts among them.
struct RegionPart {
  std::size_t count = 0;  // the whole region's
  std::size_t first = 0;  // index in the region of the part's first particle
};

// Append the particles of a `file` or `mesh` region to ps (real particles, before ghosts):
// only the part `share` of them (a rank of a distributed setup). A mesh's lattice points are
// counted by the ranks together when `sum_parts` is set (collective: PlaneChunks).
RegionPart load_external(const std::string& shape, const std::filesystem::path& path,
                         const Params& r, const Case& c, int material, double rho0, ParticleSet& ps,
                         RowShare share = {}, const PlaneChunks::SumParts& sum_parts = {});

}  // namespace armando
