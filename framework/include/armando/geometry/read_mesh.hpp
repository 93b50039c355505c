// Reads a mesh file, choosing the reader by extension: .bdf .nas .dat .blk .bulk -> Nastran
// bulk data, .msh -> gmsh 4.1 ASCII. The mesh comes back validated (validate_mesh).
#pragma once

#include <filesystem>

#include "armando/geometry/mesh.hpp"

namespace armando::geometry {

Mesh read_mesh(const std::filesystem::path& file);

}  // namespace armando::geometry
