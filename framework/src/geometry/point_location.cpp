#include "armando/geometry/point_location.hpp"

// CGAL's AABB traversal keeps a boost::optional that GCC 12 wrongly thinks may be used
// uninitialised; silence that one warning for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <vector>

namespace armando::geometry {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

struct TetItem {
  K::Tetrahedron_3 tet;
  std::size_t id;
};

// AABB tree primitive: one tetrahedron, referred to by pointer (the items outlive the tree).
struct TetPrimitive {
  using Id = std::size_t;
  using Point = K::Point_3;
  using Datum = K::Tetrahedron_3;

  TetPrimitive() = default;
  explicit TetPrimitive(std::vector<TetItem>::const_iterator it) : item(&*it) {}

  const Datum& datum() const { return item->tet; }
  Id id() const { return item->id; }
  Point reference_point() const { return item->tet.vertex(0); }

  const TetItem* item = nullptr;
};

using Traits = CGAL::AABB_traits<K, TetPrimitive>;

}  // namespace

struct TetLocator::Tree {
  std::vector<TetItem> items;
  CGAL::AABB_tree<Traits> tree;
};

TetLocator::TetLocator(const Mesh& mesh) : tree_(std::make_unique<Tree>()) {
  auto point = [&](Index k) {
    const Vec3& x = mesh.nodes[k];
    return K::Point_3(x[0], x[1], x[2]);
  };
  tree_->items.reserve(mesh.tets.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto& n = mesh.tets[t];
    tree_->items.push_back(
        {K::Tetrahedron_3(point(n[0]), point(n[1]), point(n[2]), point(n[3])), t});
  }
  tree_->tree.insert(tree_->items.cbegin(), tree_->items.cend());
  tree_->tree.build();
}

TetLocator::~TetLocator() = default;

std::optional<std::size_t> TetLocator::locate(const Vec3& x) const {
  if (tree_->items.empty()) return std::nullopt;
  const auto hit = tree_->tree.any_intersected_primitive(K::Point_3(x[0], x[1], x[2]));
  if (!hit) return std::nullopt;
  return *hit;
}

}  // namespace armando::geometry

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
