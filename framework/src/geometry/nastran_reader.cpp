// Nastran cards -> Mesh. Elements may name GRIDs defined later in the deck, so element
// nodes are resolved once every card has been read.
#include "armando/geometry/nastran_reader.hpp"

#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>

#include "armando/error.hpp"
#include "nastran_cards.hpp"

namespace armando::geometry {

namespace {

using detail::NastranCard;
using detail::NastranField;

enum class ElementKind { tet, tri, quad };

struct PendingElement {
  ElementKind kind;
  ElementOrigin origin;
  int property = 0;
  std::array<std::uint64_t, 4> grid{};
  std::array<int, 4> grid_line{};
};

class BulkReader {
 public:
  explicit BulkReader(const std::string& file) { mesh_.source = file; }

  void on_card(const NastranCard& card) {
    if (card.name == "GRID") {
      grid(card);
    } else if (card.name == "CTETRA") {
      element(card, ElementKind::tet, 4);
    } else if (card.name == "CTRIA3") {
      element(card, ElementKind::tri, 3);
    } else if (card.name == "CQUAD4") {
      element(card, ElementKind::quad, 4);
    } else if (card.name == "CHEXA" || card.name == "CPENTA" || card.name == "CPYRAM" ||
               card.name == "CTRIA6" || card.name == "CQUAD8") {
      ++skipped_[card.name];
    }
  }

  Mesh finish(const detail::SplitSummary& summary) {
    const std::string& file = mesh_.source;
    if (summary.cards == 0)
      throw InputError(SourceLocation{file, 1, 0},
                       "the file holds no bulk data cards (empty, or only comments)");
    if (pending_.empty())
      throw InputError(SourceLocation{file, summary.last_line, 0},
                       "no CTETRA, CTRIA3 or CQUAD4 cards in the file (" +
                           std::to_string(mesh_.nodes.size()) + " GRID cards)");
    for (const auto& e : pending_) resolve(e);
    if (!summary.saw_enddata)
      mesh_.warnings.push_back(file + ": no ENDDATA card; the file may be truncated");
    for (const auto& [name, count] : skipped_)
      mesh_.warnings.push_back(file + ": " + std::to_string(count) + " " + name +
                               " cards ignored (only CTETRA, CTRIA3 and CQUAD4 are read)");
    validate_mesh(mesh_);
    return std::move(mesh_);
  }

 private:
  int file_index(const std::string& file) {
    if (file == mesh_.source) return 0;
    for (std::size_t k = 0; k < mesh_.included_files.size(); ++k)
      if (mesh_.included_files[k] == file) return static_cast<int>(k) + 1;
    mesh_.included_files.push_back(file);
    return static_cast<int>(mesh_.included_files.size());
  }

  static std::string label(const NastranCard& card, std::uint64_t id) {
    return id ? card.name + " " + std::to_string(id) : card.name;
  }

  // Field `index` (0 = Nastran field 2); throws when the card ended before it.
  static const NastranField& present(const NastranCard& card, std::size_t index, std::uint64_t id,
                                     const char* what) {
    if (index < card.fields.size()) return card.fields[index];
    const int line = card.fields.empty() ? card.line : card.fields.back().line;
    throw InputError(SourceLocation{card.file, line, 0},
                     label(card, id) + ": " + what + " (field " + std::to_string(index + 2) +
                         ") is missing; the card ends early (truncated file?)");
  }

  [[noreturn]] static void bad_field(const NastranCard& card, const NastranField& f,
                                     std::size_t index, std::uint64_t id, const char* what,
                                     const char* expected) {
    throw InputError(SourceLocation{card.file, f.line, 0},
                     label(card, id) + ": " + what + " (field " + std::to_string(index + 2) +
                         ") '" + f.text.substr(0, 32) + "' is not " + expected);
  }

  static std::uint64_t positive_id(const NastranCard& card, std::size_t index, std::uint64_t id,
                                   const char* what) {
    const NastranField& f = present(card, index, id, what);
    if (f.text.empty())
      throw InputError(
          SourceLocation{card.file, f.line, 0},
          label(card, id) + ": " + what + " (field " + std::to_string(index + 2) + ") is blank");
    const auto v = parse_nastran_integer(f.text);
    if (!v || *v <= 0) bad_field(card, f, index, id, what, "a positive integer");
    return static_cast<std::uint64_t>(*v);
  }

