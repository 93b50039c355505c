#include "legacy_files.hpp"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "armando/error.hpp"
#include "armando/io/atomic_file.hpp"

namespace armando::app::legacy {

namespace fs = std::filesystem;

bool parse_number(const std::string& text, double& value) {
  if (text.empty()) return false;
  std::string t = text;
  for (char& ch : t)
    if (ch == 'D' || ch == 'd') ch = 'e';  // Fortran double-precision exponent
  // "2.e0" and "2.d0" are fine for strtod; a bare exponent letter ("1.0D") is not a number.
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(v)) return false;
  // strtod accepts "inf", "nan" and hex; old files hold neither.
  for (char ch : t)
    if (!(std::isdigit(static_cast<unsigned char>(ch)) || ch == '.' || ch == 'e' || ch == 'E' ||
          ch == '+' || ch == '-'))
      return false;
  value = v;
  return true;
}

std::string exact_number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

int InputSph::code(const std::string& key, int fallback) const {
  const auto it = settings.find(key);
  return it == settings.end() ? fallback : static_cast<int>(it->second.values.at(0));
}

double InputSph::real(const std::string& key, double fallback) const {
  const auto it = settings.find(key);
  return it == settings.end() ? fallback : it->second.values.at(0);
}

const std::map<std::string, int>& input_keys() {
  static const std::map<std::string, int> keys = {
      {"PA_SPH", 1},   {"NNPS", 1},     {"SLE", 1},     {"SKF", 1},      {"DENS_METHOD", 1},
      {"AVG_VEL", 1},  {"V_PART", 1},   {"G_PART", 1},  {"VISC", 1},     {"ART_VISC", 1},
      {"ART_HEAT", 1}, {"EXT_HEAT", 1}, {"GRAVITY", 1}, {"TIMESTEP", 1}, {"STEPS", 1},
      {"REFRESH", 1},  {"SAVESTEP", 1}, {"TRFLUKA", 3}, {"SFFLUKA", 1},  {"EFFLUKA", 1},
      {"NPFLUKA", 1},  {"DTFLUKA", 1}};
  return keys;
}

namespace {

struct Token {
  std::string text;
  int line = 0;
};

std::vector<std::vector<Token>> read_lines(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open");
  std::vector<std::vector<Token>> lines;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::vector<Token> toks;
    std::istringstream ss(line);
    std::string t;
    while (ss >> t) toks.push_back({t, n});
    lines.push_back(std::move(toks));
  }
  return lines;
}

bool is_key_like(const std::string& t) {
  if (t.empty() || !std::isupper(static_cast<unsigned char>(t[0]))) return false;
  for (char ch : t)
    if (!(std::isupper(static_cast<unsigned char>(ch)) ||
          std::isdigit(static_cast<unsigned char>(ch)) || ch == '_'))
      return false;
  return true;
}

bool is_integer(double v) { return std::floor(v) == v && std::fabs(v) < 1e15; }

std::string where(const fs::path& file, int line) {
  return file.string() + ":" + std::to_string(line);
}

// Tokens of the whole file in order, so values may continue on the next line.
class TokenStream {
 public:
  explicit TokenStream(std::vector<std::vector<Token>> lines) : lines_(std::move(lines)) {}
  bool next(Token& t) {
    while (l_ < lines_.size()) {
      if (k_ < lines_[l_].size()) {
        t = lines_[l_][k_++];
        return true;
      }
      ++l_;
      k_ = 0;
    }
    return false;
  }
  // The rest of the current line as text (and skip it).
  std::string rest_of_line() {
    std::string s;
    if (l_ < lines_.size()) {
      for (; k_ < lines_[l_].size(); ++k_) s += (s.empty() ? "" : " ") + lines_[l_][k_].text;
      ++l_;
      k_ = 0;
    }
    return s;
  }

 private:
  std::vector<std::vector<Token>> lines_;
  std::size_t l_ = 0, k_ = 0;
};

double need_number(TokenStream& ts, const fs::path& file, const std::string& what, int key_line) {
  Token t;
  if (!ts.next(t))
    throw InputError(where(file, key_line) + ": " + what + " is missing (the file ends)");
  double v = 0;
  if (!parse_number(t.text, v))
    throw InputError(where(file, t.line) + ": " + what + " must be a number, got '" + t.text + "'");
  return v;
}

}  // namespace

