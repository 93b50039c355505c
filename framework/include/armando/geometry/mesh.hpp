// Mesh: nodes and elements read from a mesher's file (Nastran bulk data, gmsh .msh), kept in
// the file's own length unit until scale_mesh() converts them (e.g. 0.01 for cm -> m).
//
// Only what spraying needs is kept: linear tetrahedra (corner nodes of 10-node ones),
// triangles and quadrilaterals, each with its property id (Nastran PID, gmsh physical tag)
// so surfaces and parts can be chosen by id, and each with the element id and source line
// so later checks can name the card.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "armando/error.hpp"
#include "armando/particles.hpp"

namespace armando::geometry {

using Vec3 = std::array<double, 3>;

// Where an element came from: the id the file gave it and the line of its card.
struct ElementOrigin {
  std::uint64_t id = 0;
  int line = 0;
  int file = 0;  // 0: Mesh::source; k > 0: Mesh::included_files[k - 1]
};

struct Mesh {
  std::string source;                       // file name, used in messages
  std::vector<std::string> included_files;  // files the source INCLUDEs

  std::vector<Vec3> nodes;             // positions [mesh length unit]
  std::vector<std::uint64_t> node_id;  // id the file gave each node (GRID ID, gmsh node tag)

  std::vector<std::array<Index, 4>> tets;  // corner nodes; positively oriented after validate
  std::vector<int> tet_property;
  std::vector<ElementOrigin> tet_origin;

  std::vector<std::array<Index, 3>> tris;
  std::vector<int> tri_property;
  std::vector<ElementOrigin> tri_origin;

  std::vector<std::array<Index, 4>> quads;
  std::vector<int> quad_property;
  std::vector<ElementOrigin> quad_origin;

  // Words naming the element kinds in messages ("CTETRA 17" or "tetrahedron 17").
  std::string tet_word = "CTETRA";
  std::string tri_word = "CTRIA3";
  std::string quad_word = "CQUAD4";

  std::size_t inverted_tets = 0;      // tetrahedra (or 2D faces) found inverted and re-oriented
  std::vector<std::string> warnings;  // things worth telling the user that are not errors

  // 3 when the mesh has tetrahedra; 2 when it only has triangles/quads (validate_mesh
  // checks that they lie in one plane z = const).
  int dim() const { return tets.empty() ? 2 : 3; }
};

// "file:line" of an element's card.
SourceLocation origin_location(const Mesh& mesh, const ElementOrigin& origin);

struct Box {
  Vec3 lo{0, 0, 0};
  Vec3 hi{0, 0, 0};
};

// Six times the signed volume of tetrahedron (a, b, c, d): positive when d lies on the side
// of (a, b, c) that the right-hand rule points to.
double tet_volume6(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// Bounding box of the nodes used by the sprayed elements (tets in 3D, faces in 2D).
Box bounding_box(const Mesh& mesh);

// Sum of the tetrahedron volumes (3D) or triangle and quad areas (2D) [mesh unit^dim].
double mesh_volume(const Mesh& mesh);

// Multiply every node position by `factor` (> 0).
void scale_mesh(Mesh& mesh, double factor);

// Checks a freshly read mesh: a degenerate (zero volume / zero area) element is an
// InputError naming file, line and card; an inverted one is re-oriented and counted in
// inverted_tets. A 2D mesh must lie in a plane z = const. An empty mesh is an error.
void validate_mesh(Mesh& mesh);

}  // namespace armando::geometry
