#include "armando/geometry/surface_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>

#include "armando/error.hpp"
#include "armando/geometry/point_location.hpp"

namespace armando::geometry {

namespace {

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// Largest subdivision of one face; keeps a wild dx from asking for billions of points.
constexpr long kMaxPiecesPerSide = 1L << 14;

// One side (face of a tet, or edge of a 2D face) with the element it belongs to.
template <std::size_t N>
struct SideRef {
  std::array<Index, N> key;  // nodes, sorted
  Index element;
  Index opposite;  // a node of the element not on the side
};

template <std::size_t N>
void sort_sides(std::vector<SideRef<N>>& sides) {
  std::sort(sides.begin(), sides.end(), [](const auto& a, const auto& b) {
    return a.key != b.key ? a.key < b.key : a.element < b.element;
  });
}

// Calls f(first, count) for every run of equal keys.
template <std::size_t N, class F>
void for_each_group(const std::vector<SideRef<N>>& sides, F&& f) {
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i + 1;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    f(i, j - i);
    i = j;
  }
}

std::vector<SideRef<3>> tet_faces(const Mesh& mesh, const std::vector<char>* use = nullptr) {
  std::vector<SideRef<3>> faces;
  faces.reserve(mesh.tets.size() * 4);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    if (use && !(*use)[t]) continue;
    const auto& n = mesh.tets[t];
    for (int f = 0; f < 4; ++f) {
      SideRef<3> s{};
      for (int k = 0, m = 0; k < 4; ++k)
        if (k != f) s.key[m++] = n[k];
      std::sort(s.key.begin(), s.key.end());
      s.element = static_cast<Index>(t);
      s.opposite = n[f];
      faces.push_back(s);
    }
  }
  sort_sides(faces);
  return faces;
}

// The triangles of the 2D faces (quads split; the diagonal is an inner edge).
struct Triangles {
  std::vector<std::array<Index, 3>> nodes;
  std::vector<int> property;
};

Triangles faces_2d(const Mesh& mesh) {
  Triangles t;
  t.nodes = mesh.tris;
  t.property = mesh.tri_property;
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) {
    const auto& n = mesh.quads[q];
    t.nodes.push_back({n[0], n[1], n[2]});
    t.nodes.push_back({n[0], n[2], n[3]});
    t.property.insert(t.property.end(), 2, mesh.quad_property[q]);
  }
  return t;
}

std::vector<SideRef<2>> triangle_edges(const Triangles& tris, int property, bool any_property) {
  std::vector<SideRef<2>> edges;
  for (std::size_t t = 0; t < tris.nodes.size(); ++t) {
    if (!any_property && tris.property[t] != property) continue;
    const auto& n = tris.nodes[t];
    for (int e = 0; e < 3; ++e) {
      SideRef<2> s{};
      s.key = {n[(e + 1) % 3], n[(e + 2) % 3]};
      std::sort(s.key.begin(), s.key.end());
      s.element = static_cast<Index>(t);
      s.opposite = n[e];
      edges.push_back(s);
    }
  }
  sort_sides(edges);
  return edges;
}

class Sampler {
 public:
  Sampler(const Mesh& mesh, double dx, std::vector<std::string>* warnings)
      : mesh_(mesh), dx_(dx), warnings_(warnings) {}

  SurfaceSamples out;

  // Triangle (a, b, c) with (b - a) x (c - a) pointing outward.
  void triangle(const std::array<Index, 3>& f) {
    const Vec3& a = mesh_.nodes[f[0]];
    const Vec3 ab = sub(mesh_.nodes[f[1]], a), ac = sub(mesh_.nodes[f[2]], a);
    const Vec3 c = cross(ab, ac);
    const double len = norm(c);
    if (!(len > 0)) return;
    const Vec3 n{c[0] / len, c[1] / len, c[2] / len};
    const long pieces = std::clamp(std::lround(std::sqrt(0.5 * len) / dx_), 1L, kMaxPiecesPerSide);
    const double inv = 1.0 / static_cast<double>(pieces);
    auto put = [&](double u, double v) {
      out.x.push_back({a[0] + u * ab[0] + v * ac[0], a[1] + u * ab[1] + v * ac[1],
                       a[2] + u * ab[2] + v * ac[2]});
      out.normal.push_back(n);
    };
    for (long i = 0; i < pieces; ++i)
      for (long j = 0; i + j < pieces; ++j) {
        put((i + 1.0 / 3) * inv, (j + 1.0 / 3) * inv);
        if (i + j + 2 <= pieces) put((i + 2.0 / 3) * inv, (j + 2.0 / 3) * inv);
      }
  }

