#include "armando/geometry/gmsh_reader.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>

#include "armando/error.hpp"

namespace armando::geometry {

namespace {

// Whitespace-separated tokens with the line each one is on.
class Tokens {
 public:
  Tokens(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}

  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }

  std::string_view next(const char* what) {
    skip_space();
    if (pos_ >= text_.size())
      throw InputError(
          here(), std::string("the file ends where ") + what + " was expected (truncated file?)");
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }

  // Rest of the current line (for $PhysicalNames and unknown sections).
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }

  std::int64_t integer(const char* what, std::int64_t lo = std::numeric_limits<std::int64_t>::min(),
                       std::int64_t hi = std::numeric_limits<std::int64_t>::max()) {
    const std::string_view t = next(what);
    std::int64_t v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size())
      throw InputError(here(), std::string("expected ") + what + " (an integer), found '" +
                                   std::string(t.substr(0, 32)) + "'");
    if (v < lo || v > hi)
      throw InputError(here(), std::string(what) + " " + std::to_string(v) + " is out of range");
    return v;
  }

  double real(const char* what) {
    const std::string_view t = next(what);
    double v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v))
      throw InputError(here(), std::string("expected ") + what + " (a real number), found '" +
                                   std::string(t.substr(0, 32)) + "'");
    return v;
  }

  void expect(std::string_view word) {
    const std::string_view t = next(std::string(word).c_str());
    if (t != word)
      throw InputError(here(), "expected " + std::string(word) + ", found '" +
                                   std::string(t.substr(0, 32)) + "'");
  }

  SourceLocation here() const { return SourceLocation{file_, line_, 0}; }
  int line() const { return line_; }
  // Upper bound on how many more items the text can hold (guards allocations).
  std::size_t remaining() const { return text_.size() - pos_; }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }

  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

// Nodes per element for the gmsh element types (gmsh reference manual, "MSH file format").
int nodes_per_element(int type) {
  static const int count[] = {0, 2,  3,  4,  4, 8,  6,  5,  3,  6,  9, 10, 27, 18, 14, 1,
                              8, 20, 15, 13, 9, 10, 12, 15, 15, 21, 4, 5,  6,  20, 35, 56};
  return type > 0 && type < static_cast<int>(std::size(count)) ? count[type] : 0;
}

enum class Shape { tet, tri, quad, other_volume, lower };

Shape shape_of(int type) {
  switch (type) {
    case 4:
    case 11:
    case 29:
    case 30:
    case 31:
      return Shape::tet;
    case 2:
    case 9:
    case 20:
    case 21:
    case 22:
    case 23:
    case 24:
    case 25:
      return Shape::tri;
    case 3:
    case 10:
    case 16:
      return Shape::quad;
    case 5:
    case 6:
    case 7:
    case 12:
    case 13:
    case 14:
    case 17:
    case 18:
    case 19:
      return Shape::other_volume;
    default:
      return Shape::lower;
  }
}

class MshReader {
 public:
  MshReader(std::string_view text, const std::string& file) : tok_(text, file) {
    mesh_.source = file;
    mesh_.tet_word = "tetrahedron";
    mesh_.tri_word = "triangle";
    mesh_.quad_word = "quadrangle";
  }

  Mesh read() {
    if (tok_.at_end()) throw InputError(SourceLocation{mesh_.source, 1, 0}, "the file is empty");
    bool format = false, nodes = false, elements = false;
    while (!tok_.at_end()) {
      const int line = tok_.line();
      const std::string section(tok_.next("a section"));
      if (section.empty() || section[0] != '$')
        throw InputError(tok_.here(), "expected a section such as $Nodes, found '" +
                                          section.substr(0, 32) + "'; is this a gmsh .msh file?");
      if (!format && section != "$MeshFormat")
        throw InputError(tok_.here(), "a .msh file starts with $MeshFormat, found '" +
                                          section.substr(0, 32) + "'");
      if (section == "$MeshFormat") {
        read_format();
        format = true;
      } else if (section == "$Entities") {
        read_entities();
      } else if (section == "$Nodes") {
        read_nodes();
        nodes = true;
      } else if (section == "$Elements") {
        if (!nodes) throw InputError(tok_.here(), "$Elements comes before $Nodes");
        read_elements();
        elements = true;
      } else {
        skip_section(section, line);
      }
    }
    if (!nodes || !elements)
      throw InputError(tok_.here(), std::string("the file has no ") +
                                        (nodes ? "$Elements" : "$Nodes") + " section");
    for (const auto& [what, n] : skipped_)
      mesh_.warnings.push_back(mesh_.source + ": " + std::to_string(n) + " " + what +
                               " ignored (only tetrahedra, triangles and quadrangles are read)");
    validate_mesh(mesh_);
    return std::move(mesh_);
  }

