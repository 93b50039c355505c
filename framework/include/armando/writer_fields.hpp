// The writers' `fields` lists checked against the fields a run will have, before step 0, so a
// misspelt field is refused at its place in the case (and by `armando check`), not at the
// first write.
#pragma once

#include "armando/case.hpp"
#include "armando/particles.hpp"

namespace armando {

// Throws InputError at the case's line of the first unknown field name.
void check_writer_fields(const Case& c, const ParticleSet& ps);

// The output fields the models add to a built particle set (stress state for materials with
// strength, temperature where a material has a specific heat), for `check`, which builds the
// particles without a run.
void add_model_output_fields(ParticleSet& ps, const Case& c);

}  // namespace armando
