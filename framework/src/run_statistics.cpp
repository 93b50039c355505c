#include "armando/run_statistics.hpp"

#include <cmath>
#include <limits>

#include "armando/io/csv_series.hpp"

namespace armando {

namespace {

struct ExtremeAcc {
  StatisticsRow::Extreme x;
  bool any = false;
  void add(double v, std::uint64_t id) {
    if (!any || v < x.min) x.min = v, x.min_id = id;
    if (!any || v > x.max) x.max = v, x.max_id = id;
    any = true;
  }
  StatisticsRow::Extreme get() const {
    if (any) return x;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, 0, 0};
  }
};

}  // namespace

StatisticsRow statistics_of(const ParticleSet& ps,
                            const std::vector<std::shared_ptr<Term>>& terms) {
  StatisticsRow r;
  const std::size_t n = ps.n_real;
  bool any_fluid = false;
  for (std::size_t i = 0; i < n && !any_fluid; ++i) any_fluid = ps.kind[i] == Kind::fluid;
  const double* temp = nullptr;
  if (ps.has_field("temperature") && ps.field("temperature").components == 1)
    temp = ps.field("temperature").data.data();
  ExtremeAcc rho, p, speed, e, t;
  for (std::size_t i = 0; i < n; ++i) {
    const double m = ps.m[i];
    double v2 = 0;
    for (int k = 0; k < 3; ++k) {
      r.momentum[k] += m * ps.v[k][i];
      v2 += ps.v[k][i] * ps.v[k][i];
    }
    r.mass += m;
    r.kinetic += 0.5 * m * v2;
    r.internal += m * ps.e[i];
    if (any_fluid && ps.kind[i] != Kind::fluid) continue;
    const std::uint64_t id = ps.id[i];
    rho.add(ps.rho[i], id);
    p.add(ps.p[i], id);
    speed.add(std::sqrt(v2), id);
    e.add(ps.e[i], id);
    if (temp) t.add(temp[i], id);
  }
  for (const auto& term : terms) r.potential += term->potential_energy(ps);
  r.rho = rho.get();
  r.p = p.get();
  r.speed = speed.get();
  r.e = e.get();
  r.temperature = t.get();
  return r;
}

std::string statistics_header() {
  std::string h =
      "step,time,dt,mass,momentum_x,momentum_y,momentum_z,kinetic,internal,potential,total";
  for (const char* q : {"rho", "p", "speed", "e", "temperature"})
    for (const char* s : {"_min", "_min_id", "_max", "_max_id"}) {
      h += ',';
      h += q;
      h += s;
    }
  h += ",neighbours_min,neighbours_mean,neighbours_max,wall_s,particle_steps_per_s";
  return h;
}

std::string statistics_line(const StatisticsRow& r) {
  std::string s = std::to_string(r.step);
  // Appended piece by piece (GCC 12 warns falsely about "," + std::string).
  auto num = [&](double v) {
    s += ',';
    s += csv_number(v);
  };
  auto id = [&](std::uint64_t v) {
    s += ',';
    s += std::to_string(v);
  };
  num(r.time);
  num(r.dt);
  num(r.mass);
  for (double m : r.momentum) num(m);
  num(r.kinetic);
  num(r.internal);
  num(r.potential);
  num(r.total());
  for (const auto* x : {&r.rho, &r.p, &r.speed, &r.e, &r.temperature}) {
    num(x->min);
    id(x->min_id);
    num(x->max);
    id(x->max_id);
  }
  num(r.neighbours.min);
  num(r.neighbours.mean);
  num(r.neighbours.max);
  num(r.wall_s);
  num(r.particle_steps_per_s);
  return s + "\n";
}

}  // namespace armando
