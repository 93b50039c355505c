#include "armando/term_overlap.hpp"

#include <string>

#include "armando/error.hpp"

namespace armando {

void check_pressure_force(const Case& c, const std::vector<std::shared_ptr<Term>>& terms) {
  const ModelChoice* first = nullptr;
  for (std::size_t k = 0; k < terms.size() && k < c.terms.size(); ++k) {
    if (!terms[k]->adds_pressure_force()) continue;
    const ModelChoice& t = c.terms[k];
    if (!first) {
      first = &t;
      continue;
    }
    throw InputError(t.where, t.path + ".type: term '" + t.type +
                                  "' adds the pressure force, which term '" + first->type + "' (" +
                                  first->path + ", line " + std::to_string(first->where.line) +
                                  ") adds already: the pressure would count twice; keep one "
                                  "(solids: 'stress' alone, which uses -p I + S)");
  }
}

void check_material_motion(const Case& c, const std::vector<std::shared_ptr<Term>>& terms) {
  const ModelChoice* needs = nullptr;
  for (std::size_t k = 0; k < terms.size() && k < c.terms.size(); ++k)
    if (terms[k]->needs_material_motion()) needs = &c.terms[k];
  if (!needs) return;
  for (std::size_t k = 0; k < terms.size() && k < c.terms.size(); ++k) {
    if (!terms[k]->drifts_particles()) continue;
    const ModelChoice& t = c.terms[k];
    throw InputError(t.where, t.path + ".type: term '" + t.type +
                                  "' moves particles off their own velocity, but term '" +
                                  needs->type + "' (" + needs->path + ", line " +
                                  std::to_string(needs->where.line) +
                                  ") needs every particle to follow its velocity (its "
                                  "deformation gradient comes from the displacements since the "
                                  "start); remove one of the two");
  }
}

}  // namespace armando
