#include "armando/geometry/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "armando/error.hpp"

namespace armando::geometry {

namespace {

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

double norm_inf(const Vec3& a) {
  return std::max({std::abs(a[0]), std::abs(a[1]), std::abs(a[2])});
}

// Twice the signed area of (a, b, c) projected on the xy plane.
double area2_xy(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

// Relative size below which a volume or area counts as zero: well above rounding of the
// 6-digit coordinates meshers write, far below any element a mesher would make.
constexpr double kDegenerate = 1e-10;

template <class Nodes>
double longest_edge(const Mesh& mesh, const Nodes& n) {
  double l = 0;
  for (std::size_t i = 0; i < n.size(); ++i)
    for (std::size_t j = i + 1; j < n.size(); ++j)
      l = std::max(l, norm_inf(sub(mesh.nodes[n[i]], mesh.nodes[n[j]])));
  return l;
}

SourceLocation where(const Mesh& mesh, const ElementOrigin& o) { return origin_location(mesh, o); }

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

void validate_tets(Mesh& mesh) {
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    auto& n = mesh.tets[t];
    const double v6 =
        tet_volume6(mesh.nodes[n[0]], mesh.nodes[n[1]], mesh.nodes[n[2]], mesh.nodes[n[3]]);
    const double l = longest_edge(mesh, n);
    if (!(std::abs(v6) > kDegenerate * l * l * l))
      throw InputError(where(mesh, mesh.tet_origin[t]),
                       mesh.tet_word + " " + std::to_string(mesh.tet_origin[t].id) +
                           " is degenerate: its four corners lie in one plane (volume " +
                           fmt(v6 / 6) + ")");
    if (v6 < 0) {
      std::swap(n[1], n[2]);
      ++mesh.inverted_tets;
    }
  }
}

// 2D: every face in one plane z = const, counter-clockwise seen from +z.
void validate_faces_2d(Mesh& mesh) {
  if (mesh.tris.empty() && mesh.quads.empty())
    throw InputError(SourceLocation{mesh.source, 0, 0}, "the mesh has no " + mesh.tet_word + ", " +
                                                            mesh.tri_word + " or " +
                                                            mesh.quad_word + " elements to spray");
  const Box box = bounding_box(mesh);
  const double extent = std::max(box.hi[0] - box.lo[0], box.hi[1] - box.lo[1]);
  const double z0 =
      mesh.tris.empty() ? mesh.nodes[mesh.quads[0][0]][2] : mesh.nodes[mesh.tris[0][0]][2];
  auto check_plane = [&](auto& n, const ElementOrigin& o, const std::string& word) {
    for (Index k : n)
      if (std::abs(mesh.nodes[k][2] - z0) > 1e-9 * extent)
        throw InputError(where(mesh, o),
                         word + " " + std::to_string(o.id) + " leaves the plane z = " + fmt(z0) +
                             " of the first element; a mesh without " + mesh.tet_word +
                             " is sprayed in 2D and must lie in one plane z = const");
  };
  auto degenerate = [&](const ElementOrigin& o, const std::string& word, double a2) {
    return InputError(where(mesh, o), word + " " + std::to_string(o.id) +
                                          " is degenerate: its corners lie on one line (area " +
                                          fmt(a2 / 2) + ")");
  };
  for (std::size_t t = 0; t < mesh.tris.size(); ++t) {
    auto& n = mesh.tris[t];
    check_plane(n, mesh.tri_origin[t], mesh.tri_word);
    const double a2 = area2_xy(mesh.nodes[n[0]], mesh.nodes[n[1]], mesh.nodes[n[2]]);
    const double l = longest_edge(mesh, n);
    if (!(std::abs(a2) > kDegenerate * l * l))
      throw degenerate(mesh.tri_origin[t], mesh.tri_word, a2);
    if (a2 < 0) {
      std::swap(n[1], n[2]);
      ++mesh.inverted_tets;
    }
  }
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) {
    auto& n = mesh.quads[q];
    check_plane(n, mesh.quad_origin[q], mesh.quad_word);
    const auto& p = mesh.nodes;
    const double a2 = area2_xy(p[n[0]], p[n[1]], p[n[2]]) + area2_xy(p[n[0]], p[n[2]], p[n[3]]);
    const double l = longest_edge(mesh, n);
    if (!(std::abs(a2) > kDegenerate * l * l))
      throw degenerate(mesh.quad_origin[q], mesh.quad_word, a2);
    if (a2 < 0) {
      std::swap(n[1], n[3]);
      ++mesh.inverted_tets;
    }
  }
}

}  // namespace

SourceLocation origin_location(const Mesh& mesh, const ElementOrigin& origin) {
  const bool included =
      origin.file > 0 && static_cast<std::size_t>(origin.file) <= mesh.included_files.size();
  return SourceLocation{included ? mesh.included_files[origin.file - 1] : mesh.source, origin.line,
                        0};
}

double tet_volume6(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 u = sub(b, a), v = sub(c, a), w = sub(d, a);
  return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
         u[2] * (v[0] * w[1] - v[1] * w[0]);
}

Box bounding_box(const Mesh& mesh) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Box b{{inf, inf, inf}, {-inf, -inf, -inf}};
  auto add = [&](Index k) {
    for (int d = 0; d < 3; ++d) {
      b.lo[d] = std::min(b.lo[d], mesh.nodes[k][d]);
      b.hi[d] = std::max(b.hi[d], mesh.nodes[k][d]);
    }
  };
  if (mesh.dim() == 3) {
    for (const auto& t : mesh.tets)
      for (Index k : t) add(k);
  } else {
    for (const auto& t : mesh.tris)
      for (Index k : t) add(k);
    for (const auto& q : mesh.quads)
      for (Index k : q) add(k);
  }
  if (b.lo[0] > b.hi[0]) return Box{};
  return b;
}

double mesh_volume(const Mesh& mesh) {
  const auto& p = mesh.nodes;
  double v = 0;
  if (mesh.dim() == 3) {
    for (const auto& t : mesh.tets) v += std::abs(tet_volume6(p[t[0]], p[t[1]], p[t[2]], p[t[3]]));
    return v / 6;
  }
  for (const auto& t : mesh.tris) v += std::abs(area2_xy(p[t[0]], p[t[1]], p[t[2]]));
  for (const auto& q : mesh.quads)
    v += std::abs(area2_xy(p[q[0]], p[q[1]], p[q[2]]) + area2_xy(p[q[0]], p[q[2]], p[q[3]]));
  return v / 2;
}

void scale_mesh(Mesh& mesh, double factor) {
  if (!(factor > 0) || !std::isfinite(factor))
    throw InputError("length scale must be a positive number, got " + fmt(factor));
  for (auto& n : mesh.nodes)
    for (double& c : n) c *= factor;
}

void validate_mesh(Mesh& mesh) {
  mesh.inverted_tets = 0;
  if (mesh.dim() == 3)
    validate_tets(mesh);
  else
    validate_faces_2d(mesh);
}

}  // namespace armando::geometry