  void grid(const NastranCard& card) {
    const std::uint64_t id = positive_id(card, 0, 0, "ID");
    if (card.fields.size() > 1 && !card.fields[1].text.empty()) {
      const auto cp = parse_nastran_integer(card.fields[1].text);
      if (!cp || *cp < 0) bad_field(card, card.fields[1], 1, id, "CP", "a coordinate system id");
      if (*cp != 0)
        throw InputError(SourceLocation{card.file, card.fields[1].line, 0},
                         label(card, id) + " gives its position in coordinate system CP = " +
                             card.fields[1].text +
                             "; only the basic system (CP blank or 0) is supported");
    }
    static const char* const names[3] = {"X1", "X2", "X3"};
    Vec3 x{};
    for (int k = 0; k < 3; ++k) {
      const NastranField& f = present(card, 2 + k, id, names[k]);
      if (f.text.empty()) continue;  // blank means 0.0
      const auto v = parse_nastran_real(f.text);
      if (!v) bad_field(card, f, 2 + k, id, names[k], "a real number");
      x[k] = *v;
    }
    const auto [it, fresh] = grid_index_.emplace(id, static_cast<Index>(mesh_.nodes.size()));
    if (!fresh)
      throw InputError(SourceLocation{card.file, card.line, 0},
                       label(card, id) + " is defined twice (first on line " +
                           std::to_string(grid_line_[it->second]) + ")");
    if (mesh_.nodes.size() >= std::numeric_limits<Index>::max())
      throw InputError(SourceLocation{card.file, card.line, 0}, "too many GRID cards");
    mesh_.nodes.push_back(x);
    mesh_.node_id.push_back(id);
    grid_line_.push_back(card.line);
  }

  void element(const NastranCard& card, ElementKind kind, int corners) {
    PendingElement e;
    e.kind = kind;
    const std::uint64_t id = positive_id(card, 0, 0, "EID");
    e.origin = ElementOrigin{id, card.line, file_index(card.file)};
    e.property = static_cast<int>(std::min<std::uint64_t>(id, std::numeric_limits<int>::max()));
    if (card.fields.size() > 1 && !card.fields[1].text.empty()) {
      const auto pid = parse_nastran_integer(card.fields[1].text);
      if (!pid || *pid <= 0 || *pid > std::numeric_limits<int>::max())
        bad_field(card, card.fields[1], 1, id, "PID", "a positive integer");
      e.property = static_cast<int>(*pid);
    }
    static const char* const names[10] = {"G1", "G2", "G3", "G4", "G5",
                                          "G6", "G7", "G8", "G9", "G10"};
    for (int k = 0; k < corners; ++k) {
      e.grid[k] = positive_id(card, 2 + k, id, names[k]);
      e.grid_line[k] = card.fields[2 + k].line;
    }
    if (kind == ElementKind::tet) {
      // 4 or 10 nodes; the midside nodes G5-G10 are checked but not kept.
      int count = corners;
      for (std::size_t k = 2 + corners; k < 12 && k < card.fields.size(); ++k) {
        if (card.fields[k].text.empty()) continue;
        positive_id(card, k, id, names[k - 2]);
        ++count;
      }
      if (count != 4 && count != 10)
        throw InputError(SourceLocation{card.file, card.fields.back().line, 0},
                         label(card, id) + " has " + std::to_string(count) +
                             " nodes; a CTETRA has 4 or 10 (continuation line missing?)");
    }
    pending_.push_back(e);
  }

  void resolve(const PendingElement& e) {
    const int corners = e.kind == ElementKind::tri ? 3 : 4;
    std::array<Index, 4> n{};
    for (int k = 0; k < corners; ++k) {
      const auto it = grid_index_.find(e.grid[k]);
      if (it == grid_index_.end()) {
        SourceLocation at = origin_location(mesh_, e.origin);
        at.line = e.grid_line[k];
        const char* word = e.kind == ElementKind::tet   ? "CTETRA"
                           : e.kind == ElementKind::tri ? "CTRIA3"
                                                        : "CQUAD4";
        throw InputError(at, std::string(word) + " " + std::to_string(e.origin.id) +
                                 " names GRID " + std::to_string(e.grid[k]) +
                                 ", which the file does not define");
      }
      n[k] = it->second;
    }
    switch (e.kind) {
      case ElementKind::tet:
        mesh_.tets.push_back(n);
        mesh_.tet_property.push_back(e.property);
        mesh_.tet_origin.push_back(e.origin);
        break;
      case ElementKind::tri:
        mesh_.tris.push_back({n[0], n[1], n[2]});
        mesh_.tri_property.push_back(e.property);
        mesh_.tri_origin.push_back(e.origin);
        break;
      case ElementKind::quad:
        mesh_.quads.push_back(n);
        mesh_.quad_property.push_back(e.property);
        mesh_.quad_origin.push_back(e.origin);
        break;
    }
  }

  Mesh mesh_;
  std::unordered_map<std::uint64_t, Index> grid_index_;
  std::vector<int> grid_line_;
  std::vector<PendingElement> pending_;
  std::map<std::string, std::size_t> skipped_;
};

}  // namespace

Mesh parse_nastran(std::string_view text, const std::string& file_name,
                   const NastranOptions& options) {
  BulkReader reader(file_name);
  const detail::CardHandler handler = [&](const NastranCard& c) { reader.on_card(c); };
  const auto summary = detail::split_nastran_cards(text, file_name, options, handler);
  return reader.finish(summary);
}

Mesh read_nastran(const std::filesystem::path& file, const NastranOptions& options) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(SourceLocation{file.string(), 0, 0}, "cannot open the mesh file");
  std::ostringstream buf;
  buf << in.rdbuf();
  return parse_nastran(buf.str(), file.string(), options);
}

}  // namespace armando::geometry
