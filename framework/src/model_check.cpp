#include "armando/model_check.hpp"

#include "armando/boundary.hpp"
#include "armando/build_model.hpp"
#include "armando/density.hpp"
#include "armando/eos.hpp"
#include "armando/integrator.hpp"
#include "armando/kernel.hpp"
#include "armando/neighbours.hpp"
#include "armando/smoothing.hpp"
#include "armando/source.hpp"
#include "armando/stress_state.hpp"
#include "armando/term.hpp"
#include "armando/term_overlap.hpp"
#include "armando/writer.hpp"

namespace armando {

void construct_models(const Case& c, const Registry& reg) {
  build_model<Kernel>(c, c.kernel, reg);
  build_model<NeighbourSearch>(c, c.nnps, reg);
  build_model<DensityScheme>(c, c.density, reg);
  build_model<SmoothingUpdate>(c, c.smoothing, reg);
  build_model<Integrator>(c, c.integrator, reg);
  for (const auto& m : c.materials) build_model<Eos>(c, m.eos, reg);
  std::vector<std::shared_ptr<Term>> terms;
  for (const auto& t : c.terms) terms.push_back(build_model<Term>(c, t, reg));
  check_pressure_force(c, terms);
  check_material_motion(c, terms);
  build_strength(c, reg, terms);
  for (const auto& b : c.boundaries) build_model<Boundary>(c, b, reg);
  for (const auto& s : c.sources) build_model<Source>(c, s, reg);
  for (const auto& w : c.writers) build_model<Writer>(c, w.model, reg);
}

}  // namespace armando
