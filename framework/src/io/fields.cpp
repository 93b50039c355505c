#include "armando/io/fields.hpp"

#include <algorithm>
#include <stdexcept>

#include "armando/error.hpp"

namespace armando {

namespace {

OutputField core(std::string name, int components, std::string unit,
                 OutputField::Storage storage = OutputField::Storage::real) {
  OutputField f;
  f.name = std::move(name);
  f.components = components;
  f.unit = std::move(unit);
  f.source = OutputField::Source::core;
  f.storage = storage;
  return f;
}

// Value k of particle i of a core field, as double.
template <class Out>
void fill_core(const ParticleSet& ps, const std::string& name, int component, Out* out,
               std::size_t n) {
  using T = Out;
  const std::vector<double>* scalar = nullptr;
  if (name == "position")
    scalar = &ps.x[static_cast<std::size_t>(component)];
  else if (name == "velocity")
    scalar = &ps.v[static_cast<std::size_t>(component)];
  else if (name == "rho")
    scalar = &ps.rho;
  else if (name == "p")
    scalar = &ps.p;
  else if (name == "e")
    scalar = &ps.e;
  else if (name == "c")
    scalar = &ps.c;
  else if (name == "m")
    scalar = &ps.m;
  else if (name == "h")
    scalar = &ps.h;
  if (scalar) {
    for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<T>((*scalar)[i]);
    return;
  }
  if (name == "material") {
    for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<T>(ps.material[i]);
  } else if (name == "kind") {
    for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<T>(static_cast<int>(ps.kind[i]));
  } else if (name == "id") {
    for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<T>(ps.id[i]);
  } else {
    throw std::logic_error("unknown core field '" + name + "'");
  }
}

template <class T>
void component_impl(const ParticleSet& ps, const OutputField& f, int component,
                    std::vector<T>& out) {
  if (component < 0 || component >= f.components)
    throw std::logic_error("field '" + f.name + "' has no component " + std::to_string(component));
  const std::size_t n = ps.n_real;
  out.resize(n);
  if (f.source == OutputField::Source::core) {
    fill_core(ps, f.name, component, out.data(), n);
    return;
  }
  const ExtraField& x = ps.field(f.name);
  const auto nc = static_cast<std::size_t>(x.components);
  const auto k = static_cast<std::size_t>(component);
  for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<T>(x.data[i * nc + k]);
}

}  // namespace

std::vector<OutputField> output_fields(const ParticleSet& ps) {
  using S = OutputField::Storage;
  std::vector<OutputField> list = {
      core("position", 3, "m"),     core("velocity", 3, "m/s"),  core("rho", 1, "kg/m^3"),
      core("p", 1, "Pa"),           core("e", 1, "J/kg"),        core("c", 1, "m/s"),
      core("m", 1, "kg"),           core("h", 1, "m"),           core("material", 1, "", S::int32),
      core("kind", 1, "", S::int8), core("id", 1, "", S::uint64)};
  for (const auto& [name, x] : ps.extras()) {
    if (!x.output) continue;
    OutputField f;
    f.name = name;
    f.components = x.components;
    f.unit = x.unit;
    f.source = OutputField::Source::extra;
    list.push_back(std::move(f));
  }
  return list;
}

std::vector<std::string> output_field_names(const ParticleSet& ps) {
  std::vector<std::string> names;
  for (const auto& f : output_fields(ps)) names.push_back(f.name);
  return names;
}

std::string unknown_field_message(const ParticleSet& ps, const std::string& name,
                                  const std::string& what) {
  const std::vector<std::string> valid = output_field_names(ps);
  for (const auto& v : valid)
    if (v == name) return {};
  std::string msg = what + ": '" + name + "' is not a known field";
  const std::string near = nearest_match(name, valid);
  if (!near.empty()) msg += "; did you mean '" + near + "'?";
  msg += " known: " + join(valid);
  return msg;
}

std::vector<OutputField> select_fields(const ParticleSet& ps, const std::vector<std::string>& names,
                                       const std::string& what) {
  std::vector<OutputField> all = output_fields(ps);
  if (names.empty()) return all;
  for (const auto& n : names) {
    const std::string msg = unknown_field_message(ps, n, what);
    if (!msg.empty()) throw InputError(msg);
  }
  std::vector<OutputField> chosen;
  for (auto& f : all)
    for (const auto& n : names)
      if (f.name == n) {
        chosen.push_back(f);
        break;
      }
  return chosen;
}

void gather(const ParticleSet& ps, const OutputField& f, std::vector<double>& out) {
  const std::size_t n = ps.n_real;
  const auto nc = static_cast<std::size_t>(f.components);
  out.resize(n * nc);
  if (f.source == OutputField::Source::extra) {
    const ExtraField& x = ps.field(f.name);
    std::copy(x.data.begin(), x.data.begin() + static_cast<std::ptrdiff_t>(n * nc), out.begin());
    return;
  }
  if (nc == 1) {
    fill_core(ps, f.name, 0, out.data(), n);
    return;
  }
  const auto& src = f.name == "position" ? ps.x : ps.v;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < nc; ++k) out[i * nc + k] = src[k][i];
}

void gather_component(const ParticleSet& ps, const OutputField& f, int component,
                      std::vector<double>& out) {
  component_impl(ps, f, component, out);
}

void gather_component(const ParticleSet& ps, const OutputField& f, int component,
                      std::vector<float>& out) {
  component_impl(ps, f, component, out);
}

}  // namespace armando