 private:
  void read_format() {
    const std::string version(tok_.next("the format version"));
    if (version.rfind("4.1", 0) != 0)
      throw InputError(tok_.here(), "msh format version " + version.substr(0, 16) +
                                        " is not supported; write 4.1 (gmsh -format msh41)");
    const auto file_type = tok_.integer("the file type");
    tok_.integer("the data size");
    if (file_type != 0)
      throw InputError(tok_.here(),
                       "binary .msh files are not supported; write ASCII "
                       "(gmsh -format msh41 without -bin)");
    tok_.expect("$EndMeshFormat");
  }

  void skip_section(const std::string& section, int line) {
    const std::string end = "$End" + section.substr(1);
    for (;;) {
      if (tok_.at_end())
        throw InputError(SourceLocation{mesh_.source, line, 0},
                         "section " + section + " has no " + end + " (truncated file?)");
      if (tok_.next("a section end") == end) return;
    }
  }

  // Physical tag of each entity (dim, tag), when it has one.
  void read_entities() {
    std::int64_t count[4];
    for (auto& c : count) c = tok_.integer("an entity count", 0, 1 << 30);
    for (int dim = 0; dim < 4; ++dim) {
      for (std::int64_t e = 0; e < count[dim]; ++e) {
        const auto tag = tok_.integer("an entity tag");
        for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) tok_.real("an entity bounding box");
        const auto nphys = tok_.integer("a physical tag count", 0, 1 << 20);
        for (std::int64_t k = 0; k < nphys; ++k) {
          const auto phys = tok_.integer("a physical tag", std::numeric_limits<int>::min(),
                                         std::numeric_limits<int>::max());
          if (k == 0) physical_[{dim, tag}] = static_cast<int>(phys);
        }
        if (dim > 0) {
          const auto nbound = tok_.integer("a bounding entity count", 0, 1 << 30);
          for (std::int64_t k = 0; k < nbound; ++k) tok_.integer("a bounding entity tag");
        }
      }
    }
    tok_.expect("$EndEntities");
  }

  void read_nodes() {
    const auto blocks = tok_.integer("the number of node blocks", 0, 1 << 30);
    const auto total =
        tok_.integer("the number of nodes", 0, std::numeric_limits<Index>::max() - 1);
    tok_.integer("the smallest node tag");
    tok_.integer("the largest node tag");
    mesh_.nodes.reserve(
        std::min<std::size_t>(static_cast<std::size_t>(total), tok_.remaining() / 6));
    for (std::int64_t b = 0; b < blocks; ++b) {
      const auto dim = tok_.integer("an entity dimension", 0, 3);
      tok_.integer("an entity tag");
      const auto parametric = tok_.integer("the parametric flag", 0, 1);
      const auto n = tok_.integer("the number of nodes in the block", 0, total);
      const std::size_t first = mesh_.node_id.size();
      for (std::int64_t k = 0; k < n; ++k) {
        const auto tag = tok_.integer("a node tag", 1);
        if (!node_index_.emplace(tag, static_cast<Index>(mesh_.node_id.size())).second)
          throw InputError(tok_.here(), "node " + std::to_string(tag) + " is defined twice");
        mesh_.node_id.push_back(static_cast<std::uint64_t>(tag));
      }
      for (std::int64_t k = 0; k < n; ++k) {
        Vec3 x;
        for (double& c : x) c = tok_.real("a node coordinate");
        if (parametric)
          for (std::int64_t u = 0; u < dim; ++u) tok_.real("a parametric coordinate");
        mesh_.nodes.push_back(x);
      }
      if (mesh_.node_id.size() - first != static_cast<std::size_t>(n))
        throw InputError(tok_.here(), "node block size mismatch");
    }
    if (mesh_.nodes.size() != static_cast<std::size_t>(total))
      throw InputError(tok_.here(), "$Nodes announces " + std::to_string(total) +
                                        " nodes but its blocks hold " +
                                        std::to_string(mesh_.nodes.size()));
    tok_.expect("$EndNodes");
  }

  void read_elements() {
    const auto blocks = tok_.integer("the number of element blocks", 0, 1 << 30);
    tok_.integer("the number of elements", 0);
    tok_.integer("the smallest element tag");
    tok_.integer("the largest element tag");
    for (std::int64_t b = 0; b < blocks; ++b) {
      const auto dim = tok_.integer("an entity dimension", 0, 3);
      const auto entity = tok_.integer("an entity tag");
      const auto type = static_cast<int>(tok_.integer("an element type", 0, 1000));
      const auto n = tok_.integer("the number of elements in the block", 0,
                                  static_cast<std::int64_t>(tok_.remaining()));
      const int per = nodes_per_element(type);
      if (per == 0)
        throw InputError(tok_.here(), "element type " + std::to_string(type) + " is not known");
      const Shape shape = shape_of(type);
      const auto phys = physical_.find({static_cast<int>(dim), entity});
      const int property = phys != physical_.end() ? phys->second
                           : entity > std::numeric_limits<int>::max()
                               ? std::numeric_limits<int>::max()
                               : static_cast<int>(entity);
      if (shape == Shape::other_volume)
        skipped_["volume elements of type " + std::to_string(type)] += n;
      for (std::int64_t e = 0; e < n; ++e) {
        const auto tag = tok_.integer("an element tag", 1);
        const int line = tok_.line();
        std::array<Index, 4> corner{};
        for (int k = 0; k < per; ++k) {
          const auto node = tok_.integer("a node tag", 1);
          if (k >= 4) continue;
          const auto it = node_index_.find(node);
          if (it == node_index_.end())
            throw InputError(tok_.here(), "element " + std::to_string(tag) + " names node " +
                                              std::to_string(node) +
                                              ", which $Nodes does not define");
          corner[k] = it->second;
        }
        const ElementOrigin origin{static_cast<std::uint64_t>(tag), line, 0};
        add(shape, corner, property, origin);
      }
    }
    tok_.expect("$EndElements");
  }

  void add(Shape shape, const std::array<Index, 4>& n, int property, const ElementOrigin& o) {
    switch (shape) {
      case Shape::tet:
        mesh_.tets.push_back(n);
        mesh_.tet_property.push_back(property);
        mesh_.tet_origin.push_back(o);
        break;
      case Shape::tri:
        mesh_.tris.push_back({n[0], n[1], n[2]});
        mesh_.tri_property.push_back(property);
        mesh_.tri_origin.push_back(o);
        break;
      case Shape::quad:
        mesh_.quads.push_back(n);
        mesh_.quad_property.push_back(property);
        mesh_.quad_origin.push_back(o);
        break;
      default:
        break;
    }
  }

  Tokens tok_;
  Mesh mesh_;
  std::unordered_map<std::int64_t, Index> node_index_;
  std::map<std::pair<int, std::int64_t>, int> physical_;
  std::map<std::string, std::int64_t> skipped_;
};

}  // namespace

Mesh parse_gmsh(std::string_view text, const std::string& file_name) {
  return MshReader(text, file_name).read();
}

Mesh read_gmsh(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(SourceLocation{file.string(), 0, 0}, "cannot open the mesh file");
  std::ostringstream buf;
  buf << in.rdbuf();
  return parse_gmsh(buf.str(), file.string());
}

}  // namespace armando::geometry
