#include "armando/setup.hpp"

#include <spdlog/spdlog.h>

#include <array>
#include <cmath>
#include <functional>

#include "setup_external.hpp"

namespace armando {

namespace {

using Vec = std::array<double, 3>;

Vec vec3(const std::vector<double>& a, int dim, const Params& r, const std::string& key) {
  if (a.size() != static_cast<std::size_t>(dim) && a.size() != 3)
    r.fail(key, "needs " + std::to_string(dim) + " components for a " + std::to_string(dim) +
                    "D case, got " + std::to_string(a.size()));
  Vec v{0.0, 0.0, 0.0};
  for (std::size_t k = 0; k < a.size() && k < 3; ++k) v[k] = a[k];
  for (int k = dim; k < 3; ++k) v[k] = 0.0;
  return v;
}

double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Inside test and bounding box of one region shape.
struct Shape {
  Vec lo{}, hi{};
  std::function<bool(const Vec&)> inside;
};

Shape make_shape(const Params& r, int dim) {
  const std::string& shape = r.string("shape");
  Shape s;
  if (shape == "box") {
    if (!r.given("min") || !r.given("max")) r.fail("shape", "a box needs min and max");
    s.lo = vec3(r.reals("min"), dim, r, "min");
    s.hi = vec3(r.reals("max"), dim, r, "max");
    for (int k = 0; k < dim; ++k)
      if (!(s.hi[k] > s.lo[k])) r.fail("max", "must exceed min in every component");
    const Vec lo = s.lo, hi = s.hi;
    s.inside = [lo, hi, dim](const Vec& p) {
      for (int k = 0; k < dim; ++k)
        if (p[k] < lo[k] || p[k] >= hi[k]) return false;
      return true;
    };
  } else if (shape == "sphere") {
    if (!r.given("centre") || !(r.real("radius") > 0))
      r.fail("shape", "a sphere needs centre and radius");
    const Vec c = vec3(r.reals("centre"), dim, r, "centre");
    const double R = r.real("radius");
    for (int k = 0; k < dim; ++k) {
      s.lo[k] = c[k] - R;
      s.hi[k] = c[k] + R;
    }
    s.inside = [c, R](const Vec& p) {
      const Vec d{p[0] - c[0], p[1] - c[1], p[2] - c[2]};
      return dot(d, d) < R * R;
    };
  } else if (shape == "cylinder") {
    if (dim != 3) r.fail("shape", "a cylinder needs a 3D case (use a box in 2D)");
    if (!r.given("centre") || !(r.real("radius") > 0) || !(r.real("length") > 0))
      r.fail("shape", "a cylinder needs centre (of its base), radius, length and axis");
    const Vec c = vec3(r.reals("centre"), dim, r, "centre");
    Vec a = vec3(r.reals("axis"), dim, r, "axis");
    const double n = std::sqrt(dot(a, a));
    if (!(n > 0)) r.fail("axis", "must not be zero");
    for (auto& x : a) x /= n;
    const double R = r.real("radius"), L = r.real("length");
    for (int k = 0; k < 3; ++k) {
      const double e1 = c[k], e2 = c[k] + L * a[k];
      const double ext = R * std::sqrt(std::max(0.0, 1.0 - a[k] * a[k]));
      s.lo[k] = std::min(e1, e2) - ext;
      s.hi[k] = std::max(e1, e2) + ext;
    }
    s.inside = [c, a, R, L](const Vec& p) {
      const Vec d{p[0] - c[0], p[1] - c[1], p[2] - c[2]};
      const double t = dot(d, a);
      if (t < 0 || t >= L) return false;
      const Vec q{d[0] - t * a[0], d[1] - t * a[1], d[2] - t * a[2]};
      return dot(q, q) < R * R;
    };
  }
  return s;
}

}  // namespace

ParticleSet make_particles(const Case& c, const std::vector<std::shared_ptr<Eos>>& eos) {
  ParticleSet ps;
  ps.dim = c.dim;
  const int dim = c.dim;
  std::vector<Shape> previous;

  for (std::size_t ri = 0; ri < c.regions.size(); ++ri) {
    const Params& r = c.regions[ri];
    const std::string& shape = r.string("shape");
    const std::size_t first = ps.size();

    int mat = 0;
    if (!r.string("material").empty())
      mat = c.material_index(r.string("material"), SourceLocation{c.file.string(), 0, 0});
    else if (c.materials.size() > 1 && shape != "file")
      r.fail("material", "name the region's material (the case defines several)");
    const double rho0 =
        r.real("rho") > 0 ? r.real("rho") : eos[static_cast<std::size_t>(mat)]->reference_density();

    if (shape == "file" || shape == "mesh") {
      if (r.string("path").empty()) r.fail("path", "a " + shape + " region needs path");
      std::filesystem::path path = r.string("path");
      if (path.is_relative()) path = c.dir / path;
      load_external(shape, path, r, c, mat, rho0, ps);
    } else {
      const double dx = r.real("dx");
      if (!(dx > 0)) r.fail("dx", "a lattice region needs dx > 0");
      const Shape s = make_shape(r, dim);
      const double half = r.string("offset") == "cell" ? 0.5 : 0.0;
      std::array<long, 3> n{1, 1, 1};
      for (int k = 0; k < dim; ++k)
        n[k] = static_cast<long>(std::floor((s.hi[k] - s.lo[k]) / dx + 1e-9 + (1.0 - half)));
      const double h = r.real("h") > 0 ? r.real("h") : r.real("h_factor") * dx;
      const double mass = r.real("mass") > 0 ? r.real("mass") : rho0 * std::pow(dx, dim);
      const bool exclusive = r.boolean("exclusive");
      for (long iz = 0; iz < n[2]; ++iz)
        for (long iy = 0; iy < n[1]; ++iy)
          for (long ix = 0; ix < n[0]; ++ix) {
            const std::array<long, 3> idx{ix, iy, iz};
            Vec p{0, 0, 0};
            for (int k = 0; k < dim; ++k)
              p[k] = s.lo[k] + (static_cast<double>(idx[k]) + half) * dx;
            if (!s.inside(p)) continue;
            bool taken = false;
            if (exclusive)
              for (const auto& prev : previous) taken = taken || prev.inside(p);
            if (taken) continue;
            const std::size_t i = ps.add_real();
            for (int k = 0; k < 3; ++k) ps.x[k][i] = p[k];
            ps.m[i] = mass;
            ps.rho[i] = rho0;
            ps.h[i] = h;
            ps.material[i] = mat;
          }
      previous.push_back(s);
    }
    if (ps.size() == first)
      throw InputError(SourceLocation{c.file.string(), 0, 0},
                       "particles[" + std::to_string(ri) + "] (" + shape + ") holds no particle");

    // Per-region initial fields.
    const Vec v0 = r.reals("v").empty() ? Vec{0, 0, 0} : vec3(r.reals("v"), dim, r, "v");
    const double cv = c.materials[static_cast<std::size_t>(mat)].props.real("specific_heat");
    auto need_cv = [&](const char* key) {
      if (!(cv > 0))
        r.fail(key, "needs the material's specific_heat to turn a temperature into energy");
    };
    double e_uniform = r.real("e");
    if (r.real("temperature_rise") != 0.0) {
      need_cv("temperature_rise");
      e_uniform += cv * r.real("temperature_rise");
    }
    double peak = r.real("heat_peak_e");
    if (r.real("heat_peak_temperature") != 0.0) {
      need_cv("heat_peak_temperature");
      peak += cv * r.real("heat_peak_temperature");
    }
    Vec hc{0, 0, 0}, ha{0, 0, 0};
    bool axis = false;
    const double sigma = r.real("heat_sigma");
    if (peak != 0.0) {
      if (!(sigma > 0)) r.fail("heat_sigma", "Gaussian heating needs heat_sigma > 0");
      if (!r.reals("heat_centre").empty()) hc = vec3(r.reals("heat_centre"), dim, r, "heat_centre");
      if (!r.reals("heat_axis").empty()) {
        ha = vec3(r.reals("heat_axis"), dim, r, "heat_axis");
        const double n = std::sqrt(dot(ha, ha));
        if (!(n > 0)) r.fail("heat_axis", "must not be zero");
        for (auto& x : ha) x /= n;
        axis = true;
      }
    }
    const Kind kind = r.string("kind") == "wall" ? Kind::wall : Kind::fluid;
    for (std::size_t i = first; i < ps.size(); ++i) {
      ps.kind[i] = kind;
      if (kind == Kind::fluid && !r.reals("v").empty())
        for (int k = 0; k < 3; ++k) ps.v[k][i] = v0[k];
      double e = e_uniform;
      if (peak != 0.0) {
        Vec d{ps.x[0][i] - hc[0], ps.x[1][i] - hc[1], ps.x[2][i] - hc[2]};
        if (axis) {
          const double t = dot(d, ha);
          for (int k = 0; k < 3; ++k) d[k] -= t * ha[k];
        }
        e += peak * std::exp(-0.5 * dot(d, d) / (sigma * sigma));
      }
      if (shape == "file" && !r.given("e") && peak == 0.0 && r.real("temperature_rise") == 0.0)
        continue;  // keep the file's energy
      ps.e[i] = e;
    }
  }
  for (std::size_t i = 0; i < ps.size(); ++i) ps.id[i] = i;
  return ps;
}

}  // namespace armando
