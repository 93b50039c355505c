// Equation of state interface: one instance per material, called per array of particles.
#pragma once

#include <cstddef>
#include <limits>
#include <span>

#include "armando/particles.hpp"
#include "armando/registry.hpp"

namespace armando {

class Eos {
 public:
  using Base = Eos;
  static constexpr const char* category = "eos";
  virtual ~Eos() = default;

  // Pressure p(rho, e) [Pa] and sound speed c [m/s] from the thermodynamic derivative
  //   c^2 = (dp/drho)_e + p/rho^2 (dp/de)_rho,
  // for the particles `idx` (all of this material, or a slice of them). Each model applies
  // its own minimum pressure (tensile limit) to p.
  virtual void compute(std::span<const Index> idx, const double* rho, const double* e, double* p,
                       double* c) const = 0;

  // Specific energy of the material's reference state at density rho [J/kg], e_ref[i] for the
  // particles `idx`: the energy a particle that started at rho0 and the reference temperature
  // t0 holds after reversible compression or expansion to rho[i]. The temperature is
  // T = t0 + (e - e_ref(rho))/c_v, so that reversible work is not counted as heating.
  // `cv_t0` (c_v t0) serves models whose e is the absolute thermal energy (ideal gas:
  // e_ref = c_v t0, i.e. T = e/c_v). The default, 0, belongs to a model whose e = 0 is the
  // reference state at every density (no compression work counted); each model states its
  // choice in its documentation.
  virtual void reference_energy(std::span<const Index> idx, const double* rho, double cv_t0,
                                double* e_ref) const {
    (void)rho, (void)cv_t0;
    for (const Index i : idx) e_ref[i] = 0.0;
  }

  virtual double reference_density() const = 0;  // rho0 [kg/m^3]
  virtual double min_pressure() const { return -std::numeric_limits<double>::infinity(); }
  virtual double viscosity() const { return 0.0; }  // dynamic viscosity [Pa s]

  // Convenience for tests and the `armando eos` command: one state.
  void state(double rho, double e, double& p, double& c) const {
    const Index i = 0;
    compute(std::span<const Index>(&i, 1), &rho, &e, &p, &c);
  }
};

}  // namespace armando
