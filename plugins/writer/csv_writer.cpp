// CSV snapshots for 1D and small cases: <case>_<step:06d>.csv, one header row, one row per
// real particle. Numbers are written in the shortest form that reads back to the same double.
#include <charconv>
#include <cstdio>

#include "armando/io/atomic_file.hpp"
#include "armando/io/fields.hpp"
#include "armando/writer.hpp"

namespace armando {
namespace {

class CsvWriter final : public Writer {
 public:
  static std::vector<ParamSpec> parameters() { return {}; }
  CsvWriter(const Params&, const ModelContext&) {}

  void write(const Frame& f) override {
    const ParticleSet& ps = f.ps;
    std::vector<OutputField> fields = select_fields(ps, info_.fields, "writer 'csv'");
    if (info_.fields.empty()) {  // default columns: kind and id only on request
      std::erase_if(fields,
                    [](const OutputField& x) { return x.name == "kind" || x.name == "id"; });
    }
    const int dim = ps.dim;
    std::vector<std::string> header;
    std::vector<std::vector<double>> columns;
    for (const auto& field : fields) {
      const bool spatial = field.name == "position" || field.name == "velocity";
      const int nc = spatial ? dim : field.components;
      for (int k = 0; k < nc; ++k) {
        header.push_back(column_name(field, k));
        columns.emplace_back();
        gather_component(ps, field, k, columns.back());
      }
    }
    std::string text;
    text.reserve((ps.n_real + 1) * columns.size() * 24);
    for (std::size_t k = 0; k < header.size(); ++k) text += (k ? "," : "") + header[k];
    text += '\n';
    char buf[64];
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      for (std::size_t k = 0; k < columns.size(); ++k) {
        if (k) text += ',';
        const auto r = std::to_chars(buf, buf + sizeof buf, columns[k][i]);
        text.append(buf, r.ptr);
      }
      text += '\n';
    }
    char name[64];
    std::snprintf(name, sizeof name, "_%06ld.csv", f.step);
    write_file_atomic(info_.output_dir / (stem() + name), text);
  }

 private:
  std::string stem() const { return info_.case_name.empty() ? "snapshot" : info_.case_name; }

  static std::string column_name(const OutputField& f, int k) {
    static const char* axis[3] = {"x", "y", "z"};
    if (f.name == "position") return axis[k];
    if (f.name == "velocity") return std::string("v") + axis[k];
    if (f.components == 1) return f.name;
    return f.name + "_" + std::to_string(k);
  }
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::CsvWriter, "csv",
                 "CSV snapshot per output step (<case>_<step>.csv): columns x, y, z, vx, vy, vz, "
                 "rho, p, e, c, m, h, material, then extra fields; exact doubles")