InputSph read_input_sph(const fs::path& file) {
  InputSph in;
  in.file = file;
  TokenStream ts(read_lines(file));
  std::vector<std::string> known;
  for (const auto& [k, n] : input_keys()) known.push_back(k);
  known.push_back("MAT");
  Token t;
  while (ts.next(t)) {
    const std::string& key = t.text;
    if (key == "MAT") {
      MatLine m;
      m.line = t.line;
      const double num = need_number(ts, file, "MAT: the material number", t.line);
      const double first = need_number(ts, file, "MAT: the first parameter index", t.line);
      const double last = need_number(ts, file, "MAT: the last parameter index", t.line);
      if (!is_integer(num) || !is_integer(first) || !is_integer(last) || first < 1 || last < first)
        throw InputError(where(file, t.line) +
                         ": MAT needs 'MAT material first last values...' with integers "
                         "1 <= first <= last");
      m.material = static_cast<int>(num);
      m.first = static_cast<int>(first);
      m.last = static_cast<int>(last);
      for (int k = m.first; k <= m.last; ++k)
        m.values.push_back(need_number(
            ts, file, "MAT " + std::to_string(m.material) + ": parameter " + std::to_string(k),
            t.line));
      in.mats.push_back(std::move(m));
      continue;
    }
    const auto it = input_keys().find(key);
    if (it == input_keys().end()) {
      if (is_key_like(key)) {
        const std::string near = nearest_match(key, known);
        throw InputError(where(file, t.line) + ": unknown key '" + key + "'" +
                         (near.empty() ? "" : "; did you mean '" + near + "'?") +
                         " known: " + join(known));
      }
      const std::string junk = key + " " + ts.rest_of_line();
      in.notes.push_back(where(file, t.line) + ": ignored text after the settings: '" +
                         junk.substr(0, junk.size() - (junk.back() == ' ' ? 1 : 0)) + "'");
      continue;
    }
    if (in.has(key))
      throw InputError(where(file, t.line) + ": " + key + " is given twice (first at line " +
                       std::to_string(in.settings[key].line) + ")");
    Setting s;
    s.line = t.line;
    for (int k = 0; k < it->second; ++k) {
      Token v;
      if (!ts.next(v)) throw InputError(where(file, t.line) + ": " + key + " has no value");
      double x = 0;
      if (!parse_number(v.text, x))
        throw InputError(where(file, v.line) + ": " + key + " needs a number, got '" + v.text +
                         "'");
      s.values.push_back(x);
      s.texts.push_back(v.text);
    }
    in.settings[key] = std::move(s);
  }
  return in;
}

namespace {

struct DataRow {
  std::vector<double> numbers;
  int line = 0;
  std::string junk;
};

// Non-blank lines of a data file: the leading numbers of each, and what follows them.
std::vector<DataRow> read_rows(const fs::path& file) {
  std::vector<DataRow> rows;
  for (auto& toks : read_lines(file)) {
    if (toks.empty()) continue;
    DataRow r;
    r.line = toks.front().line;
    std::size_t k = 0;
    for (; k < toks.size(); ++k) {
      double v = 0;
      if (!parse_number(toks[k].text, v)) break;
      r.numbers.push_back(v);
    }
    for (; k < toks.size(); ++k) r.junk += (r.junk.empty() ? "" : " ") + toks[k].text;
    rows.push_back(std::move(r));
  }
  return rows;
}

void need_file(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec))
    throw InputError(p.string() +
                     ": missing (a legacy particle set needs its _xv, _state and "
                     "_other files)");
}

// Check a data row's index and column count; extra numbers and text are noted once.
void check_row(const fs::path& file, const DataRow& r, std::size_t columns, long expected_index,
               std::vector<std::string>& notes, bool& noted) {
  if (r.numbers.size() < columns)
    throw InputError(where(file, r.line) + ": " + std::to_string(columns) +
                     " numbers expected, found " + std::to_string(r.numbers.size()) +
                     (r.junk.empty() ? "" : " before '" + r.junk + "'"));
  if (!is_integer(r.numbers[0]) || static_cast<long>(r.numbers[0]) != expected_index) {
    throw InputError(where(file, r.line) + ": particle index " +
                     std::to_string(static_cast<long long>(r.numbers[0])) + " where " +
                     std::to_string(expected_index) +
                     " was expected (indices must count up by one, without gaps or repeats)");
  }
  if ((r.numbers.size() > columns || !r.junk.empty()) && !noted) {
    notes.push_back(where(file, r.line) +
                    ": ignored values after the expected columns (first such line)");
    noted = true;
  }
}

}  // namespace

