// Virtual (boundary) particles on a mesh's surfaces: positions at spacing about dx, each
// with the outward unit normal of its face.
//
// 3D: triangles. "all" takes the boundary faces (faces of only one tetrahedron). An id picks
// the CTRIA3/CQUAD4 cards with that property id; when no surface card has it, the faces of
// the part with that tetrahedron property that no other tetrahedron of the part shares.
// Normals point out of the volume: a face of a tetrahedron is oriented away from the
// tetrahedron's fourth node; a surface card that is no tetrahedron's face is oriented by
// probing both sides of it with the CGAL AABB tree (TetLocator).
// 2D: the same with the edges of the triangles and quads, normals in the plane.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "armando/geometry/mesh.hpp"

namespace armando::geometry {

struct SurfaceSelection {
  bool all = false;      // every boundary face
  std::vector<int> ids;  // property / part ids
  bool empty() const { return !all && ids.empty(); }
};

struct SurfaceSamples {
  std::vector<Vec3> x;       // positions [mesh length unit]; z = 0 in 2D
  std::vector<Vec3> normal;  // outward unit normals; z = 0 in 2D
};

// Boundary faces of the tetrahedra, each wound so that (b - a) x (c - a) points outward.
std::vector<std::array<Index, 3>> boundary_faces(const Mesh& mesh);

// Samples the selected surfaces. On a triangle of area A: n^2 points, n = round(sqrt(A)/dx)
// (at least 1), at the centroids of its n x n sub-triangles, so each point stands for an
// area of about dx^2; on a 2D edge of length L: n = round(L/dx) points at the centres of its
// n pieces. Points never lie on an edge or corner, so neighbouring faces do not duplicate
// them. Throws InputError for an id no surface or part has. Warnings go to `warnings`.
SurfaceSamples sample_surfaces(const Mesh& mesh, const SurfaceSelection& selection, double dx,
                               std::vector<std::string>* warnings = nullptr);

}  // namespace armando::geometry
