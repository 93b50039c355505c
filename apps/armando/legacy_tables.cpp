#include "legacy_tables.hpp"

namespace armando::app::legacy {

const std::vector<EosFamily>& eos_families() {
  // Parameter order of the old code's MAT lines (legacy-conventions.md, "Materials").
  static const std::vector<EosFamily> f = {
      {1, 10, "ideal_gas", {"rho0", "gamma", "pressure_shift", "viscosity"}},
      {11,
       20,
       "polynomial",
       {"rho0", "a1", "a2", "a3", "b0", "b1", "t1", "t2", "min_pressure", "viscosity"}},
      {21, 30, "shock", {"rho0", "c0", "gamma0", "s", "min_pressure", "viscosity"}},
      {31,
       40,
       "puff",
       {"rho0", "a1", "a2", "a3", "gamma0", "h0", "es", "t1", "t2", "min_pressure", "viscosity"}},
  };
  return f;
}

const EosFamily* family_of(int material_number) {
  for (const auto& f : eos_families())
    if (material_number >= f.first && material_number <= f.last) return &f;
  return nullptr;
}

const EosFamily* family_of(const std::string& eos) {
  for (const auto& f : eos_families())
    if (f.eos == eos) return &f;
  return nullptr;
}

const std::vector<OptionCode>& option_codes() {
  // Codes are 0-based, as the 2008 code reads them (the book's are 1-based).
  static const std::vector<OptionCode> t = {
      {"PA_SPH", 0, "terms[pressure].form", "product", ""},
      {"PA_SPH", 1, "terms[pressure].form", "squares", ""},
      {"NNPS", 0, "nnps", "all_pairs", ""},
      {"NNPS", 1, "nnps", "linked_list", ""},
      {"NNPS", 2, "nnps", "linked_list",
       "NNPS 2 (tree search) becomes the linked-list grid: the same neighbour pairs, found "
       "faster"},
      {"SLE", 0, "smoothing", "constant", ""},
      {"SLE", 1, "smoothing", "density",
       "SLE 1 keeps the book code's h = 2.0 (m/rho)^(1/d) (smoothing/density factor 2.0)"},
      {"SLE", 2, "smoothing", "rate", ""},
      {"SKF", 0, "kernel", "cubic_spline", ""},
      {"SKF", 1, "kernel", "gaussian", ""},
      {"SKF", 2, "kernel", "quintic", ""},
      {"DENS_METHOD", 0, "density", "continuity", ""},
      {"DENS_METHOD", 1, "density", "summation", ""},
      {"DENS_METHOD", 2, "density", "normalized_summation", ""},
  };
  return t;
}

const OptionCode* option_code(const std::string& key, int code) {
  for (const auto& o : option_codes())
    if (o.key == key && o.code == code) return &o;
  return nullptr;
}

int code_for(const std::string& key, const std::string& value) {
  for (const auto& o : option_codes())
    if (o.key == key && o.value == value) return o.code;
  return -1;
}

}  // namespace armando::app::legacy
