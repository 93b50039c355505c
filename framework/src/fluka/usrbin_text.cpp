// The text form usbrea prints (FORMAT statements of FLUKA's usbrea.f): a run banner, then per
// binning a header, "Data follow in a matrix ...", the values (E11.4, ten per line) and,
// for merged files, "Percentage errors follow ..." with the errors in percent. Values are
// found by their banners, not by line numbers (rdbin.f and flair print other headers).
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "armando/error.hpp"
#include "armando/fluka/usrbin.hpp"
#include "armando/geometry/nastran_reader.hpp"
#include "usrbin_detail.hpp"

namespace armando::fluka {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string_view::npos) {
      if (start < text.size()) lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  return lines;
}

std::vector<std::string_view> tokens(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    const std::size_t b = i;
    while (i < s.size() && !(s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    if (i > b) out.push_back(s.substr(b, i - b));
  }
  return out;
}

class TextReader {
 public:
  TextReader(std::string_view text, const std::string& file)
      : lines_(split_lines(text)), file_(file) {}

  [[noreturn]] void fail(std::size_t line, const std::string& msg) const {
    throw InputError(file_ + ":" + std::to_string(line + 1) + ": " + msg);
  }

  // A real (E11.4, also the exponent without E: "1.2345-100") taken from `s`.
  double real(std::string_view s, std::size_t line, const char* what) const {
    const auto v = geometry::parse_nastran_real(s);
    if (!v) fail(line, std::string(what) + ": '" + std::string(trim(s)) + "' is not a number");
    return *v;
  }
  long long integer(std::string_view s, std::size_t line, const char* what) const {
    const auto v = geometry::parse_nastran_real(s);
    if (!v || *v != std::floor(*v) || std::abs(*v) > 9e15)
      fail(line, std::string(what) + ": '" + std::string(trim(s)) + "' is not a whole number");
    return static_cast<long long>(*v);
  }
  // The text between `before` and `after` on a line (after may be "" for the rest).
  std::string_view between(std::string_view s, std::string_view before, std::string_view after,
                           std::size_t line, const char* what) const {
    const std::size_t a = s.find(before);
    if (a == std::string_view::npos)
      fail(line, std::string(what) + ": no '" + std::string(before) + "' on the line");
    std::string_view rest = s.substr(a + before.size());
    if (after.empty()) return rest;
    const std::size_t b = rest.find(after);
    if (b == std::string_view::npos)
      fail(line, std::string(what) + ": no '" + std::string(after) + "' on the line");
    return rest.substr(0, b);
  }

  Usrbin parse() {
    Usrbin u;
    u.form = Form::text;
    u.header_bytes = 0;
    std::size_t i = 0;
    while (i < lines_.size() && lines_[i].find("*****") == std::string_view::npos) {
      if (!trim(lines_[i]).empty())
        throw InputError(file_ +
                         ": not a USRBIN file: neither a Fortran unformatted binning (its first "
                         "record marker is not a run header's 116/120/124/128 bytes) nor the "
                         "text usbrea prints (line " +
                         std::to_string(i + 1) + " comes before the '*****  title  *****' line)");
      ++i;
    }
    if (i == lines_.size())
      throw InputError(file_ + ": not a USRBIN file: no '*****  title  *****' line");
    {
      std::string_view t = lines_[i];
      const std::size_t a = t.find("*****"), b = t.rfind("*****");
      u.title = std::string(trim(b > a ? t.substr(a + 5, b - a - 5) : t.substr(a + 5)));
    }
    for (++i; i < lines_.size() && trim(lines_[i]).empty(); ++i) {
    }
    if (i == lines_.size()) fail(i, "truncated: the file ends after the title");
    u.time = std::string(trim(lines_[i]));
    for (++i; i < lines_.size() && trim(lines_[i]).empty(); ++i) {
    }
    if (i == lines_.size() || lines_[i].find("particles followed") == std::string_view::npos)
      fail(std::min(i, lines_.size()),
           "expected 'Total number of particles followed N, for a total weight of W'");
    u.primaries = integer(between(lines_[i], "followed", ",", i, "particles followed"), i,
                          "particles followed");
    u.weight = real(between(lines_[i], "weight of", "", i, "total weight"), i, "total weight");
    for (++i; i < lines_.size();) {
      if (lines_[i].find("binning n.") != std::string_view::npos) {
        i = binning(i, u);
      } else {
        const std::string_view t = trim(lines_[i]);
        if (!t.empty() && t != "1")
          fail(i, "expected a binning header ('Cartesian binning n. ...'), found '" +
                      std::string(t.substr(0, 60)) + "'");
        ++i;
      }
    }
    if (u.detectors.empty()) fail(lines_.size(), "truncated: the file holds no binning");
    return u;
  }

 private:
  std::size_t binning(std::size_t i, Usrbin& u) {
    Detector d;
    const std::string_view h = lines_[i];
    const std::string_view kind = trim(h.substr(0, h.find("binning n.")));
    bool rz = false;
    if (kind == "Cartesian") {
      d.type = 0;
    } else if (kind == "R-Phi-Z") {
      d.type = 1;
    } else if (kind == "R - Z") {
      d.type = 1;
      rz = true;
    } else {
      fail(i, "binning kind '" + std::string(kind) +
                  "' is not read (known: Cartesian, R-Phi-Z, R - Z)");
    }
    d.number = static_cast<int>(
        integer(between(h, "binning n.", "\"", i, "binning number"), i, "binning number"));
    d.name = std::string(trim(between(h, "\"", "\"", i, "binning name")));
    d.quantity = static_cast<int>(integer(between(h, "particle n.", "", i, "generalized particle"),
                                          i, "generalized particle"));
    const std::size_t header_line = i;
    bool have[3] = {false, false, false};
    if (rz) {
      d.y = BinAxis{-std::numbers::pi, std::numbers::pi, 1};
      have[1] = true;
    }
    for (++i; i < lines_.size(); ++i) {
      const std::string_view t = trim(lines_[i]);
      if (t.find("coordinate:") != std::string_view::npos && t.size() > 1) {
        const char c = t.front();
        const int k = (c == 'X' || c == 'R') ? 0 : (c == 'Y' || c == 'P') ? 1 : c == 'Z' ? 2 : -1;
        if (k < 0) fail(i, "unknown coordinate line '" + std::string(t.substr(0, 40)) + "'");
        BinAxis& a = k == 0 ? d.x : k == 1 ? d.y : d.z;
        a.low = real(between(t, "from", "to", i, "coordinate"), i, "lower limit");
        const std::string_view unit = d.mesh() == Mesh::cylindrical && k == 1 ? "rad," : "cm,";
        a.high = real(between(t, " to ", unit, i, "coordinate"), i, "upper limit");
        a.n = static_cast<int>(integer(between(t, unit, "bins", i, "bin count"), i, "bin count"));
        have[k] = true;
      } else if (t.find("axis coordinates:") != std::string_view::npos) {
        d.y.low = real(between(t, "X =", ",", i, "axis X"), i, "axis X");
        d.y.high = real(between(t, "Y =", "cm", i, "axis Y"), i, "axis Y");
      } else if (t.find("Data follow") != std::string_view::npos) {
        break;
      } else if (!t.empty()) {
        fail(i, "unexpected line in the header of binning " + std::to_string(d.number) + ": '" +
                    std::string(t.substr(0, 60)) + "'");
      }
    }
    if (i == lines_.size())
      fail(i, "truncated: binning " + std::to_string(d.number) +
                  " has no 'Data follow in a matrix' line");
    for (int k = 0; k < 3; ++k)
      if (!have[k])
        fail(header_line, "binning " + std::to_string(d.number) + " lacks its " +
                              (k == 0   ? "first"
                               : k == 1 ? "second"
                                        : "Z") +
                              " coordinate line");
    detail::check_detector_shape(d, [&](const std::string& msg) { fail(header_line, msg); });
    detail::snap_phi(d);
    i = values(i + 1, d, d.values, 1.0, "values");
    // Errors, when the file came from a merged run.
    std::size_t j = i;
    while (j < lines_.size() && trim(lines_[j]).empty()) ++j;
    if (j < lines_.size() && lines_[j].find("Percentage errors follow") != std::string_view::npos)
      i = values(j + 1, d, d.errors, 0.01, "percentage errors");
    u.detectors.push_back(std::move(d));
    return i;
  }

  // Reads d.size() numbers starting at line i (descriptive lines before the first number
  // are read for the binning type); returns the line after the last value.
  std::size_t values(std::size_t i, Detector& d, std::vector<double>& out, double scale,
                     const char* what) {
    const std::size_t want = d.size();
    out.clear();
    out.reserve(want);
    for (; i < lines_.size() && out.size() < want; ++i) {
      const auto tok = tokens(lines_[i]);
      if (tok.empty()) continue;
      if (out.empty() && !geometry::parse_nastran_real(tok.front())) {
        const std::string_view t = trim(lines_[i]);
        if (t.find("accurate deposition") != std::string_view::npos) {
          d.type += d.type < 10 ? 10 : 0;
        } else if (t.find("symmetry") != std::string_view::npos) {
          const int base = d.mesh() == Mesh::cylindrical               ? 7
                           : t.find("+/- X") != std::string_view::npos ? 3
                           : t.find("+/- Y") != std::string_view::npos ? 4
                           : t.find("+/- Z") != std::string_view::npos ? 5
                                                                       : 6;
          d.type = base + (d.type >= 10 ? 10 : 0);
        } else if (t.find("track-length") == std::string_view::npos) {
          fail(i, std::string("expected the ") + what + " of binning " + std::to_string(d.number) +
                      ", found '" + std::string(t.substr(0, 60)) + "'");
        }
        continue;
      }
      for (auto s : tok) {
        if (out.size() == want)
          fail(i, std::string("more ") + what + " than binning " + std::to_string(d.number) +
                      "'s " + std::to_string(want) + " bins: wrong bin count");
        out.push_back(scale * real(s, i, what));
      }
    }
    if (out.size() < want)
      fail(i, "truncated: the file ends after " + std::to_string(out.size()) + " of the " +
                  std::to_string(want) + " " + what + " of binning " + std::to_string(d.number));
    // A following line of numbers means the header's bin count is too small.
    std::size_t j = i;
    while (j < lines_.size() && trim(lines_[j]).empty()) ++j;
    if (j < lines_.size()) {
      const auto tok = tokens(lines_[j]);
      if (geometry::parse_nastran_real(tok.front()) && trim(lines_[j]) != "1")
        fail(j, std::string("more ") + what + " than binning " + std::to_string(d.number) + "'s " +
                    std::to_string(want) + " bins: wrong bin count");
    }
    return i;
  }

  std::vector<std::string_view> lines_;
  const std::string& file_;
};

std::string e11_4(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%11.4E", v);
  return b;
}

std::string padded(const std::string& s, std::size_t n) {
  std::string t = s.substr(0, n);
  t.resize(n, ' ');
  return t;
}

void value_block(std::string& o, const std::vector<double>& v, double scale) {
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (k % 10 == 0) o += "     ";
    o += ' ' + e11_4(scale * v[k]);
    if (k % 10 == 9 || k + 1 == v.size()) o += '\n';
  }
}

}  // namespace

