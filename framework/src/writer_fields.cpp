#include "armando/writer_fields.hpp"

#include "armando/error.hpp"
#include "armando/io/fields.hpp"
#include "armando/stress_state.hpp"
#include "armando/temperature.hpp"

namespace armando {

void check_writer_fields(const Case& c, const ParticleSet& ps) {
  for (std::size_t i = 0; i < c.writers.size(); ++i) {
    const WriterChoice& w = c.writers[i];
    const std::string what =
        "output.writers[" + std::to_string(i) + "] (writer '" + w.model.type + "') fields";
    for (std::size_t k = 0; k < w.fields.size(); ++k) {
      const std::string msg = unknown_field_message(ps, w.fields[k], what);
      if (msg.empty()) continue;
      if (k < w.field_where.size()) throw InputError(w.field_where[k], msg);
      throw InputError(msg);
    }
  }
}

void add_model_output_fields(ParticleSet& ps, const Case& c) {
  if (has_strength(c.materials)) add_stress_fields(ps, c.dim);
  if (has_temperature(c.materials)) add_temperature_fields(ps);
}

}  // namespace armando