ParticleSetFiles read_particle_set(const fs::path& dir, const std::string& prefix, long first_index,
                                   int dim, std::vector<std::string>& notes) {
  const fs::path fxv = dir / (prefix + "_xv.dat");
  const fs::path fstate = dir / (prefix + "_state.dat");
  const fs::path fother = dir / (prefix + "_other.dat");
  need_file(fxv);
  need_file(fstate);
  need_file(fother);

  ParticleSetFiles set;
  auto xv = read_rows(fxv);
  if (xv.empty()) throw InputError(fxv.string() + ": empty (the first line is the particle count)");
  const DataRow head = xv.front();
  if (head.numbers.size() != 1 || !is_integer(head.numbers[0]) || head.numbers[0] < 0)
    throw InputError(where(fxv, head.line) + ": the first line must be the particle count");
  const auto n = static_cast<std::size_t>(head.numbers[0]);
  xv.erase(xv.begin());
  if (xv.size() != n)
    throw InputError(where(fxv, head.line) + ": the count says " + std::to_string(n) +
                     " particles but the file holds " + std::to_string(xv.size()) + " rows");
  if (dim == 0 && n > 0) {
    const std::size_t cols = xv.front().numbers.size();
    if (cols != 3 && cols != 5 && cols != 7)
      throw InputError(where(fxv, xv.front().line) + ": " + std::to_string(cols) +
                       " numbers; an _xv row is 'index x(1..d) v(1..d)' with d = 1, 2 or 3");
    dim = static_cast<int>((cols - 1) / 2);
  }
  set.dim = dim;
  set.rows.resize(n);
  bool noted = false;
  const auto d = static_cast<std::size_t>(dim);
  for (std::size_t k = 0; k < n; ++k) {
    check_row(fxv, xv[k], 1 + 2 * d, first_index + static_cast<long>(k), notes, noted);
    Row& r = set.rows[k];
    r.index = first_index + static_cast<long>(k);
    for (std::size_t a = 0; a < d; ++a) {
      r.x[a] = xv[k].numbers[1 + a];
      r.v[a] = xv[k].numbers[1 + d + a];
    }
  }
  const auto read_more = [&](const fs::path& file, std::size_t columns, auto&& take) {
    const auto rows = read_rows(file);
    if (rows.size() != n)
      throw InputError(file.string() + ": " + std::to_string(rows.size()) + " rows, but " +
                       fxv.filename().string() + " holds " + std::to_string(n) + " particles");
    bool note = false;
    for (std::size_t k = 0; k < n; ++k) {
      check_row(file, rows[k], columns, first_index + static_cast<long>(k), notes, note);
      take(set.rows[k], rows[k]);
    }
  };
  read_more(fstate, 5, [](Row& r, const DataRow& row) {
    r.m = row.numbers[1];
    r.rho = row.numbers[2];
    r.p = row.numbers[3];
    r.e = row.numbers[4];
  });
  read_more(fother, 3, [&](Row& r, const DataRow& row) {
    if (!is_integer(row.numbers[1]))
      throw InputError(where(fother, row.line) + ": the material number must be an integer");
    r.material = static_cast<int>(row.numbers[1]);
    r.h = row.numbers[2];
  });
  return set;
}

void write_particle_set(const fs::path& dir, const std::string& prefix,
                        const ParticleSetFiles& set) {
  // Built piece by piece (GCC 12 warns falsely on chains of string + string).
  std::string xv = std::to_string(set.rows.size()), st, ot;
  xv += '\n';
  const auto field = [](std::string& line, const std::string& text) {
    line += ' ';
    line += text;
  };
  for (const Row& r : set.rows) {
    const std::string idx = std::to_string(r.index);
    xv += idx;
    for (int a = 0; a < set.dim; ++a) field(xv, exact_number(r.x[a]));
    for (int a = 0; a < set.dim; ++a) field(xv, exact_number(r.v[a]));
    xv += '\n';
    st += idx;
    for (double v : {r.m, r.rho, r.p, r.e}) field(st, exact_number(v));
    st += '\n';
    ot += idx;
    field(ot, std::to_string(r.material));
    field(ot, exact_number(r.h));
    ot += '\n';
  }
  for (const auto& [name, text] :
       {std::pair{"_xv.dat", &xv}, {"_state.dat", &st}, {"_other.dat", &ot}}) {
    AtomicFile f(dir / (prefix + name));
    f.write(*text);
    f.commit();
  }
}

}  // namespace armando::app::legacy