Usrbin detail::parse_text(std::string_view text, const std::string& file) {
  return TextReader(text, file).parse();
}

std::string format_usrbin_text(const Usrbin& u) {
  std::string o;
  char b[256];
  o += "\n *****  " + padded(u.title, 80) + "  *****\n\n";
  o += "          " + padded(u.time, 32) + "\n\n";
  // F15.0 printed through A14: right-justified, the trailing '.' cut off.
  std::snprintf(b, sizeof b, "%14lld.", u.primaries);
  std::string count(b);
  count = count.substr(count.size() - 15, 14);
  o += "          Total number of particles followed " + count + ", for a total weight of " +
       e11_4(u.weight) + "\n\n";
  for (const auto& d : u.detectors) {
    const bool cyl = d.mesh() == Mesh::cylindrical, rz = cyl && d.y.n == 1;
    const char* kind = !cyl ? "Cartesian" : rz ? "R - Z    " : "R-Phi-Z  ";
    std::snprintf(b, sizeof b, "1\n   %s binning n.%4d  \"%s\" , generalized particle n.%5d\n",
                  kind, d.number, padded(d.name, 10).c_str(), d.quantity);
    o += b;
    auto axis = [&](char c, const BinAxis& a, const char* unit) {
      std::snprintf(b, sizeof b, "      %c coordinate: from %s to %s %s, %5d bins (%s %s wide)\n",
                    c, e11_4(a.low).c_str(), e11_4(a.high).c_str(), unit, a.n,
                    e11_4(a.width()).c_str(), unit);
      o += b;
    };
    axis(cyl ? 'R' : 'X', d.x, "cm");
    if (!rz) axis(cyl ? 'P' : 'Y', d.y, cyl ? "rad" : "cm");
    axis('Z', d.z, "cm");
    if (rz)
      o += "      axis coordinates: X = " + e11_4(d.y.low) + ", Y = " + e11_4(d.y.high) + " cm\n";
    const char* matrix = !cyl ? "A(ix,iy,iz)" : rz ? "A(ir,iz)" : "A(ir,ip,iz)";
    o += std::string("      Data follow in a matrix ") + matrix +
         ", format (1(5x,1p,10(1x,e11.4)))\n\n";
    if (d.type >= 10) o += "      accurate deposition along the tracks requested\n";
    value_block(o, d.values, 1.0);
    if (!d.errors.empty()) {
      o += std::string("\n      Percentage errors follow in a matrix ") + matrix +
           ", format (1(5x,1p,10(1x,e11.4)))\n\n";
      value_block(o, d.errors, 100.0);
    }
  }
  return o;
}

}  // namespace armando::fluka
