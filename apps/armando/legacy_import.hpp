// A legacy case folder turned into an armando case: the YAML text (every setting with a
// comment naming the input.sph key it came from), the particles, and the report of what was
// assumed. Nothing is written here; cmd_import_legacy.cpp writes and validates.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "armando/particles.hpp"
#include "armando/registry.hpp"
#include "legacy_files.hpp"
#include "legacy_tables.hpp"

namespace armando::app::legacy {

struct Imported {
  std::string yaml;                         // case.yaml
  ParticleSet fluid;                        // -> particles.h5
  ParticleSet walls;                        // -> walls.h5 (virtual particles), may be empty
  std::vector<std::string> material_names;  // index = ParticleSet::material
  std::vector<std::string> files_to_copy;   // names in the legacy folder copied beside the case
  std::vector<std::string> notes;           // tolerated form (junk, extra columns)
  std::vector<std::string> assumptions;     // defaults, mappings, defects not reproduced
  std::string wall_model;                   // boundary plugin the virtual particles became
  int dim = 0;
};

// Read `dir` (input.sph and the particle files) and build the case. `reg` says which plugins
// exist (a wall or source model is used only where its plugin is registered). InputError
// naming the file and line for anything that cannot be mapped.
Imported import_folder(const std::filesystem::path& dir, const Registry& reg,
                       const std::string& case_name);

}  // namespace armando::app::legacy
