// The output fields of a ParticleSet, shared by every writer.
//
// Canonical order: position (3), velocity (3), rho, p, e, c, m, h, material, kind, id, then
// the extra fields registered with output=true, by name. Vectors always carry three
// components here; a writer that wants only the case's dimensions (CSV) drops the rest.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "armando/particles.hpp"

namespace armando {

struct OutputField {
  enum class Source { core, extra };
  enum class Storage { real, int32, int8, uint64 };  // native type in the ParticleSet

  std::string name;    // "position", "rho", "temperature", ...
  int components = 1;  // 3 for position and velocity; extras: as registered
  std::string unit;    // SI unit text, "" for dimensionless or an index
  Source source = Source::core;
  Storage storage = Storage::real;

  bool is_vector() const { return components == 3; }
};

// Every output field of `ps`, in canonical order.
std::vector<OutputField> output_fields(const ParticleSet& ps);

// The fields named in `names` (empty = all), in canonical order. An unknown name is an
// InputError listing the valid names (and the nearest one). `what` names the asker in the
// message ("writer 'csv'").
std::vector<OutputField> select_fields(const ParticleSet& ps, const std::vector<std::string>& names,
                                       const std::string& what = "output");

// "" when `name` is an output field of `ps`; otherwise the message select_fields throws.
std::string unknown_field_message(const ParticleSet& ps, const std::string& name,
                                  const std::string& what);

// Names that select_fields accepts for `ps` (for messages and `armando describe`).
std::vector<std::string> output_field_names(const ParticleSet& ps);

// Fill `out` with field values of the real particles [0, n_real), interleaved per particle
// (n_real * components values), converted to double.
void gather(const ParticleSet& ps, const OutputField& f, std::vector<double>& out);
// Fill `out` with one component of the field for [0, n_real) (component-blocked writers).
void gather_component(const ParticleSet& ps, const OutputField& f, int component,
                      std::vector<double>& out);
// The same converted to float (EnSight stores float32).
void gather_component(const ParticleSet& ps, const OutputField& f, int component,
                      std::vector<float>& out);

}  // namespace armando
