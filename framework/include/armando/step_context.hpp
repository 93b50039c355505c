// What models see while the right-hand side is evaluated, and where rates go.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "armando/kernel.hpp"
#include "armando/particles.hpp"

namespace armando {

class Eos;
class Strength;

// Time derivatives of the real particles, struct-of-arrays, sized n_real.
struct Rates {
  std::array<std::vector<double>, 3> a;  // dv/dt [m/s^2]
  std::vector<double> dedt;              // de/dt [W/kg]
  std::vector<double> drhodt;            // drho/dt [kg/m^3/s] (continuity density)
  // XSPH velocity correction [m/s], the drift the integrator adds to v when it moves x;
  // sized n_real only with `drift` (a term that drifts, Term::drifts()), else empty: read it
  // as 0 then.
  std::array<std::vector<double>, 3> xsph;
  bool drift = true;
  // d/dt of every evolved extra field (ExtraField::evolved; the deviatoric stress), by field
  // name, n_real * components values, zeroed by the simulation before the terms run.
  std::map<std::string, std::vector<double>> fields;
  // Equivalent strain rate sqrt(2/3 eps':eps') [1/s] of the last evaluation, for
  // rate-dependent strength; empty unless a term fills it.
  std::vector<double> strain_rate;
  void resize(std::size_t n);
  void zero();
};

// The rates of one particle, accumulated by pair terms (each particle writes only its own).
struct ParticleRates {
  double a[3] = {0.0, 0.0, 0.0};
  double dedt = 0.0;
  double drhodt = 0.0;
  double xsph[3] = {0.0, 0.0, 0.0};
};

struct StepContext {
  const ParticleSet& ps;
  const KernelTable& kernel;
  const std::vector<const Eos*>& eos;  // by material index
  int dim = 3;
  double t = 0.0;   // time of the state being evaluated [s]
  double dt = 0.0;  // step size [s]
  long step = 0;
  // Strength model by material index (nullptr: a fluid); null when no material has one.
  const std::vector<const Strength*>* strength = nullptr;
};

}  // namespace armando
