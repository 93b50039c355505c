// Declared parameters of a model and the validated values a case gives them.
//
// A model lists its parameters once (name, type, unit, default, range, one-line doc):
//
//   static std::vector<ParamSpec> parameters() {
//     return {ParamSpec::real("rho0", "kg/m^3", "reference density").positive(),
//             ParamSpec::real("min_pressure", "Pa", "tensile limit").def(-1e300)};
//   }
//
// That list drives YAML validation (unknown keys, types, ranges, required keys, all with
// file:line:column), `armando describe`, and the generated plugin reference.
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "armando/error.hpp"

namespace YAML {
class Node;
}

namespace armando {

enum class ParamType { real, integer, boolean, string, real_list, string_list };
const char* to_string(ParamType t);

using ParamValue =
    std::variant<double, long, bool, std::string, std::vector<double>, std::vector<std::string>>;
std::string to_string(const ParamValue& v);  // YAML-ish text: 1.5, true, [1, 2], name

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::real;
  std::string unit;  // SI unit, "" for dimensionless
  std::string doc;
  std::optional<ParamValue> default_value;  // none: the key is required
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  std::vector<std::string> choices;  // allowed strings (string type), empty = any
  std::size_t list_size = 0;         // required length of a list, 0 = any

  static ParamSpec real(std::string name, std::string unit, std::string doc);
  static ParamSpec integer(std::string name, std::string doc);
  static ParamSpec boolean(std::string name, std::string doc);
  static ParamSpec string(std::string name, std::string doc);
  static ParamSpec choice(std::string name, std::vector<std::string> choices, std::string doc);
  static ParamSpec reals(std::string name, std::string unit, std::string doc, std::size_t size = 0);
  static ParamSpec strings(std::string name, std::string doc);

  ParamSpec& def(double v) &;
  ParamSpec&& def(double v) &&;
  ParamSpec&& def(int v) &&;
  ParamSpec&& def(long v) &&;
  ParamSpec&& def(bool v) &&;
  ParamSpec&& def(const char* v) &&;
  ParamSpec&& def(std::vector<double> v) &&;
  ParamSpec&& def(std::vector<std::string> v) &&;
  ParamSpec&& range(double lo, double hi) &&;
  ParamSpec&& at_least(double lo) &&;
  ParamSpec&& positive() &&;  // > 0
  bool required() const { return !default_value.has_value(); }
  std::string range_text() const;  // "> 0", "[0, 1]", "" when unbounded
};

// Validated values of one model's parameters, defaults filled in.
class Params {
 public:
  Params() = default;

  // Validate `node` (a YAML map, or null for "all defaults") against `specs`. Keys listed in
  // `ignore` (e.g. "type", "eos", "every") are skipped: the caller owns them. `what` names
  // the model in messages ("eos 'shock'"). Throws InputError with file:line:column.
  static Params from_yaml(const YAML::Node& node, const std::vector<ParamSpec>& specs,
                          const std::string& file, const std::string& what,
                          const std::vector<std::string>& ignore = {});
  // Build from plain key=value strings (the `armando eos` command line), same checks.
  static Params from_strings(const std::map<std::string, std::string>& kv,
                             const std::vector<ParamSpec>& specs, const std::string& what);

  double real(const std::string& name) const;
  long integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& string(const std::string& name) const;
  const std::vector<double>& reals(const std::string& name) const;
  const std::vector<std::string>& strings(const std::string& name) const;
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  // True when the case wrote the key (not filled from a default).
  bool given(const std::string& name) const;

  // Raise an InputError about parameter `name` at the place the case wrote it.
  [[noreturn]] void fail(const std::string& name, const std::string& msg) const;

  const std::map<std::string, ParamValue>& values() const { return values_; }
  void set(const std::string& name, ParamValue v) { values_[name] = std::move(v); }

 private:
  const ParamValue& get(const std::string& name) const;
  std::map<std::string, ParamValue> values_;
  std::map<std::string, SourceLocation> where_;
  std::string what_;
  SourceLocation where_model_;
};

}  // namespace armando
