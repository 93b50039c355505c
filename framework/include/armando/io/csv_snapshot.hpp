// Reading back a CSV snapshot of the csv writer (<case>_<step:06d>.csv): columns x[, y[, z]],
// vx.., rho, p, e, c, m, h, material, kind, id and extra fields (name, or name_k for
// component k), any subset, any order. The dimension is the number of position columns;
// missing fields read as zero (kind fluid, ids 0..N-1). A CSV holds no time and no units.
#pragma once

#include <filesystem>

#include "armando/particles.hpp"

namespace armando {

// InputError naming the file and line on a malformed file.
ParticleSet read_csv_snapshot(const std::filesystem::path& file);

// The step in a writer's file name "<stem>_<step>.<ext>", or -1 when the name has none.
long step_in_file_name(const std::filesystem::path& file);

}  // namespace armando
