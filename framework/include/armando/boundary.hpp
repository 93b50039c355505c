// Boundary handlers: wall particles, ghosts, repulsive forces.
#pragma once

#include "armando/particles.hpp"
#include "armando/registry.hpp"
#include "armando/step_context.hpp"

namespace armando {

class Boundary {
 public:
  using Base = Boundary;
  static constexpr const char* category = "boundary";
  virtual ~Boundary() = default;

  // Once after the particles are made (mark wall particles, read surfaces, ...).
  virtual void setup(ParticleSet& ps) { (void)ps; }
  // Before each neighbour search: append ghost particles (ps.add_ghost) after the real ones.
  virtual void make_ghosts(ParticleSet& ps) { (void)ps; }
  // After the terms: extra forces or constraints on the real particles' rates.
  virtual void apply(const StepContext& ctx, Rates& rates) const { (void)ctx, (void)rates; }
};

}  // namespace armando
