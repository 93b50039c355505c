// The rates the simulation keeps with its particles between steps: the last accelerations
// (the force condition of the next dt) and, for an integrator that reads_last_rates(), de/dt
// and drho/dt (the leap-frog's predictor reads f(n-1) there instead of keeping a copy).
// They are permuted by reordering, migrated, kept in the step's copy and checkpointed as
// rates.a0, rates.a1, rates.a2, rates.dedt, rates.drhodt.
#pragma once

#include <string>
#include <vector>

#include "armando/step_context.hpp"

namespace armando {

// The arrays kept: a (3), then de/dt and drho/dt with `all`.
std::vector<std::vector<double>*> kept_rates(Rates& r, bool all);
// Their names in a checkpoint, in the order of kept_rates().
const std::string& kept_rate_name(std::size_t k);

// out[k] = in[k] for every array, in parallel, in out's storage.
void copy_rates(const std::vector<std::vector<double>*>& in, std::vector<std::vector<double>>& out);
// in[k][perm[p]] moved to position p of every array (a reordering of the particles).
void permute_rates(const std::vector<std::vector<double>*>& arrays, const std::vector<Index>& perm);

}  // namespace armando
