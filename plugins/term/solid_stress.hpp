// What the two solid terms (`stress`, updated Lagrangian; `total_lagrangian`) share: the
// Cauchy stress of a particle from p, S and damage, the Jaumann rate of S from a velocity
// gradient, and the elastic-wave time-step limit.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "armando/integrator.hpp"
#include "armando/particles.hpp"
#include "armando/strength.hpp"

namespace armando::solid {

// Symmetric 3x3 as xx yy zz xy xz yz.
inline constexpr int sym_a[6] = {0, 1, 2, 0, 0, 1};
inline constexpr int sym_b[6] = {0, 1, 2, 1, 2, 2};

// The stress fields of a set (null pointers below 3D or without strength) and its damage.
struct StressFields {
  const double* s[6] = {};
  const double* damage = nullptr;
  StressFields() = default;
  explicit StressFields(const ParticleSet& ps) {
    for (int k = 0; k < stress_components(ps.dim); ++k)
      s[k] = ps.field(stress_field_names[k]).data.data();
    damage = ps.field("damage").data.data();
  }
};

// sigma_i = -p I + S (xx yy zz xy xz yz); damage D removes the shear and the tension a
// particle carries: S and a negative p are scaled by 1 - D.
inline void cauchy_stress(const StressFields& f, double pressure, std::size_t i, double (&sig)[6]) {
  const double intact = f.damage ? 1.0 - f.damage[i] : 1.0;
  const double p = pressure < 0 ? intact * pressure : pressure;
  for (int k = 0; k < 6; ++k) sig[k] = f.s[k] ? intact * f.s[k][i] : 0.0;
  for (int k = 0; k < 3; ++k) sig[k] -= p;
}

// The Jaumann rate dS/dt = 2 G (eps - tr(eps)/3 I) + Omega S - S Omega of the first nc
// components (4: plane or uniaxial strain, S_zz and S_yy from -tr(eps)/3; 6: 3D), eps and
// Omega the symmetric and skew parts of the velocity gradient L^ab = dv^a/dx^b (row-major).
// Returns the equivalent strain rate sqrt(2/3 eps':eps') for rate-dependent strength.
inline double jaumann_rate(const double* L, const double (&s)[6], double G, int nc,
                           double (&ds)[6]) {
  double e[3][3], w[3][3], S[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      e[a][b] = 0.5 * (L[3 * a + b] + L[3 * b + a]);
      w[a][b] = 0.5 * (L[3 * a + b] - L[3 * b + a]);
    }
  for (int k = 0; k < 6; ++k) S[sym_a[k]][sym_b[k]] = S[sym_b[k]][sym_a[k]] = s[k];
  const double iso = (e[0][0] + e[1][1] + e[2][2]) / 3.0;
  double ee = 0.0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const double d = e[a][b] - (a == b ? iso : 0.0);
      ee += d * d;
    }
  for (int k = 0; k < nc; ++k) {
    const int a = sym_a[k], b = sym_b[k];
    double rot = 0.0;
    for (int c = 0; c < 3; ++c) rot += w[a][c] * S[c][b] - S[a][c] * w[c][b];
    ds[k] = 2.0 * G * (e[a][b] - (a == b ? iso : 0.0)) + rot;
  }
  return std::sqrt(2.0 / 3.0 * ee);
}

// The stress fields of a set and their rates (the first stress_components(dim)), and the
// equivalent strain rate, zeroed: what a term that gives S its rate writes in apply().
struct StressRates {
  int nc = 0;
  const double* s[6] = {};
  double* ds[6] = {};
  double* rate_eq = nullptr;
  StressRates(const ParticleSet& ps, Rates& rates) : nc(stress_components(ps.dim)) {
    for (int k = 0; k < nc; ++k) {
      s[k] = ps.field(stress_field_names[k]).data.data();
      ds[k] = rates.fields.at(stress_field_names[k]).data();
    }
    rates.strain_rate.assign(ps.n_real, 0.0);
    rate_eq = rates.strain_rate.data();
  }
  // Particle i's Jaumann rate from its velocity gradient L (row-major dv^a/dx^b).
  void set(std::size_t i, const double* L, double G) const {
    double S[6] = {}, dS[6] = {};
    for (int k = 0; k < nc; ++k) S[k] = s[k][i];
    rate_eq[i] = jaumann_rate(L, S, G, nc, dS);
    for (int k = 0; k < nc; ++k) ds[k][i] = dS[k];
  }
};

// The longitudinal wave c_L^2 = c^2 + 4 G/(3 rho) is faster than the bulk sound speed the
// CFL rule reads: dt <= courant h/(c_L + |v|) over the moving particles of a solid (g: the
// shear modulus by material, 0 for a fluid; each particle's h scaled by factor[i] if given).
inline double elastic_wave_dt(const ParticleSet& ps, const std::vector<double>& g, double courant,
                              const double* factor = nullptr) {
  double dt = std::numeric_limits<double>::infinity();
#pragma omp parallel for reduction(min : dt) schedule(static)
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    const double G = g[static_cast<std::size_t>(ps.material[i])];
    if (G == 0.0 || !moves(ps.kind[i])) continue;
    const double v =
        std::sqrt(ps.v[0][i] * ps.v[0][i] + ps.v[1][i] * ps.v[1][i] + ps.v[2][i] * ps.v[2][i]);
    const double cl = std::sqrt(ps.c[i] * ps.c[i] + 4.0 * G / (3.0 * ps.rho[i]));
    dt = std::min(dt, courant * ps.h[i] * (factor ? factor[i] : 1.0) / (cl + v));
  }
  return dt;
}

// The shear modulus of each material (0 for a fluid).
inline std::vector<double> shear_moduli(const std::vector<const Strength*>* strength,
                                        std::size_t materials) {
  std::vector<double> g(materials, 0.0);
  if (strength)
    for (std::size_t k = 0; k < strength->size() && k < g.size(); ++k)
      if ((*strength)[k]) g[k] = (*strength)[k]->shear_modulus();
  return g;
}

}  // namespace armando::solid
