#include "armando/io/h5_snapshot.hpp"

#include <cstdio>
#include <numeric>
#include <set>
#include <stdexcept>

#include "armando/io/atomic_file.hpp"
#include "armando/version.hpp"
#include "particle_group.hpp"

namespace armando {

struct SnapshotFile::Impl {
  AtomicReplace out;
  h5::Ctx ctx;
  h5::Handle file;
  std::vector<std::string> materials;
  std::set<std::size_t> topologies;  // N values with a connectivity dataset
  bool committed = false;

  explicit Impl(const std::filesystem::path& p) : out(p), ctx{p, true} {}
};

namespace {

void xdmf_type(const OutputField& f, SnapshotDataset& d) {
  switch (f.storage) {
    case OutputField::Storage::real:
      d.number_type = "Float";
      d.precision = 8;
      break;
    case OutputField::Storage::int32:
      d.number_type = "Int";
      d.precision = 4;
      break;
    case OutputField::Storage::int8:
      d.number_type = "Char";
      d.precision = 1;
      break;
    case OutputField::Storage::uint64:
      d.number_type = "UInt";
      d.precision = 8;
      break;
  }
}

}  // namespace

SnapshotFile::SnapshotFile(const std::filesystem::path& final_path, const RunInfo& run)
    : impl_(std::make_unique<Impl>(final_path)) {
  Impl& m = *impl_;
  m.materials = run.materials;
  m.file = h5::create_file(m.out.temporary_path(), m.ctx);
  h5::write_attr(m.file, "format", std::string("armando-snapshots"), m.ctx);
  h5::write_attr(m.file, "armando_version", std::string(version), m.ctx);
  h5::write_attr(m.file, "case_name", run.case_name, m.ctx);
  h5::write_attr(m.file, "case_text", run.case_text, m.ctx);
  h5::create_group(m.file, "snapshots", m.ctx);
  h5::create_group(m.file, "topology", m.ctx);
}

SnapshotFile::~SnapshotFile() = default;

const std::filesystem::path& SnapshotFile::final_path() const { return impl_->out.final_path(); }

SnapshotRecord SnapshotFile::add(const Frame& frame, const std::vector<OutputField>& fields) {
  Impl& m = *impl_;
  if (m.committed) throw std::logic_error("SnapshotFile::add after commit");
  const ParticleSet& ps = frame.ps;
  char name[32];
  std::snprintf(name, sizeof name, "%010ld", frame.step);
  SnapshotRecord rec;
  rec.step = frame.step;
  rec.time = frame.time;
  rec.count = ps.n_real;
  rec.group = std::string("/snapshots/") + name;
  if (h5::exists(m.file, rec.group))
    m.ctx.fail("a snapshot of step " + std::to_string(frame.step) + " is already in the file");
  {
    h5::Handle g = h5::create_group(m.file, rec.group, m.ctx);
    h5::write_particle_group(g, ps, h5::output_content(ps, fields), m.materials, m.ctx);
    h5::write_attr(g, "step", static_cast<std::int64_t>(frame.step), m.ctx);
    h5::write_attr(g, "time", frame.time, m.ctx);
  }
  rec.connectivity = "/topology/polyvertex_" + std::to_string(rec.count);
  if (!m.topologies.count(rec.count)) {
    std::vector<std::int32_t> conn(rec.count);
    std::iota(conn.begin(), conn.end(), 0);
    h5::write_dataset(m.file, rec.connectivity, conn.data(), conn.size(), 0, m.ctx);
    m.topologies.insert(rec.count);
  }
  for (const auto& f : fields) {
    SnapshotDataset d;
    d.field = f;
    d.path = rec.group + (f.source == OutputField::Source::extra ? "/extra/" : "/") + f.name;
    xdmf_type(f, d);
    rec.datasets.push_back(std::move(d));
  }
  return rec;
}

void SnapshotFile::flush() {
  Impl& m = *impl_;
  m.ctx.check(H5Fflush(m.file, H5F_SCOPE_GLOBAL), "cannot flush the file");
}

std::uintmax_t SnapshotFile::size() const {
  hsize_t n = 0;
  impl_->ctx.check(H5Fget_filesize(impl_->file, &n), "cannot get the file size");
  return n;
}

void SnapshotFile::commit() {
  Impl& m = *impl_;
  if (m.committed) return;
  h5::close_file(m.file, m.ctx);
  m.out.commit();
  m.committed = true;
}

}  // namespace armando
