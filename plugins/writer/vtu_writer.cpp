// VTK XML snapshots: <case>_<step:06d>.vtu (UnstructuredGrid, one vertex cell per particle,
// every field as point data) and <case>.pvd, the time series every VTK tool opens
// (ParaView, VisIt, PyVista, vtk's own readers). Values are written as text in the shortest
// form that reads back to the same double, so a conversion through VTU loses nothing.
#include <charconv>
#include <cstdio>

#include "armando/io/atomic_file.hpp"
#include "armando/io/fields.hpp"
#include "armando/writer.hpp"

namespace armando {
namespace {

void append_number(std::string& s, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  s.append(buf, r.ptr);
}

class VtuWriter final : public Writer {
 public:
  static std::vector<ParamSpec> parameters() { return {}; }
  VtuWriter(const Params&, const ModelContext&) {}

  void write(const Frame& f) override {
    const ParticleSet& ps = f.ps;
    std::vector<OutputField> fields = select_fields(ps, info_.fields, "writer 'vtu'");
    const std::size_t n = ps.n_real;
    const std::string ns = std::to_string(n);
    std::string s =
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
        "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n <UnstructuredGrid>\n"
        "  <FieldData>\n   <DataArray type=\"Float64\" Name=\"TimeValue\" "
        "NumberOfTuples=\"1\" format=\"ascii\">";
    append_number(s, f.time);
    s += "</DataArray>\n  </FieldData>\n  <Piece NumberOfPoints=\"" + ns + "\" NumberOfCells=\"" +
         ns + "\">\n   <Points>\n";
    std::vector<double> values;
    gather(ps, output_fields(ps).front(), values);  // position, whatever the selection
    data_array(s, "position", 3, values);
    s += "   </Points>\n   <PointData>\n";
    for (const auto& field : fields) {
      if (field.name == "position") continue;
      gather(ps, field, values);
      data_array(s, field.name, field.components, values);
    }
    s += "   </PointData>\n   <Cells>\n";
    std::string conn, offs, types;
    for (std::size_t i = 0; i < n; ++i) {
      conn += std::to_string(i) + (i + 1 < n ? " " : "");
      offs += std::to_string(i + 1) + (i + 1 < n ? " " : "");
      types += i + 1 < n ? "1 " : "1";  // VTK_VERTEX
    }
    s += "    <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">" + conn +
         "</DataArray>\n    <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">" + offs +
         "</DataArray>\n    <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">" + types +
         "</DataArray>\n   </Cells>\n  </Piece>\n </UnstructuredGrid>\n</VTKFile>\n";
    char name[64];
    std::snprintf(name, sizeof name, "_%06ld.vtu", f.step);
    const std::string file = stem() + name;
    write_file_atomic(info_.output_dir / file, s);
    series_.push_back({file, f.time});
    write_pvd();
  }

 private:
  struct Entry {
    std::string file;
    double time;
  };
  std::string stem() const { return info_.case_name.empty() ? "particles" : info_.case_name; }

  static void data_array(std::string& s, const std::string& name, int components,
                         const std::vector<double>& v) {
    s += "    <DataArray type=\"Float64\" Name=\"" + name + "\" NumberOfComponents=\"" +
         std::to_string(components) + "\" format=\"ascii\">";
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (k) s += ' ';
      append_number(s, v[k]);
    }
    s += "</DataArray>\n";
  }

  void write_pvd() const {
    std::string s =
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n <Collection>\n";
    for (const auto& e : series_) {
      s += "  <DataSet timestep=\"";
      append_number(s, e.time);
      s += "\" part=\"0\" file=\"" + e.file + "\"/>\n";
    }
    s += " </Collection>\n</VTKFile>\n";
    write_file_atomic(info_.output_dir / (stem() + ".pvd"), s);
  }

  std::vector<Entry> series_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::VtuWriter, "vtu",
                 "VTK XML snapshots (<case>_<step>.vtu, vertex cells, every field as point "
                 "data, exact doubles) and the <case>.pvd time series")
