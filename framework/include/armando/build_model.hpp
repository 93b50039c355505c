// Building one model of a case through the registry (the simulation, `armando check`,
// export-legacy): its context from the case, and its errors reported at the model's place in
// the case file, so that `check` rejects exactly what the run rejects, in the same words.
#pragma once

#include <exception>
#include <memory>
#include <string>
#include <string_view>

#include "armando/case.hpp"
#include "armando/error.hpp"
#include "armando/registry.hpp"

namespace armando {

inline ModelContext context_for(const Case& c, const ModelChoice& m, const Registry& reg) {
  ModelContext ctx;
  ctx.dim = c.dim;
  ctx.case_dir = c.dir;
  ctx.owner = m.path;
  ctx.registry = &reg;
  ctx.materials = c.material_names();
  for (const auto& mat : c.materials) {
    ctx.specific_heats.push_back(mat.props.real("specific_heat"));
    ctx.strengths.push_back(mat.strength.type);
  }
  return ctx;
}

// A constructor's InputError gets the model's file:line when it has none.
template <class Base>
std::shared_ptr<Base> build_model(const Case& c, const ModelChoice& m, const Registry& reg) {
  try {
    return reg.create<Base>(m.type, m.params, context_for(c, m, reg));
  } catch (const InputError& e) {
    const std::string where = m.where.str();
    if (where.empty() || std::string_view(e.what()).starts_with(where)) throw;
    throw InputError(m.where, e.what());
  } catch (const std::exception& e) {
    throw InputError(m.where, Base::category + std::string(" '") + m.type + "': " + e.what());
  }
}

}  // namespace armando
