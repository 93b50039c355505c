// The two mapping tables between legacy input.sph cases and armando cases, used by both
// import-legacy and export-legacy so the directions cannot drift apart (docs/legacy.md
// prints the same tables).
#pragma once

#include <string>
#include <vector>

namespace armando::app::legacy {

// Material numbers first..last use `eos`, whose parameters 1..n are `params` in this order.
struct EosFamily {
  int first = 0, last = 0;
  std::string eos;                  // armando eos plugin
  std::vector<std::string> params;  // armando parameter names, legacy order
};

const std::vector<EosFamily>& eos_families();
// The family of a (positive) material number; nullptr when none.
const EosFamily* family_of(int material_number);
const EosFamily* family_of(const std::string& eos);

// An option code: input.sph `key` value `code` selects `value` of the armando setting
// `setting` (a model name, or a parameter value written as text).
struct OptionCode {
  std::string key;
  int code = 0;
  std::string setting;  // e.g. "kernel", "terms[pressure].form"
  std::string value;    // e.g. "cubic_spline", "product"
  std::string note;     // what the importer tells the user about this choice ("" = exact)
};

const std::vector<OptionCode>& option_codes();
// The entry for key/code; nullptr when the code is not documented.
const OptionCode* option_code(const std::string& key, int code);
// The code that export writes for a setting value; -1 when none fits.
int code_for(const std::string& key, const std::string& value);

// The parameters the book code used where armando's defaults differ (imports reproduce the
// old behaviour and say so).
inline constexpr double book_av_alpha = 1.0;      // Liu & Liu art_visc: alpha = 1
inline constexpr double book_av_beta = 1.0;       // beta = 1
inline constexpr double book_av_eta2 = 0.01;      // eta = 0.1 h
inline constexpr double book_heat_g1 = 0.1;       // art_heat g1
inline constexpr double book_heat_g2 = 1.0;       // art_heat g2
inline constexpr double book_xsph_epsilon = 0.3;  // av_vel epsilon
inline constexpr double book_h_factor = 2.0;      // h_upd (SLE 1): h = 2 (m/rho)^(1/d)

}  // namespace armando::app::legacy
