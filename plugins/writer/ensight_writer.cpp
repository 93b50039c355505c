// EnSight Gold particles: one model part of `point` elements, per-node variables, a time set
// listing the snapshots' steps as file numbers (<case>.<step:06d>.geo, .<field>). C binary
// (float32, little-endian as the machine) or ASCII. The .case file is rewritten after each
// snapshot's data files exist, so it never names a missing file.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "armando/error.hpp"
#include "armando/io/atomic_file.hpp"
#include "armando/io/fields.hpp"
#include "armando/writer.hpp"

namespace armando {
namespace {

// Builds one EnSight file in memory in either encoding.
class EnsightBuffer {
 public:
  explicit EnsightBuffer(bool binary) : binary_(binary) {}

  void line(const std::string& s) {
    if (binary_) {
      char rec[80];
      std::memset(rec, ' ', sizeof rec);
      std::memcpy(rec, s.data(), std::min<std::size_t>(s.size(), sizeof rec));
      bytes_.append(rec, sizeof rec);
    } else {
      bytes_ += s;
      bytes_ += '\n';
    }
  }
  void integer(int v) {
    if (binary_) {
      bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
    } else {
      char b[16];
      std::snprintf(b, sizeof b, "%10d\n", v);
      bytes_ += b;
    }
  }
  void integers(const std::vector<int>& v) {
    if (binary_) {
      bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(int));
    } else {
      for (int x : v) integer(x);
    }
  }
  void reals(const std::vector<float>& v) {
    if (binary_) {
      bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
    } else {
      char b[24];
      for (float x : v) {
        std::snprintf(b, sizeof b, "%12.5e\n", static_cast<double>(x));
        bytes_ += b;
      }
    }
  }
  const std::string& bytes() const { return bytes_; }

 private:
  bool binary_;
  std::string bytes_;
};

class EnsightWriter final : public Writer {
 public:
  static std::vector<ParamSpec> parameters() {
    return {ParamSpec::choice("format", {"binary", "ascii"},
                              "C binary (float32, compact) or ASCII (e12.5, readable)")
                .def("binary")};
  }
  EnsightWriter(const Params& p, const ModelContext&) : binary_(p.string("format") == "binary") {}

  void open(const RunInfo& info) override {
    Writer::open(info);
    if (info.restart_step >= 0) read_earlier_index(info.restart_step);
  }

  void write(const Frame& f) override {
    const ParticleSet& ps = f.ps;
    std::vector<OutputField> fields = select_fields(ps, info_.fields, "writer 'ensight'");
    std::vector<Variable> vars = variables(fields);
    if (earlier_ > 0) {
      // The first snapshot after a restart: the earlier run's entries stay when they have
      // the same variables (else their files lack some: the index starts again), and those
      // at or after this step are superseded.
      std::vector<std::string> names;
      for (const auto& v : vars) names.push_back(v.name);
      if (names != earlier_vars_) earlier_ = 0;
      while (earlier_ > 0 && steps_[earlier_ - 1] >= f.step) --earlier_;
      steps_.resize(earlier_);
      times_.resize(earlier_);
      earlier_ = 0;
    }
    if (steps_.empty() || vars_.empty()) {
      vars_ = vars;
    } else if (!same(vars, vars_)) {
      throw RunError(
          "writer 'ensight': the set of fields changed between snapshots; an "
          "EnSight case needs the same variables at every time");
    }
    if (!steps_.empty() && f.step <= steps_.back())
      throw RunError("writer 'ensight': step " + std::to_string(f.step) +
                     " is not after the last written step " + std::to_string(steps_.back()));
    const std::string num = number(f.step);
    write_geometry(ps, file_for("geo", num));
    for (const auto& v : vars) write_variable(ps, v, file_for(v.ext, num));
    steps_.push_back(f.step);
    times_.push_back(f.time);
    write_case();
  }

 private:
  struct Variable {
    OutputField field;
    int component = -1;  // -1: the whole field (scalar or 3-vector); else one column
    std::string name;    // description in the case file (one token)
    std::string ext;     // file extension
    bool vector = false;
  };

  static bool same(const std::vector<Variable>& a, const std::vector<Variable>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a[i].name != b[i].name || a[i].vector != b[i].vector) return false;
    return true;
  }

  // Position is the geometry; every other field becomes a variable. Extras with neither 1
  // nor 3 components are split into one scalar per component (EnSight has no k-vectors).
  static std::vector<Variable> variables(const std::vector<OutputField>& fields) {
    std::vector<Variable> out;
    for (const auto& f : fields) {
      if (f.name == "position") continue;
      if (f.components == 1 || f.components == 3) {
        out.push_back({f, -1, f.name, f.name, f.components == 3});
      } else {
        for (int k = 0; k < f.components; ++k) {
          const std::string n = f.name + "_" + std::to_string(k);
          out.push_back({f, k, n, n, false});
        }
      }
    }
    return out;
  }

  static std::string number(long step) {
    char b[32];
    std::snprintf(b, sizeof b, "%06ld", step);
    return b;
  }
  std::string stem() const { return info_.case_name.empty() ? "particles" : info_.case_name; }
  std::string pattern(const std::string& ext) const { return stem() + ".******." + ext; }
  std::filesystem::path file_for(const std::string& ext, const std::string& num) const {
    return info_.output_dir / (stem() + "." + num + "." + ext);
  }

