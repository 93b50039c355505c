#include "armando/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "armando/error.hpp"

namespace fs = std::filesystem;

namespace armando {

namespace {

std::string reason(int err) { return std::strerror(err); }

[[noreturn]] void fail(const std::string& what, const fs::path& p, int err) {
  throw RunError("cannot " + what + " '" + p.string() + "': " + reason(err));
}

// Sync the folder holding `p`, so a rename into it is on disk too. Some file systems refuse
// fsync on folders (EINVAL); that is not an error we can do anything about.
void sync_parent(const fs::path& p) {
  fs::path dir = p.parent_path();
  if (dir.empty()) dir = ".";
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) {
    const int err = errno;
    ::close(fd);
    fail("sync folder", dir, err);
  }
  ::close(fd);
}

// Sync `p`; errors name `shown` (the final name the user knows).
void sync_file(const fs::path& p, const fs::path& shown) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail("write", shown, errno);
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail("write", shown, err);
  }
  ::close(fd);
}

// Every byte, or a RunError naming `shown`.
void write_all(int fd, const char* p, std::size_t bytes, const fs::path& shown) {
  while (bytes > 0) {
    const ssize_t n = ::write(fd, p, bytes);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write", shown, errno);
    }
    if (n == 0) fail("write", shown, ENOSPC);
    p += n;
    bytes -= static_cast<std::size_t>(n);
  }
}

void rename_over(const fs::path& from, const fs::path& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    const int err = errno;
    ::unlink(from.c_str());
    throw RunError("cannot rename '" + from.string() + "' to '" + to.string() +
                   "': " + reason(err));
  }
  sync_parent(to);
}

}  // namespace

fs::path temporary_path_for(const fs::path& final_path) {
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "." + s + ...
  std::string name(1, '.');
  name += final_path.filename().string();
  name += ".tmp.";
  name += std::to_string(static_cast<long>(::getpid()));
  return final_path.parent_path() / name;
}

bool is_temporary_name(const fs::path& p) {
  const std::string n = p.filename().string();
  if (n.size() < 2 || n[0] != '.') return false;
  const auto k = n.rfind(".tmp.");
  if (k == std::string::npos || k == 0) return false;
  const std::string pid = n.substr(k + 5);
  if (pid.empty()) return false;
  for (char ch : pid)
    if (ch < '0' || ch > '9') return false;
  return true;
}

// --- AtomicFile ---------------------------------------------------------------------------

AtomicFile::AtomicFile(fs::path final_path)
    : final_(std::move(final_path)), temp_(temporary_path_for(final_)) {
  fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) fail("create", final_, errno);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  if (fd_ >= 0) ::close(fd_);
  ::unlink(temp_.c_str());
}

void AtomicFile::write(const void* data, std::size_t bytes) {
  write_all(fd_, static_cast<const char*>(data), bytes, final_);
}

void AtomicFile::commit() {
  if (committed_) return;
  if (::fsync(fd_) != 0) fail("write", final_, errno);
  const int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0) fail("write", final_, errno);
  rename_over(temp_, final_);
  committed_ = true;
}

// --- AtomicReplace ------------------------------------------------------------------------

AtomicReplace::AtomicReplace(fs::path final_path)
    : final_(std::move(final_path)), temp_(temporary_path_for(final_)) {
  ::unlink(temp_.c_str());  // a leftover of an earlier process with our pid
}

AtomicReplace::~AtomicReplace() {
  if (!committed_) ::unlink(temp_.c_str());
}

void AtomicReplace::commit() {
  if (committed_) return;
  sync_file(temp_, final_);
  rename_over(temp_, final_);
  committed_ = true;
}

// --- helpers ------------------------------------------------------------------------------

void write_file_atomic(const fs::path& final_path, std::string_view content) {
  std::error_code ec;
  const fs::file_status st = fs::status(final_path, ec);
  if (!ec && fs::exists(st) && !fs::is_regular_file(st) && !fs::is_directory(st)) {
    // A device or pipe (/dev/stdout, /dev/full): written in place; a rename would replace
    // the device node itself.
    const int fd = ::open(final_path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) fail("write", final_path, errno);
    try {
      write_all(fd, content.data(), content.size(), final_path);
    } catch (...) {
      ::close(fd);
      throw;
    }
    if (::close(fd) != 0) fail("write", final_path, errno);
    return;
  }
  AtomicFile f(final_path);
  f.write(content);
  f.commit();
}

std::string no_room_to_grow(const fs::path& file, std::uintmax_t current, std::uintmax_t more) {
  rlimit rl{};
  if (::getrlimit(RLIMIT_FSIZE, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY &&
      current + more > rl.rlim_cur)
    return "the file-size limit of " + std::to_string(rl.rlim_cur) + " bytes";
  struct statvfs vfs {};
  fs::path dir = file.parent_path();
  if (dir.empty()) dir = ".";
  if (::statvfs(dir.c_str(), &vfs) != 0) return "";
  const std::uintmax_t free = static_cast<std::uintmax_t>(vfs.f_bavail) * vfs.f_frsize;
  if (free < more) return "the free space of " + std::to_string(free) + " bytes";
  return "";
}

void check_writable_dir(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError("output folder '" + dir.string() + "' exists and is not a folder");
  fs::create_directories(dir, ec);
  if (ec) throw InputError("cannot create output folder '" + dir.string() + "': " + ec.message());
  // access() is not enough (root, read-only mounts, full disks): write a real probe.
  const fs::path probe = dir / ".armando-write-probe";
  try {
    AtomicFile f(probe);
    f.write("probe\n");
    f.commit();
  } catch (const RunError& e) {
    throw InputError("output folder '" + dir.string() + "' is not writable: " + e.what());
  }
  ::unlink(probe.c_str());
}

}  // namespace armando
