// What an hdf5-writer snapshot file says about itself: the resolved case it came from and
// the step and time of each snapshot it holds (post-processing: probe, convert).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace armando {

struct SnapshotInfo {
  std::string case_text;  // the resolved case (YAML), "" when the file has none
  struct Entry {
    long step = 0;
    double time = 0;
  };
  std::vector<Entry> snapshots;  // ascending steps; empty for a plain particle file
};

// InputError naming the file when it cannot be read as HDF5.
SnapshotInfo read_snapshot_info(const std::filesystem::path& file);

}  // namespace armando