  // Edge (a, b) of a 2D face whose other node is `inner`.
  void edge(Index ia, Index ib, Index inner) {
    const Vec3 a{mesh_.nodes[ia][0], mesh_.nodes[ia][1], 0};
    const Vec3 e{mesh_.nodes[ib][0] - a[0], mesh_.nodes[ib][1] - a[1], 0};
    const double len = std::hypot(e[0], e[1]);
    if (!(len > 0)) return;
    Vec3 n{e[1] / len, -e[0] / len, 0};
    const Vec3 d{mesh_.nodes[inner][0] - a[0], mesh_.nodes[inner][1] - a[1], 0};
    if (dot(n, d) > 0) n = {-n[0], -n[1], 0};
    const long pieces = std::clamp(std::lround(len / dx_), 1L, kMaxPiecesPerSide);
    for (long k = 0; k < pieces; ++k) {
      const double s = (k + 0.5) / static_cast<double>(pieces);
      out.x.push_back({a[0] + s * e[0], a[1] + s * e[1], 0});
      out.normal.push_back(n);
    }
  }

  // Face (key order) wound away from `inner`.
  std::array<Index, 3> outward(std::array<Index, 3> f, Index inner) const {
    const Vec3& a = mesh_.nodes[f[0]];
    const Vec3 c = cross(sub(mesh_.nodes[f[1]], a), sub(mesh_.nodes[f[2]], a));
    if (dot(c, sub(mesh_.nodes[inner], a)) > 0) std::swap(f[1], f[2]);
    return f;
  }

  // A surface card's triangle: outward from the tetrahedron it bounds, else by probing.
  void card_triangle(std::array<Index, 3> f, const std::vector<SideRef<3>>& faces) {
    SideRef<3> probe{};
    probe.key = f;
    std::sort(probe.key.begin(), probe.key.end());
    const auto range =
        std::equal_range(faces.begin(), faces.end(), probe,
                         [](const SideRef<3>& a, const SideRef<3>& b) { return a.key < b.key; });
    const auto count = range.second - range.first;
    if (count == 1) {
      triangle(outward(f, range.first->opposite));
      return;
    }
    if (count >= 2) {
      ++inner_cards_;  // a face inside the volume: no outside to point to; keep its winding
      triangle(f);
      return;
    }
    if (!mesh_.tets.empty() && !locator_) locator_ = std::make_unique<TetLocator>(mesh_);
    const Vec3& a = mesh_.nodes[f[0]];
    const Vec3 c = cross(sub(mesh_.nodes[f[1]], a), sub(mesh_.nodes[f[2]], a));
    const double len = norm(c);
    if (locator_ && len > 0) {
      Vec3 centre{};
      for (Index k : f)
        for (int d = 0; d < 3; ++d) centre[d] += mesh_.nodes[k][d] / 3;
      const double step = 1e-3 * std::sqrt(0.5 * len);
      auto at = [&](double s) {
        return Vec3{centre[0] + s * c[0] / len, centre[1] + s * c[1] / len,
                    centre[2] + s * c[2] / len};
      };
      const bool front = locator_->contains(at(step)), back = locator_->contains(at(-step));
      if (front && !back) std::swap(f[1], f[2]);
      if (front == back) ++unoriented_cards_;
    } else {
      ++unoriented_cards_;
    }
    triangle(f);
  }

  void report() const {
    if (!warnings_) return;
    if (inner_cards_)
      warnings_->push_back(std::to_string(inner_cards_) +
                           " surface triangles lie inside the volume; their normals follow "
                           "the card's node order");
    if (unoriented_cards_)
      warnings_->push_back(std::to_string(unoriented_cards_) +
                           " surface triangles touch no tetrahedron; their normals follow the "
                           "card's node order");
  }

