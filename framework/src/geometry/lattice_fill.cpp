// Lattice points inside a mesh: per element, a scan of its bounding box with exact
// orientation tests (CGAL Epick filtered predicates).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "armando/error.hpp"
#include "armando/geometry/lattice.hpp"

namespace armando::geometry {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
using P2 = K::Point_2;

int sign(CGAL::Sign s) { return static_cast<int>(s); }

// A face (3D) or edge (2D) of one element, seen from that element.
template <class Point>
struct Side {
  std::array<Point, 3> v;  // the face's nodes sorted by node index (edges use two)
  int inside = 0;          // orientation sign of the element's interior
  bool keep_on = false;    // a point exactly on the side belongs to this element
};

// Sign of the first non-zero component of n = (b - a) x (c - a), computed exactly from the
// 2D orientations of the face projected on the yz, zx and xy planes.
int lex_normal_sign(const P3& a, const P3& b, const P3& c) {
  const int nx = sign(CGAL::orientation(P2(a.y(), a.z()), P2(b.y(), b.z()), P2(c.y(), c.z())));
  if (nx != 0) return nx;
  const int ny = sign(CGAL::orientation(P2(a.z(), a.x()), P2(b.z(), b.x()), P2(c.z(), c.x())));
  if (ny != 0) return ny;
  return sign(CGAL::orientation(P2(a.x(), a.y()), P2(b.x(), b.y()), P2(c.x(), c.y())));
}

// Left normal of b - a is (-(b - a)_y, (b - a)_x); the sign of its first non-zero component.
int lex_normal_sign(const P2& a, const P2& b) {
  const int nx = sign(CGAL::compare(a.y(), b.y()));
  if (nx != 0) return nx;
  return sign(CGAL::compare(b.x(), a.x()));
}

struct Range {
  std::int64_t lo = 0, hi = -1;
};

// Lattice indices along one axis that can lie in [a, b] (one extra each side: the exact
// test decides).
Range axis_range(double a, double b, const Lattice& lat, int axis) {
  const double o = lat.origin[axis];
  Range r;
  r.lo = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::ceil((a - o) / lat.dx)) - 1);
  r.hi = std::min<std::int64_t>(lat.count[axis] - 1,
                                static_cast<std::int64_t>(std::floor((b - o) / lat.dx)) + 1);
  return r;
}

template <class Point, std::size_t N>
Range bbox_range(const std::array<Point, N>& p, const Lattice& lat, int axis) {
  double a = p[0][axis], b = p[0][axis];
  for (const auto& q : p) {
    a = std::min(a, q[axis]);
    b = std::max(b, q[axis]);
  }
  return axis_range(a, b, lat, axis);
}

// Only the planes [planes.lo, planes.hi] across the slowest axis.
void fill_tet(const Mesh& mesh, const std::array<Index, 4>& t, const Lattice& lat,
              const Range& planes, std::vector<std::uint64_t>& out) {
  std::array<P3, 4> p;
  for (int k = 0; k < 4; ++k) {
    const Vec3& x = mesh.nodes[t[k]];
    p[k] = P3(x[0], x[1], x[2]);
  }
  Range rk = bbox_range(p, lat, 2);
  rk.lo = std::max(rk.lo, planes.lo);
  rk.hi = std::min(rk.hi, planes.hi);
  if (rk.hi < rk.lo) return;
  std::array<Side<P3>, 4> side;
  for (int f = 0; f < 4; ++f) {
    std::array<Index, 3> n{};
    for (int k = 0, m = 0; k < 4; ++k)
      if (k != f) n[m++] = static_cast<Index>(k);
    std::sort(n.begin(), n.end(), [&](Index a, Index b) { return t[a] < t[b]; });
    Side<P3>& s = side[f];
    for (int m = 0; m < 3; ++m) s.v[m] = p[n[m]];
    s.inside = sign(CGAL::orientation(s.v[0], s.v[1], s.v[2], p[f]));
    if (s.inside == 0) return;  // flat: validate_mesh refuses these; nothing inside anyway
    s.keep_on = s.inside * lex_normal_sign(s.v[0], s.v[1], s.v[2]) > 0;
  }
  const Range ri = bbox_range(p, lat, 0), rj = bbox_range(p, lat, 1);
  const auto n0 = static_cast<std::uint64_t>(lat.count[0]);
  const auto n1 = static_cast<std::uint64_t>(lat.count[1]);
  for (std::int64_t k = rk.lo; k <= rk.hi; ++k)
    for (std::int64_t j = rj.lo; j <= rj.hi; ++j)
      for (std::int64_t i = ri.lo; i <= ri.hi; ++i) {
        const Vec3 x = lat.point(i, j, k);
        const P3 q(x[0], x[1], x[2]);
        bool in = true;
        for (const auto& s : side) {
          const int o = sign(CGAL::orientation(s.v[0], s.v[1], s.v[2], q));
          if (o != s.inside && !(o == 0 && s.keep_on)) {
            in = false;
            break;
          }
        }
        if (in)
          out.push_back(static_cast<std::uint64_t>(i) +
                        n0 * (static_cast<std::uint64_t>(j) + n1 * static_cast<std::uint64_t>(k)));
      }
}

