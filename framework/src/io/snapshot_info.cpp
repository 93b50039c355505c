#include "armando/io/snapshot_info.hpp"

#include <algorithm>

#include "h5.hpp"

namespace armando {

SnapshotInfo read_snapshot_info(const std::filesystem::path& file) {
  const h5::Ctx c{file, false};
  h5::Handle f = h5::open_file(file, c);
  SnapshotInfo info;
  if (h5::has_attr(f, "case_text")) info.case_text = h5::read_attr_string(f, "case_text", c);
  if (!h5::exists(f, "snapshots")) return info;
  h5::Handle all = h5::open_group(f, "snapshots", c);
  for (const auto& name : h5::children(all, c)) {
    h5::Handle g = h5::open_group(all, name, c);
    SnapshotInfo::Entry e;
    e.step = static_cast<long>(h5::read_attr_int(g, "step", c));
    e.time = h5::read_attr_double(g, "time", c);
    info.snapshots.push_back(e);
  }
  std::sort(info.snapshots.begin(), info.snapshots.end(),
            [](const auto& a, const auto& b) { return a.step < b.step; });
  return info;
}

}  // namespace armando
