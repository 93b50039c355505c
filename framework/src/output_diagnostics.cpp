#include "armando/output_diagnostics.hpp"

#include <set>

namespace armando {

const std::vector<ParamSpec>& statistics_parameters() {
  static const std::vector<ParamSpec> s = {
      ParamSpec::integer("every", "a row of statistics.csv every N steps (and the last step)")
          .def(1)
          .at_least(1),
  };
  return s;
}

const std::vector<ParamSpec>& probe_parameters() {
  static const std::vector<ParamSpec> s = {
      ParamSpec::string("name", "probe name: the file probe_<name>.csv (letters, digits, _ -)"),
      ParamSpec::choice("type", {"point", "line", "plane"},
                        "one point (at), n points along a line (from, to), or a grid on a "
                        "plane (origin, u, v, nu, nv)"),
      ParamSpec::integer("every", "sample every N steps (and the last step)").def(1).at_least(1),
      ParamSpec::reals("at", "m", "point: where").def(std::vector<double>{}),
      ParamSpec::reals("from", "m", "line: first point").def(std::vector<double>{}),
      ParamSpec::reals("to", "m", "line: last point").def(std::vector<double>{}),
      ParamSpec::integer("n", "line: number of points, ends included").def(2).at_least(2),
      ParamSpec::reals("origin", "m", "plane: corner").def(std::vector<double>{}),
      ParamSpec::reals("u", "m", "plane: first edge vector").def(std::vector<double>{}),
      ParamSpec::reals("v", "m", "plane: second edge vector").def(std::vector<double>{}),
      ParamSpec::integer("nu", "plane: points along u").def(1).at_least(1),
      ParamSpec::integer("nv", "plane: points along v").def(1).at_least(1),
  };
  return s;
}

std::vector<Point3> line_points(const Point3& from, const Point3& to, long n) {
  std::vector<Point3> pts;
  for (long k = 0; k < n; ++k) {
    const double s = n > 1 ? static_cast<double>(k) / static_cast<double>(n - 1) : 0.0;
    Point3 p;
    for (int d = 0; d < 3; ++d) p[d] = from[d] + s * (to[d] - from[d]);
    pts.push_back(p);
  }
  return pts;
}

std::vector<Point3> plane_points(const Point3& origin, const Point3& u, const Point3& v, long nu,
                                 long nv) {
  std::vector<Point3> pts;
  for (long b = 0; b < nv; ++b)
    for (long a = 0; a < nu; ++a) {
      const double su = (static_cast<double>(a) + 0.5) / static_cast<double>(nu);
      const double sv = (static_cast<double>(b) + 0.5) / static_cast<double>(nv);
      Point3 p;
      for (int d = 0; d < 3; ++d) p[d] = origin[d] + su * u[d] + sv * v[d];
      pts.push_back(p);
    }
  return pts;
}

namespace {

// A required point of the case's dimension (or three components, zero beyond it).
Point3 point_of(const Params& p, const std::string& key, const std::string& type, int dim,
                bool vector = false) {
  const auto& x = p.reals(key);
  if (!p.given(key)) p.fail(key, "a " + type + " probe needs '" + key + "'");
  if (static_cast<int>(x.size()) != dim && x.size() != 3)
    p.fail(key, "needs " + std::to_string(dim) + " components (the case is " + std::to_string(dim) +
                    "D), got " + std::to_string(x.size()));
  Point3 r{0, 0, 0};
  for (std::size_t d = 0; d < x.size(); ++d) {
    if (static_cast<int>(d) >= dim && x[d] != 0.0)
      p.fail(key, "component " + std::to_string(d + 1) + " is nonzero but the case is " +
                      std::to_string(dim) + "D");
    r[d] = x[d];
  }
  if (vector && r[0] == 0.0 && r[1] == 0.0 && r[2] == 0.0) p.fail(key, "must not be zero");
  return r;
}

void refuse_keys(const Params& p, const std::string& type, const std::vector<std::string>& keys) {
  for (const auto& k : keys)
    if (p.given(k)) p.fail(k, "is not a key of a " + type + " probe");
}

}  // namespace

DiagnosticsChoice read_diagnostics(const YAML::Node& output, const std::string& file, int dim) {
  DiagnosticsChoice d;
  if (!output || !output.IsMap()) return d;
  if (const YAML::Node s = output["statistics"]) {
    const Params p = Params::from_yaml(s, statistics_parameters(), file, "output.statistics");
    d.statistics_every = p.integer("every");
  }
  const YAML::Node probes = output["probes"];
  if (!probes) return d;
  if (!probes.IsSequence()) {
    SourceLocation l{file, probes.Mark().line + 1, probes.Mark().column + 1};
    throw InputError(l, "output.probes must be a list of probes ({name, type: point|line|plane})");
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const Params p = Params::from_yaml(probes[i], probe_parameters(), file,
                                       "output.probes[" + std::to_string(i) + "]");
    ProbeChoice pc;
    pc.name = p.string("name");
    pc.type = p.string("type");
    pc.every = p.integer("every");
    if (pc.name.empty() ||
        pc.name.find_first_not_of(
            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") !=
            std::string::npos)
      p.fail("name", "'" + pc.name + "' must be letters, digits, '_' or '-' (it names a file)");
    if (!names.insert(pc.name).second) p.fail("name", "'" + pc.name + "' names two probes");
    if (pc.type == "point") {
      refuse_keys(p, "point", {"from", "to", "n", "origin", "u", "v", "nu", "nv"});
      pc.points = {point_of(p, "at", "point", dim)};
    } else if (pc.type == "line") {
      refuse_keys(p, "line", {"at", "origin", "u", "v", "nu", "nv"});
      pc.points = line_points(point_of(p, "from", "line", dim), point_of(p, "to", "line", dim),
                              p.integer("n"));
    } else {
      refuse_keys(p, "plane", {"at", "from", "to", "n"});
      pc.points =
          plane_points(point_of(p, "origin", "plane", dim), point_of(p, "u", "plane", dim, true),
                       point_of(p, "v", "plane", dim, true), p.integer("nu"), p.integer("nv"));
    }
    d.probes.push_back(std::move(pc));
  }
  return d;
}

}  // namespace armando
