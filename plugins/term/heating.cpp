// External heating: de_i/dt += q_i / rho_i for every real particle, where q_i [W/m^3] is the
// extra particle field "heating_power" that the simulation registers and the sources
// (FLUKA deposition, ...) fill each step. A case with this term and no source that adds
// power is refused before the run (uses_heating_power()); without the field (a driver other
// than the simulation) the term adds nothing and says so once in the log.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <string>

#include "armando/error.hpp"
#include "armando/term.hpp"

namespace armando {
namespace {

constexpr const char* heating_field = "heating_power";

class HeatingTerm final : public Term {
 public:
  static std::vector<ParamSpec> parameters() { return {}; }
  HeatingTerm(const Params&, const ModelContext&) {}

  bool pairwise() const override { return false; }
  bool uses_heating_power() const override { return true; }

  void apply(const StepContext& ctx, Rates& rates) const override {
    const ParticleSet& ps = ctx.ps;
    if (!ps.has_field(heating_field)) {
      if (!warned_.exchange(true))
        spdlog::warn("term 'heating': the particles have no '{}' field; no heating is applied",
                     heating_field);
      return;
    }
    const ExtraField& field = ps.field(heating_field);
    if (field.components != 1)
      throw RunError(std::string("term 'heating': field '") + heating_field + "' has " +
                     std::to_string(field.components) + " components, expected 1");
    const double* q = field.data.data();
    const double* rho = ps.rho.data();
    double* dedt = rates.dedt.data();
    const std::size_t n = std::min(ps.n_real, rates.dedt.size());
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) dedt[i] += q[i] / rho[i];
  }

 private:
  mutable std::atomic<bool> warned_{false};
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::HeatingTerm, "heating",
                 "volumetric heating from the 'heating_power' field, de/dt = q/rho (EXT_HEAT)")
