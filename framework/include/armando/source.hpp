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

  // Once, after the particles are made and before the first step (not on restart: what a
  // source keeps per particle lives in checkpointed particle fields).
  virtual void initialise(ParticleSet& ps) { (void)ps; }
  // At the start of every step, before the integrator moves the particles (re-sampling).
  virtual void begin_step(ParticleSet& ps, long step) { (void)ps, (void)step; }
  // Add the heating power density q [W/m^3] to q[i] for every real particle: the mean over
  // the window [t - dt/2, t + dt/2] (cut at t = 0) an evaluation at time t with step dt
  // stands for, so that the energy deposited is the time profile's integral (dt = 0: the
  // power at t). The `heating` term turns it into de/dt = q/rho.
  virtual void add_power(const ParticleSet& ps, double t, double dt, std::span<double> q) const {
    (void)ps, (void)t, (void)dt, (void)q;
  }
  // True when add_power() adds power at some time of the run (a beam, a timed deposit);
  // false for a source of initial fields only. A case whose heating term has no source
  // saying true is refused (exit 2) by `check` and `run`; the run summary reports the
  // energy the sources deposited.
  virtual bool adds_heating_power() const { return false; }
};

}  // namespace armando
