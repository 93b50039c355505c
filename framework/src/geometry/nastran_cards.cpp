#include "nastran_cards.hpp"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "armando/error.hpp"

namespace armando::geometry::detail {

namespace {

constexpr int kMaxIncludeDepth = 8;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

// Text safe to quote in a message: non-printable bytes as \xNN, at most 24 characters.
std::string printable(std::string_view s) {
  std::string out;
  for (char ch : s.substr(0, 24)) {
    const auto u = static_cast<unsigned char>(ch);
    if (u >= 32 && u < 127) {
      out += ch;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", u);
      out += buf;
    }
  }
  if (s.size() > 24) out += "...";
  return out;
}

bool is_begin_bulk(std::string_view line) {
  const std::string u = upper(trim(line));
  if (u.rfind("BEGIN", 0) != 0) return false;
  return trim(std::string_view(u).substr(5)).rfind("BULK", 0) == 0;
}

bool has_begin_bulk(std::string_view text) {
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    if (is_begin_bulk(text.substr(pos, end - pos))) return true;
    pos = end + 1;
  }
  return false;
}

bool valid_card_name(std::string_view name) {
  if (name.empty() || name.size() > 8) return false;
  if (!std::isalpha(static_cast<unsigned char>(name[0]))) return false;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) return false;
  return true;
}

// Tabs to 8-column stops, as fixed-field Nastran reads them.
std::string expand_tabs(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '\t') {
      do out += ' ';
      while (out.size() % 8 != 0);
    } else {
      out += c;
    }
  }
  return out;
}

class Splitter {
 public:
  Splitter(const NastranOptions& options, const CardHandler& on_card)
      : options_(options), on_card_(on_card) {}

  void feed(std::string_view text, const std::string& file, int depth) {
    bool before_bulk = has_begin_bulk(text);
    int line_no = 0;
    std::size_t pos = 0;
    while (pos < text.size() && !summary.saw_enddata) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string_view::npos) end = text.size();
      std::string_view line = text.substr(pos, end - pos);
      pos = end + 1;
      ++line_no;
      if (depth == 0) summary.last_line = line_no;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      check_text(line, file, line_no);
      if (before_bulk) {
        before_bulk = !is_begin_bulk(line);
        continue;
      }
      if (const auto dollar = line.find('$'); dollar != std::string_view::npos)
        line = line.substr(0, dollar);
      if (trim(line).empty() || is_begin_bulk(line)) continue;
      if (is_include(line)) {
        include(line, file, line_no, depth);
        continue;
      }
      take_line(line, file, line_no);
    }
  }

  void finish() { flush(); }

  SplitSummary summary;

 private:
  static void check_text(std::string_view line, const std::string& file, int line_no) {
    for (std::size_t i = 0; i < line.size(); ++i) {
      const auto u = static_cast<unsigned char>(line[i]);
      if ((u < 32 && u != '\t') || u == 127) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "0x%02X", u);
        throw InputError(
            SourceLocation{file, line_no, static_cast<int>(i) + 1},
            std::string("byte ") + buf + " is not text; is this a Nastran bulk data file?");
      }
    }
  }

  static bool is_include(std::string_view line) {
    const std::string u = upper(trim(line));
    return u.rfind("INCLUDE", 0) == 0 && u.size() > 7 && (u[7] == ' ' || u[7] == '\'');
  }

  void include(std::string_view line, const std::string& file, int line_no, int depth) {
    flush();
    const SourceLocation here{file, line_no, 0};
    if (!options_.allow_include) throw InputError(here, "INCLUDE is not allowed here");
    if (depth >= kMaxIncludeDepth)
      throw InputError(here, "INCLUDE nested more than " + std::to_string(kMaxIncludeDepth) +
                                 " deep (does a file include itself?)");
    const auto q1 = line.find('\'');
    const auto q2 = q1 == std::string_view::npos ? q1 : line.find('\'', q1 + 1);
    if (q2 == std::string_view::npos)
      throw InputError(here, "INCLUDE needs a file name in single quotes: INCLUDE 'part.bdf'");
    const std::filesystem::path name(std::string(line.substr(q1 + 1, q2 - q1 - 1)));
    const auto path = name.is_absolute() ? name : std::filesystem::path(file).parent_path() / name;
    std::ifstream in(path, std::ios::binary);
    if (!in)
      throw InputError(here, "INCLUDE '" + name.string() + "': cannot open " + path.string());
    std::ostringstream buf;
    buf << in.rdbuf();
    feed(buf.str(), path.string(), depth + 1);
  }

  void take_line(std::string_view raw, const std::string& file, int line_no) {
    const bool free = raw.find(',') != std::string_view::npos;
    std::string line = free ? std::string(raw) : expand_tabs(raw);
    if (free) {
      for (char& c : line)
        if (c == '\t') c = ' ';
    } else if (line.size() > 72) {
      line.resize(72);  // columns 73-80 hold the continuation label
    }
    const std::string_view first =
        trim(std::string_view(line).substr(0, free ? line.find(',') : 8));
    const bool continuation = first.empty() || first[0] == '+' || first[0] == '*';
    bool large_line = false;
    if (continuation) {
      if (!has_current_)
        throw InputError(SourceLocation{file, line_no, 0},
                         "continuation line with no card before it");
      large_line = !first.empty() && first[0] == '*';
    } else {
      flush();
      large_line = first.back() == '*';
      const std::string name = upper(large_line ? first.substr(0, first.size() - 1) : first);
      if (!valid_card_name(name))
        throw InputError(
            SourceLocation{file, line_no, 1},
            "'" + printable(first) + "' is not a Nastran card name; is this a bulk data file?");
      if (name == "ENDDATA") {
        summary.saw_enddata = true;
        return;
      }
      current_ = NastranCard{};
      current_.name = name;
      current_.large = large_line;
      current_.file = file;
      current_.line = line_no;
      boundary_ = 0;
      has_current_ = true;
    }
    const int slots = large_line ? 4 : 8;
    current_.fields.resize(boundary_, NastranField{"", line_no});
    boundary_ += slots;
    if (free) {
      std::size_t p = line.find(',') + 1;
      for (int s = 0; s < slots && p <= line.size(); ++s) {
        std::size_t q = line.find(',', p);
        if (q == std::string::npos) q = line.size();
        current_.fields.push_back(
            {std::string(trim(std::string_view(line).substr(p, q - p))), line_no});
        p = q + 1;
      }
    } else {
      const std::size_t width = large_line ? 16 : 8;
      for (int s = 0; s < slots; ++s) {
        const std::size_t start = 8 + static_cast<std::size_t>(s) * width;
        if (start >= line.size()) break;
        current_.fields.push_back(
            {std::string(trim(std::string_view(line).substr(start, width))), line_no});
      }
    }
  }

  void flush() {
    if (!has_current_) return;
    has_current_ = false;
    ++summary.cards;
    on_card_(current_);
  }

  const NastranOptions& options_;
  const CardHandler& on_card_;
  NastranCard current_;
  bool has_current_ = false;
  int boundary_ = 0;
};

}  // namespace

SplitSummary split_nastran_cards(std::string_view text, const std::string& file,
                                 const NastranOptions& options, const CardHandler& on_card) {
  Splitter s(options, on_card);
  s.feed(text, file, 0);
  s.finish();
  return s.summary;
}

}  // namespace armando::geometry::detail
