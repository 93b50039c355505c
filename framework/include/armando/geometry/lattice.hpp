// Regular Cartesian lattice over a mesh's bounding box, and the lattice points inside it.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "armando/geometry/mesh.hpp"

namespace armando::geometry {

// cell: points at lo + (k + 1/2) dx (cell centres, the default: N points fill N dx exactly);
// node: points at lo + k dx (on the box's faces).
enum class LatticeOffset { cell, node };

struct Lattice {
  int dim = 3;
  double dx = 0;                        // spacing [mesh length unit]
  Vec3 origin{0, 0, 0};                 // point (0, 0, 0)
  std::array<std::int64_t, 3> count{};  // points per axis (1 on unused axes)

  std::uint64_t size() const {
    return static_cast<std::uint64_t>(count[0]) * static_cast<std::uint64_t>(count[1]) *
           static_cast<std::uint64_t>(count[2]);
  }
  // Position of point (i, j, k); always the same expression, so every caller gets the
  // same doubles.
  Vec3 point(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return {origin[0] + static_cast<double>(i) * dx, origin[1] + static_cast<double>(j) * dx,
            dim == 3 ? origin[2] + static_cast<double>(k) * dx : 0.0};
  }
  // Linear index i + n0 (j + n1 k): x varies fastest.
  Vec3 point(std::uint64_t linear) const {
    const auto n0 = static_cast<std::uint64_t>(count[0]);
    const auto n1 = static_cast<std::uint64_t>(count[1]);
    return point(static_cast<std::int64_t>(linear % n0),
                 static_cast<std::int64_t>((linear / n0) % n1),
                 static_cast<std::int64_t>(linear / (n0 * n1)));
  }
};

// Lattice covering `box` (in 2D the xy part) at spacing dx. Throws InputError for a
// spacing that is not positive or would give more than `max_points` lattice points.
Lattice make_lattice(const Box& box, double dx, LatticeOffset offset, int dim,
                     std::uint64_t max_points = std::uint64_t{1} << 36);

struct InsidePoints {
  std::vector<std::uint64_t> index;  // ascending linear lattice indices
  std::size_t duplicates = 0;        // points claimed by two elements (overlapping mesh)
};

// The lattice points inside the mesh's tetrahedra (3D) or faces (2D). Each element visits
// only the lattice points of its own bounding box and tests them with CGAL's exact
// orientation predicates, so the work is O(points), never points x elements. A point on a
// face shared by two elements belongs to exactly one of them: the one the face's normal,
// taken lexicographically positive (first non-zero component > 0), points into. On the
// outer boundary the same rule keeps the points of faces looking towards +x (+y, +z) and
// drops the opposite ones, so a node-aligned lattice fills a box with N^3 points, not
// (N+1)^3.
InsidePoints lattice_points_inside(const Mesh& mesh, const Lattice& lattice);
// The same for the planes [plane_lo, plane_hi) across the lattice's slowest axis (z in 3D,
// y in 2D) only: the points of those planes that the whole call finds, and their duplicates.
InsidePoints lattice_points_inside(const Mesh& mesh, const Lattice& lattice, std::int64_t plane_lo,
                                   std::int64_t plane_hi);

}  // namespace armando::geometry
