// The rule that a term turning heating power into heat (Term::uses_heating_power) needs a
// source that adds some (Source::adds_heating_power): otherwise the term would silently do
// nothing. Shared by `armando check` and the simulation, so both refuse the same cases.
#pragma once

#include <memory>
#include <vector>

#include "armando/case.hpp"
#include "armando/registry.hpp"
#include "armando/source.hpp"
#include "armando/term.hpp"

namespace armando {

// InputError at the first such term's place in the case (file:line), naming it, when no
// source adds power; a warning in the log when sources add power that no term uses.
// `terms` and `sources` are the built models of c.terms and c.sources, in order.
void check_heating_supply(const Case& c, const std::vector<std::shared_ptr<Term>>& terms,
                          const std::vector<std::shared_ptr<Source>>& sources);
// The same, building the case's terms and sources first (`armando check`).
void check_heating_supply(const Case& c, Registry& reg);

// Power the sources put into the real particles [W]: sum of (m_i/rho_i) q_i over the
// "heating_power" field q.
double heating_power_total(const ParticleSet& ps);

}  // namespace armando
