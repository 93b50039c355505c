// Nastran bulk data reader: GRID, CTETRA (4 or 10 nodes; the corners are kept), CTRIA3,
// CQUAD4, in free field (commas, e.g. ANSYS Workbench's `GRID,1,,x,y,z`), small field
// (8-column fields) and large field (`GRID*`, 16-column fields, `*` continuation lines).
//
// Accepted: `$` comments, an optional `BEGIN BULK` (gmsh writes none; lines before it are
// executive and case control and are skipped), `ENDDATA` (reading stops there; a file
// without it gets a warning), `INCLUDE 'file'`, Fortran-style reals (`1.5-3`, `1.5+3`,
// `1.5D-3`) and integer text in real fields (gmsh writes `8` for 8.0). Other cards are
// skipped; skipped solid elements (CHEXA, CPENTA, CPYRAM) are reported as a warning.
//
// Limits: only the basic coordinate system (GRID CP blank or 0). A GRID must carry its X3
// field (a card cut before X3 is taken as a truncated file, not as X3 = 0).
//
// Every error is an InputError "file:line: CARD id ..." naming the card at fault.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "armando/geometry/mesh.hpp"

namespace armando::geometry {

struct NastranOptions {
  bool allow_include = true;  // follow INCLUDE cards (relative to the including file)
};

// Reads and validates (validate_mesh) a bulk data file.
Mesh read_nastran(const std::filesystem::path& file, const NastranOptions& options = {});

// The same from text in memory; `file_name` is used in messages and to resolve INCLUDE.
Mesh parse_nastran(std::string_view text, const std::string& file_name,
                   const NastranOptions& options = {});

// One field's value, blanks around it ignored. nullopt when the text is not a number of
// that kind. Reals accept the Nastran forms above and plain integers; non-finite values
// are refused.
std::optional<double> parse_nastran_real(std::string_view field);
std::optional<std::int64_t> parse_nastran_integer(std::string_view field);

}  // namespace armando::geometry
