// Checks that a checkpoint can continue this case: every value of its state is one a run can
// have, and it was written by the same physics (the resolved case, outside output: and the
// run length, must match). InputErrors naming the checkpoint and what differs.
#pragma once

#include <filesystem>
#include <set>
#include <string>

#include "armando/case.hpp"
#include "armando/io/checkpoint.hpp"
#include "armando/particles.hpp"

namespace armando {

// Values: step >= 0, time and dt finite, every particle field finite with rho, m, h > 0,
// every extra array and scalar finite. Never waived.
void check_checkpoint_values(const std::filesystem::path& file, const CheckpointState& st,
                             const ParticleSet& ps);

// The case: "" when the checkpoint's case is the same physics as `c`, else the top-level
// sections that differ ("materials, terms").
std::string case_differences(const std::string& checkpoint_case_text, const Case& c);

// Both checks above, the dimension, and the last rates (kept_rates.hpp: rates.a*, and with
// `all_rates`, an integrator that reads_last_rates(), rates.dedt and rates.drhodt); `anyway`
// (--restart-anyway) waives the case comparison and missing state, never bad values.
void verify_restart(const std::filesystem::path& file, const CheckpointState& st,
                    const ParticleSet& ps, const Case& c, bool anyway, bool all_rates);
// After the models registered their fields: each field they keep across a restart came
// from the checkpoint (`restored`: its extra fields).
void verify_restored_fields(const std::filesystem::path& file,
                            const std::set<std::string>& restored, const ParticleSet& ps,
                            bool anyway);

}  // namespace armando
