// Constructing every model of a case without running it (`armando check`).
#pragma once

#include "armando/case.hpp"
#include "armando/registry.hpp"

namespace armando {

// Builds each model the case names (kernel, neighbour search, density, smoothing,
// integrator, every material's EOS, terms, boundaries, sources, writers) exactly as a run
// does, then drops them: a constructor's InputError, at the model's file:line, is what the
// run would have stopped with. Writers are constructed but not opened (no output folder).
void construct_models(const Case& c, const Registry& reg);

}  // namespace armando
