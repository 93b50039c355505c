// Reading and writing the files of a legacy (ARMANDO 2008 / Liu & Liu) case folder:
// input.sph and the particle sets f_*.dat (real) and v_*.dat (virtual). Reading is tolerant
// about form (any whitespace, Fortran exponents 1.0D+03, blank lines, trailing junk) and
// strict about meaning (unknown keys, skipped or repeated indices, row counts that differ
// between the files of a set): every refusal is an InputError naming the file and line.
// Facts: shared reference "legacy-conventions.md"; the mapping tables are docs/legacy.md.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace armando::app::legacy {

// A number as old Fortran files write it: 1.5, 1.5e3, 0.1E+01, 1.0D+03, 2.d0. False if the
// text is not one (or is not finite).
bool parse_number(const std::string& text, double& value);

// The shortest text that reads back to exactly `v` (so round trips reproduce every number).
std::string exact_number(double v);

// One `KEY values...` setting of input.sph.
struct Setting {
  std::vector<double> values;
  std::vector<std::string> texts;  // the values as written, for comments in the new case
  int line = 0;
};

// One `MAT m first last v_first ... v_last` line.
struct MatLine {
  int material = 0;
  int first = 0, last = 0;
  std::vector<double> values;
  int line = 0;
};

struct InputSph {
  std::filesystem::path file;
  std::map<std::string, Setting> settings;
  std::vector<MatLine> mats;
  std::vector<std::string> notes;  // what was tolerated (junk ignored), for the report
  bool has(const std::string& key) const { return settings.count(key) != 0; }
  // The setting's first value as an integer code; `fallback` when absent.
  int code(const std::string& key, int fallback) const;
  double real(const std::string& key, double fallback) const;
};

// Keys of input.sph and how many values each takes (MAT is read apart).
const std::map<std::string, int>& input_keys();

// Read input.sph. Several keys may share a line (as the 2008 interface wrote them).
InputSph read_input_sph(const std::filesystem::path& file);

// One particle as the three files of a set give it.
struct Row {
  long index = 0;
  std::array<double, 3> x{0, 0, 0}, v{0, 0, 0};
  double m = 0, rho = 0, p = 0, e = 0, h = 0;
  int material = 0;
};

struct ParticleSetFiles {
  int dim = 0;
  std::vector<Row> rows;
};

// Read `<prefix>_xv.dat`, `<prefix>_state.dat`, `<prefix>_other.dat` in `dir` (prefix "f" for
// real particles, "v" for virtual). `first_index` is the index the set must start at (1 for
// f, n_real + 1 for v). `dim` 0 infers the dimension from the xv columns.
ParticleSetFiles read_particle_set(const std::filesystem::path& dir, const std::string& prefix,
                                   long first_index, int dim, std::vector<std::string>& notes);

// Write a set in the same layout (exact_number, so a round trip reproduces every value),
// each file atomically. RunError on failure.
void write_particle_set(const std::filesystem::path& dir, const std::string& prefix,
                        const ParticleSetFiles& set);

}  // namespace armando::app::legacy
