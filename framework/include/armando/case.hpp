// A case: the YAML file read once, validated, with each model's parameters resolved.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "armando/output_diagnostics.hpp"
#include "armando/params.hpp"
#include "armando/registry.hpp"

namespace armando {

// One selected model: its config name, validated parameters and where the case wrote it.
struct ModelChoice {
  std::string type;
  Params params;
  std::string path;  // config path, e.g. "terms[1]"
  SourceLocation where;
};

struct MaterialChoice {
  std::string name;
  ModelChoice eos;
  ModelChoice strength;  // type "" for a fluid (no strength: no deviatoric stress)
  Params props;          // material keys owned by the framework (specific_heat, ...)
};

struct WriterChoice {
  ModelChoice model;
  long every = 1;
  std::vector<std::string> fields;
  std::vector<SourceLocation> field_where;  // where the case wrote each of `fields`
};

struct Case {
  std::filesystem::path file;  // the YAML file ("" for a string)
  std::filesystem::path dir;   // relative paths in the case start here
  std::string name;
  YAML::Node root;  // the tree after --set overrides
  int dim = 3;

  ModelChoice kernel, nnps, density, smoothing, integrator;
  std::vector<ModelChoice> terms, boundaries, sources;
  std::vector<MaterialChoice> materials;
  Params time;      // dt, steps, end_time, cfl, courant, force_factor, print_every
  Params output;    // dir, checkpoint_every, log_file
  Params parallel;  // rebalance_threshold, rebalance_every (runs under mpirun)
  std::vector<WriterChoice> writers;
  DiagnosticsChoice diagnostics;  // output.statistics, output.probes
  std::vector<Params> regions;    // particles: entries (resolved)
  std::vector<std::string> plugin_files;

  int material_index(const std::string& name, const SourceLocation& where) const;
  std::vector<std::string> material_names() const;
  // The resolved case, every default filled in, as YAML text.
  std::string resolved_yaml() const;
};

// Apply "a.b.c=value" overrides (value parsed as YAML; list entries by index: terms.1.alpha).
void apply_overrides(YAML::Node& root, const std::vector<std::string>& sets);

// Read, override, load the case's plugins into `reg`, validate. Throws InputError.
Case load_case(const std::filesystem::path& file, const std::vector<std::string>& sets,
               Registry& reg);
Case load_case_text(const std::string& yaml, const std::filesystem::path& dir,
                    const std::vector<std::string>& sets, Registry& reg);

// Framework-owned parameter tables (for `describe` and docs).
const std::vector<ParamSpec>& time_parameters();
const std::vector<ParamSpec>& output_parameters();
const std::vector<ParamSpec>& parallel_parameters();
const std::vector<ParamSpec>& region_parameters();
const std::vector<ParamSpec>& material_parameters();

}  // namespace armando
