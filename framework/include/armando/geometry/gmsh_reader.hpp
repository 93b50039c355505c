// gmsh .msh reader, format version 4.1 ASCII (`gmsh x.geo -3 -format msh41`).
//
// Reads $MeshFormat, $Entities (optional), $Nodes and $Elements; other sections are skipped.
// Kept elements: 4-node (type 4) and 10-node (type 11) tetrahedra as their corners, 3-node
// (type 2) and 6-node (type 9) triangles, 4-node (type 3) quadrangles. Lines and points are
// skipped silently; other volume elements are skipped with a warning.
//
// Property id of an element: the first physical tag of its entity when $Entities gives one,
// else the entity tag (what gmsh's BDF export writes as PID).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "armando/geometry/mesh.hpp"

namespace armando::geometry {

// Reads and validates (validate_mesh) a .msh file.
Mesh read_gmsh(const std::filesystem::path& file);

// The same from text in memory; `file_name` is used in messages.
Mesh parse_gmsh(std::string_view text, const std::string& file_name);

}  // namespace armando::geometry
