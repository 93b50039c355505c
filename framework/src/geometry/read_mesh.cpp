#include "armando/geometry/read_mesh.hpp"

#include <cctype>
#include <system_error>

#include "armando/error.hpp"
#include "armando/geometry/gmsh_reader.hpp"
#include "armando/geometry/nastran_reader.hpp"

namespace armando::geometry {

Mesh read_mesh(const std::filesystem::path& file) {
  const SourceLocation at{file.string(), 0, 0};
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw InputError(at, "no such mesh file");
  if (std::filesystem::is_directory(file, ec)) throw InputError(at, "is a folder, not a mesh file");
  std::string ext = file.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".msh") return read_gmsh(file);
  if (ext == ".bdf" || ext == ".nas" || ext == ".dat" || ext == ".blk" || ext == ".bulk")
    return read_nastran(file);
  throw InputError(at, "unknown mesh file extension '" + ext +
                           "'; expected .bdf, .nas, .dat (Nastran bulk data) or .msh (gmsh 4.1)");
}

}  // namespace armando::geometry