 private:
  const Mesh& mesh_;
  double dx_;
  std::vector<std::string>* warnings_;
  std::unique_ptr<TetLocator> locator_;
  std::size_t inner_cards_ = 0, unoriented_cards_ = 0;
};

std::string id_list(const std::vector<int>& ids) {
  const std::set<int> unique(ids.begin(), ids.end());
  std::string s;
  for (int id : unique) s += (s.empty() ? "" : ", ") + std::to_string(id);
  return s.empty() ? "none" : s;
}

[[noreturn]] void unknown_id(const Mesh& mesh, int id, const std::vector<int>& surface_ids,
                             const std::vector<int>& part_ids) {
  throw InputError(SourceLocation{mesh.source, 0, 0},
                   "no surface or part has property id " + std::to_string(id) + "; surface ids: " +
                       id_list(surface_ids) + "; part ids: " + id_list(part_ids));
}

void sample_3d(const Mesh& mesh, const SurfaceSelection& sel, Sampler& s) {
  const auto faces = tet_faces(mesh);
  if (sel.all)
    for_each_group(faces, [&](std::size_t i, std::size_t n) {
      if (n == 1) s.triangle(s.outward(faces[i].key, faces[i].opposite));
    });
  for (int id : sel.ids) {
    bool found = false;
    for (std::size_t t = 0; t < mesh.tris.size(); ++t)
      if (mesh.tri_property[t] == id) {
        found = true;
        s.card_triangle(mesh.tris[t], faces);
      }
    for (std::size_t q = 0; q < mesh.quads.size(); ++q)
      if (mesh.quad_property[q] == id) {
        found = true;
        const auto& n = mesh.quads[q];
        s.card_triangle({n[0], n[1], n[2]}, faces);
        s.card_triangle({n[0], n[2], n[3]}, faces);
      }
    if (found) continue;
    std::vector<char> in_part(mesh.tets.size(), 0);
    for (std::size_t t = 0; t < mesh.tets.size(); ++t)
      if (mesh.tet_property[t] == id) in_part[t] = found = true;
    if (!found) {
      std::vector<int> surface_ids = mesh.tri_property;
      surface_ids.insert(surface_ids.end(), mesh.quad_property.begin(), mesh.quad_property.end());
      unknown_id(mesh, id, surface_ids, mesh.tet_property);
    }
    const auto part = tet_faces(mesh, &in_part);
    for_each_group(part, [&](std::size_t i, std::size_t n) {
      if (n == 1) s.triangle(s.outward(part[i].key, part[i].opposite));
    });
  }
}

void sample_2d(const Mesh& mesh, const SurfaceSelection& sel, Sampler& s) {
  const Triangles tris = faces_2d(mesh);
  auto boundary = [&](const std::vector<SideRef<2>>& edges) {
    for_each_group(edges, [&](std::size_t i, std::size_t n) {
      if (n == 1) s.edge(edges[i].key[0], edges[i].key[1], edges[i].opposite);
    });
  };
  if (sel.all) boundary(triangle_edges(tris, 0, true));
  for (int id : sel.ids) {
    if (std::find(tris.property.begin(), tris.property.end(), id) == tris.property.end())
      unknown_id(mesh, id, {}, tris.property);
    boundary(triangle_edges(tris, id, false));
  }
}

}  // namespace

std::vector<std::array<Index, 3>> boundary_faces(const Mesh& mesh) {
  std::vector<std::array<Index, 3>> out;
  Sampler s(mesh, 1.0, nullptr);
  const auto faces = tet_faces(mesh);
  for_each_group(faces, [&](std::size_t i, std::size_t n) {
    if (n == 1) out.push_back(s.outward(faces[i].key, faces[i].opposite));
  });
  return out;
}

SurfaceSamples sample_surfaces(const Mesh& mesh, const SurfaceSelection& selection, double dx,
                               std::vector<std::string>* warnings) {
  if (!(dx > 0) || !std::isfinite(dx))
    throw InputError("surface spacing dx must be a positive number");
  Sampler s(mesh, dx, warnings);
  if (selection.empty()) return {};
  if (mesh.dim() == 3)
    sample_3d(mesh, selection, s);
  else
    sample_2d(mesh, selection, s);
  s.report();
  return std::move(s.out);
}

}  // namespace armando::geometry
