#include "reference_bonds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "armando/kernel_correction.hpp"

namespace armando {

bool ReferenceBonds::built_for(const ParticleSet& ps) const {
  if (ids.size() != ps.n_real || start.size() != ps.n_real + 1) return false;
  return std::equal(ids.begin(), ids.end(), ps.id.begin());
}

namespace {

// Members sorted into cells of the largest support, for the one-off search.
struct ReferenceGrid {
  double lo[3] = {0, 0, 0};
  double cell = 1.0;
  long n[3] = {1, 1, 1};
  std::vector<std::pair<std::uint64_t, Index>> sorted;  // (cell key, particle)

  long coord(const double* X, int d) const {
    return static_cast<long>(std::floor((X[d] - lo[d]) / cell));
  }
  std::uint64_t key(const long (&c)[3]) const {
    return static_cast<std::uint64_t>(c[0]) +
           static_cast<std::uint64_t>(n[0]) *
               (static_cast<std::uint64_t>(c[1]) +
                static_cast<std::uint64_t>(n[1]) * static_cast<std::uint64_t>(c[2]));
  }
};

ReferenceGrid make_grid(const std::vector<Index>& members, const double* X0, const double* h0,
                        int dim, double kappa) {
  ReferenceGrid g;
  double hi[3] = {0, 0, 0}, h_max = 0.0;
  for (int d = 0; d < 3; ++d) {
    g.lo[d] = std::numeric_limits<double>::infinity();
    hi[d] = -g.lo[d];
  }
  for (Index i : members) {
    for (int d = 0; d < dim; ++d) {
      g.lo[d] = std::min(g.lo[d], X0[3 * i + d]);
      hi[d] = std::max(hi[d], X0[3 * i + d]);
    }
    h_max = std::max(h_max, h0[i]);
  }
  for (int d = dim; d < 3; ++d) g.lo[d] = hi[d] = 0.0;
  g.cell = kappa * h_max > 0 ? kappa * h_max : 1.0;
  for (int d = 0; d < dim; ++d) g.n[d] = static_cast<long>((hi[d] - g.lo[d]) / g.cell) + 1;
  g.sorted.reserve(members.size());
  for (Index i : members) {
    long c[3] = {0, 0, 0};
    for (int d = 0; d < dim; ++d) c[d] = std::clamp(g.coord(&X0[3 * i], d), 0L, g.n[d] - 1);
    g.sorted.emplace_back(g.key(c), i);
  }
  std::sort(g.sorted.begin(), g.sorted.end());
  return g;
}

}  // namespace

ReferenceBonds build_reference_bonds(const ParticleSet& ps, const KernelTable& kernel, int dim,
                                     const std::vector<std::uint8_t>& member, const double* X0,
                                     const double* V0, const double* h0) {
  const std::size_t n = ps.n_real;
  const double kappa = kernel.support();
  ReferenceBonds b;
  b.ids.assign(ps.id.begin(), ps.id.begin() + static_cast<std::ptrdiff_t>(n));
  std::vector<Index> members;
  for (std::size_t i = 0; i < n; ++i)
    if (member[i]) members.push_back(static_cast<Index>(i));
  const ReferenceGrid grid = make_grid(members, X0, h0, dim, kappa);

  // Each member's neighbours, sorted by index: the order the sums take.
  std::vector<std::vector<Index>> near(n);
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t m = 0; m < members.size(); ++m) {
    const Index i = members[m];
    const double* Xi = &X0[3 * i];
    long c[3] = {0, 0, 0};
    for (int d = 0; d < dim; ++d) c[d] = std::clamp(grid.coord(Xi, d), 0L, grid.n[d] - 1);
    const long span[3] = {1, dim > 1 ? 1L : 0L, dim > 2 ? 1L : 0L};
    auto& out = near[i];
    for (long dz = -span[2]; dz <= span[2]; ++dz)
      for (long dy = -span[1]; dy <= span[1]; ++dy)
        for (long dx = -span[0]; dx <= span[0]; ++dx) {
          const long q[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
          bool inside = true;
          for (int d = 0; d < dim; ++d) inside = inside && q[d] >= 0 && q[d] < grid.n[d];
          if (!inside) continue;
          const std::uint64_t key = grid.key(q);
          auto it = std::lower_bound(grid.sorted.begin(), grid.sorted.end(),
                                     std::make_pair(key, Index{0}));
          for (; it != grid.sorted.end() && it->first == key; ++it) {
            const Index j = it->second;
            if (j == i || ps.material[j] != ps.material[i]) continue;
            double r2 = 0.0;
            for (int d = 0; d < dim; ++d) {
              const double s = Xi[d] - X0[3 * j + d];
              r2 += s * s;
            }
            const double reach = kappa * 0.5 * (h0[i] + h0[j]);
            if (r2 < reach * reach) out.push_back(j);
          }
        }
    std::sort(out.begin(), out.end());
  }

  b.start.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    b.start[i + 1] = b.start[i] + static_cast<std::uint32_t>(near[i].size());
  const std::size_t bonds = b.start[n];
  b.j.resize(bonds);
  b.reverse.resize(bonds);
  b.w.resize(bonds);
  b.g.resize(3 * bonds);
  std::size_t singular = 0;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : singular)
  for (std::size_t i = 0; i < n; ++i) {
    const auto& list = near[i];
    const std::size_t k0 = b.start[i];
    const double* Xi = &X0[3 * i];
    double A[9] = {};  // sum_j V0_j grad_i W0_ij (X0_j - X0_i)^T
    for (std::size_t q = 0; q < list.size(); ++q) {
      const Index j = list[q];
      const std::size_t k = k0 + q;
      double d[3], r2 = 0.0;
      for (int a = 0; a < 3; ++a) {
        d[a] = Xi[a] - X0[3 * j + a];
        r2 += d[a] * d[a];
      }
      double gf = 0.0;
      b.j[k] = j;
      b.w[k] = kernel.eval(std::sqrt(r2), 0.5 * (h0[i] + h0[j]), gf);
      for (int a = 0; a < 3; ++a) b.g[3 * k + a] = d[a] * gf;  // grad_i W0_ij, for now
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) A[3 * a + c] -= V0[j] * b.g[3 * k + a] * d[c];
      // The reverse bond: i in j's sorted list (the relation is symmetric).
      const auto& back = near[j];
      b.reverse[k] = b.start[j] + static_cast<std::uint32_t>(
                                      std::lower_bound(back.begin(), back.end(), i) - back.begin());
    }
    if (list.empty()) continue;
    double L[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    if (!invert_in_dim(A, dim, L)) ++singular;
    for (std::size_t k = k0; k < k0 + list.size(); ++k) {
      const double g[3] = {b.g[3 * k], b.g[3 * k + 1], b.g[3 * k + 2]};
      for (int a = 0; a < 3; ++a) b.g[3 * k + a] = L[a][0] * g[0] + L[a][1] * g[1] + L[a][2] * g[2];
    }
  }
  b.singular = singular;
  return b;
}

}  // namespace armando