  void part_header(EnsightBuffer& b, const std::string& description) const {
    b.line(description);
    b.line("part");
    b.integer(1);
    b.line("coordinates");
  }

  void write_geometry(const ParticleSet& ps, const std::filesystem::path& path) const {
    const int n = count(ps);
    EnsightBuffer b(binary_);
    if (binary_) b.line("C Binary");
    b.line("armando particles");
    b.line("case " + stem());
    b.line("node id off");
    b.line("element id off");
    b.line("part");
    b.integer(1);
    b.line("particles");
    b.line("coordinates");
    b.integer(n);
    OutputField position;
    position.name = "position";
    position.components = 3;
    std::vector<float> col;
    for (int k = 0; k < 3; ++k) {
      gather_component(ps, position, k, col);
      b.reals(col);
    }
    b.line("point");
    b.integer(n);
    std::vector<int> conn(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) conn[static_cast<std::size_t>(i)] = i + 1;
    b.integers(conn);
    write_file_atomic(path, b.bytes());
  }

  void write_variable(const ParticleSet& ps, const Variable& v,
                      const std::filesystem::path& path) const {
    EnsightBuffer b(binary_);
    part_header(b, v.name + " of " + stem());
    std::vector<float> col;
    if (v.component >= 0) {
      gather_component(ps, v.field, v.component, col);
      b.reals(col);
    } else {
      for (int k = 0; k < v.field.components; ++k) {  // vectors: component-blocked
        gather_component(ps, v.field, k, col);
        b.reals(col);
      }
    }
    write_file_atomic(path, b.bytes());
  }

  static int count(const ParticleSet& ps) {
    if (ps.n_real > 2147483647u)
      throw RunError("writer 'ensight': " + std::to_string(ps.n_real) +
                     " particles exceed EnSight's 32-bit counts");
    return static_cast<int>(ps.n_real);
  }

  // The time set of the .case an earlier run left here: its steps up to `upto` whose
  // geometry file exists, and its variable names. A file that is not ours is ignored.
  void read_earlier_index(long upto) {
    std::ifstream in(info_.output_dir / (stem() + ".case"));
    if (!in) return;
    std::string line, section;
    std::vector<long> steps;
    std::vector<double> times;
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      if (line.rfind("VARIABLE", 0) == 0 || line.rfind("TIME", 0) == 0 ||
          line.rfind("GEOMETRY", 0) == 0 || line.rfind("FORMAT", 0) == 0) {
        section = line.substr(0, line.find_first_of(" \r"));
      } else if (line.rfind("filename numbers:", 0) == 0 || line.rfind("time values:", 0) == 0) {
        section = line.substr(0, line.find(':'));
      } else if (section == "VARIABLE" && line.find(" per node: 1 ") != std::string::npos) {
        std::string kind, per, node, set, name;
        ls >> kind >> per >> node >> set >> name;
        earlier_vars_.push_back(name);
      } else if (section == "filename numbers") {
        for (long v; ls >> v;) steps.push_back(v);
      } else if (section == "time values") {
        for (double v; ls >> v;) times.push_back(v);
      }
    }
    if (steps.size() != times.size()) return;
    for (std::size_t i = 0; i < steps.size(); ++i)
      if (steps[i] <= upto && std::filesystem::exists(file_for("geo", number(steps[i])))) {
        steps_.push_back(steps[i]);
        times_.push_back(times[i]);
      }
    earlier_ = steps_.size();
  }

  void write_case() const {
    std::string s =
        "FORMAT\ntype: ensight gold\n\nGEOMETRY\nmodel: 1 " + pattern("geo") + "\n\nVARIABLE\n";
    for (const auto& v : vars_)
      s += std::string(v.vector ? "vector" : "scalar") + " per node: 1 " + v.name + " " +
           pattern(v.ext) + "\n";
    s += "\nTIME\ntime set: 1\nnumber of steps: " + std::to_string(steps_.size()) +
         "\nfilename numbers:\n";
    for (std::size_t i = 0; i < steps_.size(); ++i)
      s += std::to_string(steps_[i]) + ((i % 8 == 7 || i + 1 == steps_.size()) ? "\n" : " ");
    s += "time values:\n";
    char b[32];
    for (std::size_t i = 0; i < times_.size(); ++i) {
      std::snprintf(b, sizeof b, "%.12g", times_[i]);
      s += b;
      s += (i % 6 == 5 || i + 1 == times_.size()) ? "\n" : " ";
    }
    write_file_atomic(info_.output_dir / (stem() + ".case"), s);
  }

  bool binary_;
  std::vector<Variable> vars_;
  std::vector<long> steps_;
  std::size_t earlier_ = 0;  // leading entries of steps_ from the run before a restart
  std::vector<std::string> earlier_vars_;
  std::vector<double> times_;
};

}  // namespace
}  // namespace armando

ARMANDO_REGISTER(armando::EnsightWriter, "ensight",
                 "EnSight Gold case (<case>.case) with the particles as point elements and every "
                 "field per node; C binary or ASCII; opens as a time series in ParaView")
