// Building one model of a case through the registry (the simulation, `armando check`): its
// context from the case, and any error other than bad input reported at the model's place in
// the case file.
#pragma once

#include <exception>
#include <memory>
#include <string>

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
  return ctx;
}

template <class Base>
std::shared_ptr<Base> build_model(const Case& c, const ModelChoice& m, Registry& reg) {
  try {
    return reg.create<Base>(m.type, m.params, context_for(c, m, reg));
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(m.where, Base::category + std::string(" '") + m.type + "': " + e.what());
  }
}

}  // namespace armando
