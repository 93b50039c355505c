// Run-time diagnostics a case asks for in its output section:
//
//   output:
//     statistics: {every: 10}                 # statistics.csv (run_statistics.hpp)
//     probes:                                 # probe_<name>.csv each (probes.hpp)
//       - {name: gauge, type: point, at: [0.5, 0.1], every: 5}
//       - {name: profile, type: line, from: [0, 0], to: [1, 0], n: 50}
//       - {name: section, type: plane, origin: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0],
//          nu: 20, nv: 10}
//
// Points have the case's dimension (or 3 components, those beyond it zero). A line has n
// points from `from` to `to` (both included); a plane nu x nv points at the cell centres of
// the parallelogram origin + [0, 1] u + [0, 1] v.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <string>
#include <vector>

#include "armando/params.hpp"

namespace armando {

using Point3 = std::array<double, 3>;

struct ProbeChoice {
  std::string name;
  std::string type;  // point, line, plane
  long every = 1;
  std::vector<Point3> points;
};

struct DiagnosticsChoice {
  long statistics_every = 0;  // 0: no statistics file
  std::vector<ProbeChoice> probes;
  bool any() const { return statistics_every > 0 || !probes.empty(); }
};

// Read output.statistics and output.probes of a case (`output` may be null). InputError
// with file:line, the key and the valid choices.
DiagnosticsChoice read_diagnostics(const YAML::Node& output, const std::string& file, int dim);

// The points of a line (n >= 2, ends included) and of a plane (nu x nv cell centres, u
// fastest).
std::vector<Point3> line_points(const Point3& from, const Point3& to, long n);
std::vector<Point3> plane_points(const Point3& origin, const Point3& u, const Point3& v, long nu,
                                 long nv);

// Parameter tables (describe, docs).
const std::vector<ParamSpec>& statistics_parameters();
const std::vector<ParamSpec>& probe_parameters();

}  // namespace armando