void fill_triangle(const Mesh& mesh, const std::array<Index, 3>& t, const Lattice& lat,
                   const Range& planes, std::vector<std::uint64_t>& out) {
  std::array<P2, 3> p;
  for (int k = 0; k < 3; ++k) p[k] = P2(mesh.nodes[t[k]][0], mesh.nodes[t[k]][1]);
  Range rj = bbox_range(p, lat, 1);
  rj.lo = std::max(rj.lo, planes.lo);
  rj.hi = std::min(rj.hi, planes.hi);
  if (rj.hi < rj.lo) return;
  std::array<Side<P2>, 3> side;
  for (int e = 0; e < 3; ++e) {
    Index a = (e + 1) % 3, b = (e + 2) % 3;
    if (t[b] < t[a]) std::swap(a, b);
    Side<P2>& s = side[e];
    s.v = {p[a], p[b], p[a]};
    s.inside = sign(CGAL::orientation(s.v[0], s.v[1], p[e]));
    if (s.inside == 0) return;
    s.keep_on = s.inside * lex_normal_sign(s.v[0], s.v[1]) > 0;
  }
  const Range ri = bbox_range(p, lat, 0);
  const auto n0 = static_cast<std::uint64_t>(lat.count[0]);
  for (std::int64_t j = rj.lo; j <= rj.hi; ++j)
    for (std::int64_t i = ri.lo; i <= ri.hi; ++i) {
      const Vec3 x = lat.point(i, j, 0);
      const P2 q(x[0], x[1]);
      bool in = true;
      for (const auto& s : side) {
        const int o = sign(CGAL::orientation(s.v[0], s.v[1], q));
        if (o != s.inside && !(o == 0 && s.keep_on)) {
          in = false;
          break;
        }
      }
      if (in) out.push_back(static_cast<std::uint64_t>(i) + n0 * static_cast<std::uint64_t>(j));
    }
}

// The two triangles of a quad, split along a diagonal that leaves both with positive area.
std::array<std::array<Index, 3>, 2> split_quad(const Mesh& mesh, const std::array<Index, 4>& q) {
  auto xy = [&](Index k) { return P2(mesh.nodes[k][0], mesh.nodes[k][1]); };
  const bool diagonal02 = CGAL::orientation(xy(q[0]), xy(q[1]), xy(q[2])) == CGAL::POSITIVE &&
                          CGAL::orientation(xy(q[0]), xy(q[2]), xy(q[3])) == CGAL::POSITIVE;
  if (diagonal02) return {{{q[0], q[1], q[2]}, {q[0], q[2], q[3]}}};
  return {{{q[1], q[2], q[3]}, {q[1], q[3], q[0]}}};
}

}  // namespace

Lattice make_lattice(const Box& box, double dx, LatticeOffset offset, int dim,
                     std::uint64_t max_points) {
  if (!(dx > 0) || !std::isfinite(dx))
    throw InputError("lattice spacing dx must be a positive number, got " + std::to_string(dx));
  Lattice lat;
  lat.dim = dim;
  lat.dx = dx;
  long double total = 1;
  for (int a = 0; a < 3; ++a) {
    if (a >= dim) {
      lat.origin[a] = 0;
      lat.count[a] = 1;
      continue;
    }
    lat.origin[a] = box.lo[a] + (offset == LatticeOffset::cell ? 0.5 * dx : 0.0);
    const long double span = (static_cast<long double>(box.hi[a]) - lat.origin[a]) / dx;
    const long double n = span < 0 ? 1 : std::floor(span * (1 + 1e-12L)) + 1;
    if (n > 1e12L)
      throw InputError("dx = " + std::to_string(dx) + " is far too small for a mesh box " +
                       std::to_string(box.hi[a] - box.lo[a]) + " long");
    lat.count[a] = static_cast<std::int64_t>(n);
    total *= n;
  }
  if (total > static_cast<long double>(max_points))
    throw InputError("dx = " + std::to_string(dx) + " gives a lattice of " +
                     std::to_string(static_cast<double>(total)) +
                     " points over the mesh box, more than the limit of " +
                     std::to_string(max_points) + "; choose a larger dx (or check --scale)");
  return lat;
}

InsidePoints lattice_points_inside(const Mesh& mesh, const Lattice& lat) {
  return lattice_points_inside(mesh, lat, 0, lat.count[lat.dim == 3 ? 2 : 1]);
}

InsidePoints lattice_points_inside(const Mesh& mesh, const Lattice& lat, std::int64_t plane_lo,
                                   std::int64_t plane_hi) {
  const Range planes{plane_lo, plane_hi - 1};
  std::vector<std::array<Index, 3>> triangles;
  if (lat.dim == 2) {
    triangles = mesh.tris;
    for (const auto& q : mesh.quads)
      for (const auto& t : split_quad(mesh, q)) triangles.push_back(t);
  }
  const auto elements =
      static_cast<std::int64_t>(lat.dim == 3 ? mesh.tets.size() : triangles.size());
  std::vector<std::vector<std::uint64_t>> found;
#pragma omp parallel
  {
#pragma omp single
    found.resize(static_cast<std::size_t>(omp_get_num_threads()));
    std::vector<std::uint64_t>& mine = found[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(dynamic, 16)
    for (std::int64_t e = 0; e < elements; ++e) {
      if (lat.dim == 3)
        fill_tet(mesh, mesh.tets[static_cast<std::size_t>(e)], lat, planes, mine);
      else
        fill_triangle(mesh, triangles[static_cast<std::size_t>(e)], lat, planes, mine);
    }
  }
  InsidePoints result;
  std::size_t total = 0;
  for (const auto& f : found) total += f.size();
  result.index.reserve(total);
  for (auto& f : found) {
    result.index.insert(result.index.end(), f.begin(), f.end());
    std::vector<std::uint64_t>().swap(f);
  }
  std::sort(result.index.begin(), result.index.end());
  const auto last = std::unique(result.index.begin(), result.index.end());
  result.duplicates = static_cast<std::size_t>(result.index.end() - last);
  result.index.erase(last, result.index.end());
  return result;
}

}  // namespace armando::geometry
