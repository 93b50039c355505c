#include "armando/probes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "armando/io/csv_series.hpp"
#include "armando/parallel_errors.hpp"

namespace armando {

namespace {

// Particles binned in cubes of the largest kernel reach, sorted by cube, so a point visits
// the 3^dim cubes around it instead of every particle.
class Bins {
 public:
  Bins(const ParticleSet& ps, const std::vector<Index>& idx, double reach) {
    cell_ = reach > 0 ? reach : 1.0;
    for (Index i : idx)
      entries_.push_back({key(cell_of(ps.x[0][i]), cell_of(ps.x[1][i]), cell_of(ps.x[2][i])), i});
    std::sort(entries_.begin(), entries_.end());
  }
  template <class F>
  void around(const Point3& x, int dim, F&& f) const {
    const long c[3] = {cell_of(x[0]), cell_of(x[1]), cell_of(x[2])};
    const long r[3] = {1, dim >= 2 ? 1 : 0, dim >= 3 ? 1 : 0};
    for (long a = -r[0]; a <= r[0]; ++a)
      for (long b = -r[1]; b <= r[1]; ++b)
        for (long d = -r[2]; d <= r[2]; ++d) {
          const std::uint64_t k = key(c[0] + a, c[1] + b, c[2] + d);
          auto it = std::lower_bound(entries_.begin(), entries_.end(), Entry{k, 0});
          for (; it != entries_.end() && it->key == k; ++it) f(it->i);
        }
  }

 private:
  struct Entry {
    std::uint64_t key;
    Index i;
    bool operator<(const Entry& o) const { return key < o.key || (key == o.key && i < o.i); }
  };
  long cell_of(double x) const { return static_cast<long>(std::floor(x / cell_)); }
  // 21 bits per axis (cells wrap beyond +-1e6, which only merges far-apart cubes: the
  // distance test below stays exact).
  static std::uint64_t key(long a, long b, long c) {
    const auto m = [](long v) { return static_cast<std::uint64_t>(v) & 0x1fffffu; };
    return (m(a) << 42) | (m(b) << 21) | m(c);
  }
  double cell_ = 1.0;
  std::vector<Entry> entries_;
};

}  // namespace

std::vector<ProbeSample> sample_probes(const ParticleSet& ps, const KernelTable& kernel,
                                       const std::vector<Point3>& points) {
  std::vector<Index> idx;
  for (std::size_t i = 0; i < ps.n_real; ++i)
    if (ps.kind[i] == Kind::fluid) idx.push_back(static_cast<Index>(i));
  if (idx.empty())
    for (std::size_t i = 0; i < ps.n_real; ++i) idx.push_back(static_cast<Index>(i));
  double hmax = 0;
  for (Index i : idx) hmax = std::max(hmax, ps.h[i]);
  const double reach = kernel.support() * hmax;
  const Bins bins(ps, idx, reach);
  const double* temp = nullptr;
  if (ps.has_field("temperature") && ps.field("temperature").components == 1)
    temp = ps.field("temperature").data.data();
  const double nan = std::numeric_limits<double>::quiet_NaN();

  std::vector<ProbeSample> out(points.size());
  ParallelErrors errors;
#pragma omp parallel for schedule(dynamic, 16)
  for (std::size_t k = 0; k < points.size(); ++k)
    errors.capture(k, [&] {
      const Point3& x = points[k];
      ProbeSample s;
      double sum[7] = {0, 0, 0, 0, 0, 0, 0};
      bins.around(x, ps.dim, [&](Index j) {
        const double dx = x[0] - ps.x[0][j], dy = x[1] - ps.x[1][j], dz = x[2] - ps.x[2][j];
        const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
        if (r >= kernel.support() * ps.h[j]) return;
        double g = 0;
        const double w = ps.m[j] / ps.rho[j] * kernel.eval(r, ps.h[j], g);
        s.weight += w;
        sum[0] += w * ps.rho[j];
        sum[1] += w * ps.p[j];
        for (int d = 0; d < 3; ++d) sum[2 + d] += w * ps.v[d][j];
        sum[5] += w * ps.e[j];
        if (temp) sum[6] += w * temp[j];
      });
      const double f = s.weight > 0 ? 1.0 / s.weight : nan;
      s.rho = sum[0] * f;
      s.p = sum[1] * f;
      for (int d = 0; d < 3; ++d) s.v[d] = sum[2 + d] * f;
      s.e = sum[5] * f;
      s.temperature = temp ? sum[6] * f : nan;
      out[k] = s;
    });
  errors.rethrow();
  return out;
}

std::string probe_header() { return "step,time,point,x,y,z,weight,rho,p,vx,vy,vz,e,temperature"; }

std::string probe_line(long step, double time, std::size_t point, const Point3& x,
                       const ProbeSample& s) {
  std::string l = std::to_string(step);
  l += ',';
  l += csv_number(time);
  l += ',';
  l += std::to_string(point);
  for (double v :
       {x[0], x[1], x[2], s.weight, s.rho, s.p, s.v[0], s.v[1], s.v[2], s.e, s.temperature}) {
    l += ',';
    l += csv_number(v);
  }
  return l + "\n";
}

}  // namespace armando
