#include "armando/io/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "armando/error.hpp"
#include "armando/io/atomic_file.hpp"

namespace fs = std::filesystem;

namespace armando {

namespace {

constexpr const char* lock_name = "armando.lock";
constexpr const char* marker_name = ".armando-run";

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

bool is_checkpoint_name(const std::string& n) {
  return (starts_with(n, "checkpoint_") || starts_with(n, "postmortem_")) &&
         fs::path(n).extension() == ".h5";
}

// What the marker of an earlier run says: its case name and log file.
struct Marker {
  std::string case_name, log_file;
};

Marker read_marker(const fs::path& file) {
  Marker m;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (starts_with(line, "case: ")) m.case_name = line.substr(6);
    if (starts_with(line, "log_file: ")) m.log_file = line.substr(10);
  }
  return m;
}

// Files of the earlier run: its checkpoints, the writers' files of its case name, its log,
// temporaries and its marker. Nothing else in the folder is touched.
std::vector<fs::path> earlier_outputs(const fs::path& dir, const Marker& m,
                                      const std::string& this_case) {
  std::vector<std::string> stems = {this_case};
  if (!m.case_name.empty()) stems.push_back(m.case_name);
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    bool ours = n == marker_name || is_checkpoint_name(n) || is_temporary_name(e.path()) ||
                n == m.log_file || n == "armando.log" || n == "statistics.csv" ||
                (starts_with(n, "probe_") && fs::path(n).extension() == ".csv");
    for (const auto& s : stems) ours = ours || starts_with(n, s + ".") || starts_with(n, s + "_");
    if (ours && !e.is_directory()) out.push_back(e.path());
  }
  return out;
}

std::string pid_in(const fs::path& lock) {
  std::ifstream in(lock);
  std::string pid;
  in >> pid;
  return pid.empty() ? "unknown" : pid;
}

}  // namespace

OutputFolder::OutputFolder(const OutputFolderRequest& req)
    : req_(req), dir_(req.dir), lock_(req.dir / lock_name) {
  check_writable_dir(dir_);
  // Lock: flock on armando.lock; the path must still name the locked file afterwards (a run
  // ending in between removes it), else try again.
  for (int attempt = 0; attempt < 10 && lock_fd_ < 0; ++attempt) {
    const int fd = ::open(lock_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw InputError("cannot create the lock file '" + lock_.string() +
                       "': " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd);
      throw InputError("output folder '" + dir_.string() + "' is in use by the run with pid " +
                       pid_in(lock_) + " (lock file " + lock_.string() +
                       "); wait for it to end or choose another --output");
    }
    struct stat held {
    }, named{};
    if (::fstat(fd, &held) == 0 && ::stat(lock_.c_str(), &named) == 0 &&
        held.st_ino == named.st_ino && held.st_dev == named.st_dev) {
      lock_fd_ = fd;
    } else {
      ::close(fd);
    }
  }
  if (lock_fd_ < 0) throw InputError("cannot lock the output folder '" + dir_.string() + "'");
  const std::string pid = std::to_string(static_cast<long>(::getpid())) + "\n";
  if (::ftruncate(lock_fd_, 0) != 0 || ::write(lock_fd_, pid.data(), pid.size()) < 0) {
    // The pid only makes the message of a refused second run precise; the lock holds anyway.
  }

  try {
    const fs::path marker = dir_ / marker_name;
    const Marker m = read_marker(marker);
    const std::vector<fs::path> old = earlier_outputs(dir_, m, req.case_name);
    bool earlier = fs::exists(marker);
    for (const auto& p : old) earlier = earlier || is_checkpoint_name(p.filename().string());
    std::error_code ec;
    const bool restart_here =
        !req.restart.empty() &&
        fs::equivalent(fs::absolute(req.restart).parent_path(), fs::absolute(dir_), ec);
    if (earlier && req.overwrite) {
      for (const auto& p : old) fs::remove(p, ec);
    } else if (earlier && restart_here) {
      continues_ = true;
    } else if (earlier) {
      std::string what = m.case_name.empty() ? "" : " of case '" + m.case_name + "'";
      throw InputError("output folder '" + dir_.string() + "' holds the outputs of an earlier run" +
                       what +
                       "; give --overwrite to replace them, choose another --output, or "
                       "--restart from a checkpoint in it to continue that run");
    }
  } catch (...) {
    ::unlink(lock_.c_str());
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw;
  }
}

void OutputFolder::mark() {
  write_file_atomic(dir_ / marker_name,
                    "case: " + req_.case_name + "\nlog_file: " + req_.log_file +
                        "\npid: " + std::to_string(static_cast<long>(::getpid())) + "\n");
}

OutputFolder::~OutputFolder() {
  if (lock_fd_ < 0) return;
  ::unlink(lock_.c_str());  // while still held: a run waiting on it then retries on a new file
  ::close(lock_fd_);
}

}  // namespace armando
