// Reading, checking and interpolating an EOS table (see eos_table.hpp).
#include "eos_table.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "armando/error.hpp"

namespace armando::eos_support {
namespace {

struct Token {
  std::string text;
  int line;
};

std::vector<Token> tokens_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError("eos table '" + file.string() + "' cannot be read");
  std::vector<Token> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    line = line.substr(0, line.find('#'));
    std::istringstream s(line);
    std::string t;
    while (s >> t) out.push_back({t, n});
  }
  return out;
}

// The cell index of x among increasing nodes (clamped to the edge cells) and the fraction t
// along it; t outside [0, 1] means x lies beyond the table.
std::size_t cell_of(const std::vector<double>& nodes, double x, double& t) {
  const auto it = std::upper_bound(nodes.begin(), nodes.end(), x);
  std::size_t i = static_cast<std::size_t>(it - nodes.begin());
  i = i == 0 ? 0 : std::min(i - 1, nodes.size() - 2);
  t = (x - nodes[i]) / (nodes[i + 1] - nodes[i]);
  return i;
}

}  // namespace

EosTable::EosTable(const std::filesystem::path& file, bool check_monotonic) : name_(file.string()) {
  const std::vector<Token> tok = tokens_of(file);
  std::size_t k = 0;
  auto where = [&](std::size_t at) {
    const int line = at < tok.size() ? tok[at].line : (tok.empty() ? 1 : tok.back().line);
    return name_ + ":" + std::to_string(line) + ": ";
  };
  auto number = [&](const std::string& what) {
    if (k >= tok.size())
      throw InputError(where(k) + "the table ends inside '" + what + "' (too few values)");
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(tok[k].text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != tok[k].text.size() || !std::isfinite(v))
      throw InputError(where(k) + "'" + tok[k].text + "' in '" + what + "' is not a finite number");
    ++k;
    return v;
  };
  auto expect = [&](const std::string& key) {
    if (k >= tok.size() || tok[k].text != key)
      throw InputError(where(k) + "expected '" + key + "'" +
                       (k < tok.size() ? ", got '" + tok[k].text + "'" : " (end of file)") +
                       "; sections in order: density N, energy M, pressure, sound_speed");
    ++k;
  };
  auto axis = [&](const std::string& key, const char* unit) {
    expect(key);
    const std::size_t at = k;
    const double n = number(key + " count");
    if (n < 2 || n != std::floor(n) || n > 1e6)
      throw InputError(where(at) + "'" + key + "' needs a whole number of nodes >= 2, got " +
                       tok[at].text);
    std::vector<double> v;
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
      const std::size_t here = k;
      v.push_back(number(key));
      if (!(v.back() > 0.0))
        throw InputError(where(here) + key + " node " + std::to_string(i + 1) + " = " +
                         tok[here].text + " " + unit +
                         " is not positive (the table is interpolated in log space)");
      if (i > 0 && !(v[i] > v[i - 1]))
        throw InputError(where(here) + key + " node " + std::to_string(i + 1) + " = " +
                         tok[here].text + " " + unit + " is not above node " + std::to_string(i) +
                         ": nodes must increase strictly");
    }
    return v;
  };
  rho_ = axis("density", "kg/m^3");
  e_ = axis("energy", "J/kg");
  const std::size_t n = rho_.size(), m = e_.size();
  std::vector<int> line_p(n * m), line_c(n * m);  // where each value stands, for messages
  auto values = [&](const std::string& key, std::vector<int>& line_of) {
    expect(key);
    std::vector<double> v(n * m);
    for (std::size_t i = 0; i < n * m; ++i) {
      line_of[i] = k < tok.size() ? tok[k].line : 0;
      v[i] = number(key);
    }
    return v;
  };
  std::vector<double> p = values("pressure", line_p);
  std::vector<double> c = values("sound_speed", line_c);
  if (k < tok.size())
    throw InputError(where(k) + "unexpected '" + tok[k].text + "' after the sound_speed values (" +
                     std::to_string(n * m) + " = " + std::to_string(n) + " x " + std::to_string(m) +
                     " expected)");
  auto node = [&](std::size_t i, std::size_t j) {
    std::ostringstream s;
    s.precision(10);
    s << "(rho " << rho_[i] << " kg/m^3, e " << e_[j] << " J/kg)";
    return s.str();
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j) {
      const std::size_t a = i * m + j;
      if (c[a] < 0.0)
        throw InputError(name_ + ":" + std::to_string(line_c[a]) + ": sound speed at " +
                         node(i, j) + " is negative");
      if (!check_monotonic) continue;
      if (i > 0 && p[a] < p[a - m])
        throw InputError(name_ + ":" + std::to_string(line_p[a]) +
                         ": pressure falls with density at " + node(i, j) +
                         " (set check_monotonic: false to accept it)");
      if (j > 0 && p[a] < p[a - 1])
        throw InputError(name_ + ":" + std::to_string(line_p[a]) +
                         ": pressure falls with energy at " + node(i, j) +
                         " (set check_monotonic: false to accept it)");
    }
  // Values that are all positive are interpolated in log too: a power law (an ideal gas)
  // is then reproduced exactly. Otherwise (tension, zero sound speed) linearly.
  log_p_ = std::all_of(p.begin(), p.end(), [](double x) { return x > 0.0; });
  log_c_ = std::all_of(c.begin(), c.end(), [](double x) { return x > 0.0; });
  if (log_p_)
    for (double& x : p) x = std::log(x);
  if (log_c_)
    for (double& x : c) x = std::log(x);
  vp_ = std::move(p);
  vc_ = std::move(c);
  for (double r : rho_) lx_.push_back(std::log(r));
  for (double x : e_) ly_.push_back(std::log(x));
}

bool EosTable::lookup(double rho, double e, bool extrapolate, double& p, double& c) const {
  if (!(rho > 0.0) || !(e > 0.0)) return false;
  double tx = 0.0, ty = 0.0;
  const std::size_t i = cell_of(lx_, std::log(rho), tx), j = cell_of(ly_, std::log(e), ty);
  // Rounding of the logs at the end nodes themselves stays inside.
  constexpr double eps = 1e-12;
  if (!extrapolate && (tx < -eps || tx > 1.0 + eps || ty < -eps || ty > 1.0 + eps)) return false;
  const std::size_t m = ly_.size(), a = i * m + j;
  auto bilinear = [&](const std::vector<double>& v) {
    return (1.0 - tx) * ((1.0 - ty) * v[a] + ty * v[a + 1]) +
           tx * ((1.0 - ty) * v[a + m] + ty * v[a + m + 1]);
  };
  const double vp = bilinear(vp_), vc = bilinear(vc_);
  p = log_p_ ? std::exp(vp) : vp;
  c = log_c_ ? std::exp(vc) : vc;
  if (c < 0.0) c = 0.0;  // linear extrapolation of c may cross zero
  return true;
}

}  // namespace armando::eos_support
