// Which tetrahedron of a mesh contains a point: a CGAL AABB tree over the tetrahedra with
// exact point-in-tetrahedron tests. Used to orient surface cards that share no face with a
// tetrahedron, and by checks that want an answer independent of the lattice scan.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>

#include "armando/geometry/mesh.hpp"

namespace armando::geometry {

class TetLocator {
 public:
  explicit TetLocator(const Mesh& mesh);  // keeps no reference to `mesh`
  ~TetLocator();
  TetLocator(const TetLocator&) = delete;
  TetLocator& operator=(const TetLocator&) = delete;

  // A tetrahedron containing x (closed: points on faces count), or nullopt.
  std::optional<std::size_t> locate(const Vec3& x) const;
  bool contains(const Vec3& x) const { return locate(x).has_value(); }

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace armando::geometry
