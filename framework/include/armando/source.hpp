// Sources: initial fields (energy, velocity) and volumetric heating (FLUKA beam deposition).
#pragma once

#include <span>

#include "armando/particles.hpp"
#include "armando/registry.hpp"

namespace armando {

class Source {
 public:
  using Base = Source;
  static constexpr const char* category = "source";
  virtual ~Source() = default;

  // Once, after the particles are made and before the first step (not on restart).
  virtual void initialise(ParticleSet& ps) { (void)ps; }
  // Add the heating power density q [W/m^3] at time t to q[i] for every real particle.
  // The `heating` term turns it into de/dt = q/rho.
  virtual void add_power(const ParticleSet& ps, double t, std::span<double> q) const {
    (void)ps, (void)t, (void)q;
  }
  // True when add_power() adds power at some time of the run (a beam, a timed deposit);
  // false for a source of initial fields only. A case whose heating term has no source
  // saying true is refused (exit 2) by `check` and `run`; the run summary reports the
  // energy the sources deposited.
  virtual bool adds_heating_power() const { return false; }
};

}  // namespace armando
