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
