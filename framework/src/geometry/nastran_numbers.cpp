// Nastran field values: integers and the real forms of the NX Nastran guide
// (7.0  .7E1  0.7+1  .70+1  7.E+0  70.-1  1.5D-3  -1.5-3).
#include <charconv>
#include <cmath>
#include <string>

#include "armando/geometry/nastran_reader.hpp"

namespace armando::geometry {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// from_chars takes no leading '+'; the whole text must be used.
std::optional<double> whole_double(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return {};
  // Only digits, sign, point and exponent letters: keeps "inf", "nan" and hex out.
  for (char c : s)
    if (!((c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E'))
      return {};
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return {};
  return v;
}

}  // namespace

std::optional<double> parse_nastran_real(std::string_view field) {
  const std::string_view s = trim(field);
  if (s.empty() || s.size() > 64) return {};
  if (auto v = whole_double(s)) return v;
  // D for double precision, and an exponent sign without its E ("1.5-3").
  std::string t(s);
  bool has_exponent_letter = false;
  for (char& c : t) {
    if (c == 'D' || c == 'd') c = 'E';
    if (c == 'E' || c == 'e') has_exponent_letter = true;
  }
  if (!has_exponent_letter) {
    const auto pos = t.find_last_of("+-");
    if (pos == std::string::npos || pos == 0) return {};
    t.insert(pos, 1, 'E');
  }
  return whole_double(t);
}

std::optional<std::int64_t> parse_nastran_integer(std::string_view field) {
  std::string_view s = trim(field);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return {};
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return {};
  return v;
}

}  // namespace armando::geometry
