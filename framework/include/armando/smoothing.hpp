// Smoothing-length evolution (SLE of input.sph).
#pragma once

#include "armando/particles.hpp"
#include "armando/registry.hpp"
#include "armando/step_context.hpp"

namespace armando {

class SmoothingUpdate {
 public:
  using Base = SmoothingUpdate;
  static constexpr const char* category = "smoothing";
  virtual ~SmoothingUpdate() = default;
  // Update h of the real particles after a step of dt (rates.drhodt may be used).
  virtual void update(ParticleSet& ps, const Rates& rates, double dt) = 0;
  // True when update() reads rates.drhodt: the simulation then fills it from the continuity
  // form even when density comes from a summation.
  virtual bool needs_density_rate() const { return false; }
};

}  // namespace armando
