#include "restart_check.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <vector>

#include "armando/error.hpp"
#include "kept_rates.hpp"

namespace armando {

namespace {

[[noreturn]] void bad(const std::filesystem::path& file, const std::string& what) {
  throw InputError("checkpoint " + file.string() + ": " + what + "; it cannot continue a run");
}

// `first`: the file row of v[0] (a rank reads its share of the rows).
void check_array(const std::filesystem::path& file, const std::string& name,
                 const std::vector<double>& v, std::size_t n, bool positive, std::size_t first) {
  for (std::size_t i = 0; i < n && i < v.size(); ++i)
    if (!std::isfinite(v[i]) || (positive && !(v[i] > 0)))
      bad(file, "'" + name + "' holds " + std::to_string(v[i]) + " at index " +
                    std::to_string(first + i));
}

// The parts of a resolved case that do not change the physics of a step.
YAML::Node physics_of(const std::string& text) {
  YAML::Node n = YAML::Clone(YAML::Load(text));
  for (const char* k : {"name", "description", "output", "plugins", "parallel"}) n.remove(k);
  if (n["time"])
    for (const char* k : {"steps", "end_time", "print_every"}) n["time"].remove(k);
  return n;
}

std::string emitted(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return e.c_str();
}

}  // namespace

void check_checkpoint_values(const std::filesystem::path& file, const CheckpointState& st,
                             const ParticleSet& ps) {
  if (st.step < 0) bad(file, "step " + std::to_string(st.step) + " is negative");
  if (!std::isfinite(st.time) || st.time < 0) bad(file, "time " + std::to_string(st.time));
  if (!std::isfinite(st.dt) || st.dt < 0) bad(file, "dt " + std::to_string(st.dt));
  if (ps.size() != ps.n_real)
    bad(file, "it holds " + std::to_string(ps.size()) + " particles but says " +
                  std::to_string(ps.n_real) + " are real");
  const std::size_t n = ps.n_real, row = st.first_row;
  for (int k = 0; k < 3; ++k) {
    check_array(file, "position", ps.x[k], n, false, row);
    check_array(file, "velocity", ps.v[k], n, false, row);
  }
  check_array(file, "rho", ps.rho, n, true, row);
  check_array(file, "m", ps.m, n, true, row);
  check_array(file, "h", ps.h, n, true, row);
  check_array(file, "e", ps.e, n, false, row);
  check_array(file, "p", ps.p, n, false, row);
  check_array(file, "c", ps.c, n, false, row);
  for (const auto& [name, f] : ps.extras())
    check_array(file, name, f.data, f.data.size(), false,
                row * static_cast<std::size_t>(f.components));
  for (const auto& [name, v] : st.extra)
    check_array(file, name, v, v.size(), false, v.size() == n ? row : 0);
  for (const auto& [name, v] : st.scalars)
    if (!std::isfinite(v)) bad(file, "scalar '" + name + "' is " + std::to_string(v));
  if (st.scalars.count("next_dt") && !(st.scalars.at("next_dt") > 0))
    bad(file, "next_dt " + std::to_string(st.scalars.at("next_dt")) + " is not positive");
}

std::string case_differences(const std::string& checkpoint_case_text, const Case& c) {
  YAML::Node a, b;
  try {
    a = physics_of(checkpoint_case_text);
  } catch (const YAML::Exception&) {
    return "the case text it holds (unreadable)";
  }
  b = physics_of(c.resolved_yaml());
  const YAML::Node ca = a, cb = b;  // const: a lookup must not insert the key
  std::set<std::string> keys;
  for (const auto& n : {ca, cb})
    for (auto it = n.begin(); it != n.end(); ++it) keys.insert(it->first.Scalar());
  std::string diff;
  for (const auto& k : keys)
    if (emitted(ca[k]) != emitted(cb[k])) diff += (diff.empty() ? "" : ", ") + k;
  return diff;
}

void verify_restart(const std::filesystem::path& file, const CheckpointState& st,
                    const ParticleSet& ps, const Case& c, bool anyway, bool all_rates) {
  if (ps.dim != c.dim)
    throw InputError("checkpoint " + file.string() + " is " + std::to_string(ps.dim) +
                     "D but the case is " + std::to_string(c.dim) + "D");
  check_checkpoint_values(file, st, ps);
  if (anyway) return;
  const std::string diff = case_differences(st.case_text, c);
  if (!diff.empty())
    throw InputError("checkpoint " + file.string() + " was written by a different case (" + diff +
                     " differ); give --restart-anyway to continue it with this case");
  // The accelerations feed the force condition of the next dt: not needed when the
  // checkpoint holds that dt (a post-mortem leaves them out then) and the integrator does
  // not read them, nor when it repeats the first step.
  const auto first = st.scalars.find("first_step");
  const bool first_step = first != st.scalars.end() && first->second != 0.0;
  if (first_step || (st.scalars.count("next_dt") && !all_rates)) return;
  for (std::size_t k = 0; k < (all_rates ? 5u : 3u); ++k) {
    const std::string& a = kept_rate_name(k);
    if (!st.extra.count(a) || st.extra.at(a).size() != ps.n_real)
      throw InputError("checkpoint " + file.string() + " lacks '/checkpoint/extra/" + a +
                       "' for the " + std::to_string(ps.n_real) +
                       " particles: the restart would not continue bit for bit (give "
                       "--restart-anyway to accept that)");
  }
}

void verify_restored_fields(const std::filesystem::path& file,
                            const std::set<std::string>& restored, const ParticleSet& ps,
                            bool anyway) {
  if (anyway) return;
  for (const auto& [name, f] : ps.extras())
    if (f.checkpoint && !restored.count(name))
      throw InputError("checkpoint " + file.string() + " lacks the field '" + name +
                       "' that this case's models keep: the restart would not continue bit for "
                       "bit (give --restart-anyway to start it from zero)");
}

}  // namespace armando
