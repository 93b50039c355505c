// The rule that one case carries the pressure gradient once: two terms whose momentum sums
// both hold -grad p / rho (Term::adds_pressure_force, e.g. a fluid's pressure term and a
// solid's full-stress term) would double the pressure force. Shared by `armando check` and
// the simulation, so both refuse the same cases.
#pragma once

#include <memory>
#include <vector>

#include "armando/case.hpp"
#include "armando/term.hpp"

namespace armando {

// InputError at the second such term's place in the case (file:line), naming both.
// `terms` are the built models of c.terms, in order.
void check_pressure_force(const Case& c, const std::vector<std::shared_ptr<Term>>& terms);

// A term that drifts particles off their velocity (Term::drifts_particles: xsph,
// particle_shifting) beside one that needs x to follow v (Term::needs_material_motion: the
// total-Lagrangian solid): InputError at the drifting term's place, naming both.
void check_material_motion(const Case& c, const std::vector<std::shared_ptr<Term>>& terms);

}  // namespace armando
