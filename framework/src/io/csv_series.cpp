#include "armando/io/csv_series.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "armando/error.hpp"
#include "armando/io/atomic_file.hpp"

namespace armando {

namespace fs = std::filesystem;

namespace {

// The existing rows a restart at step `last` keeps: the header and every complete line
// whose step is <= last. InputError when the header differs.
std::string kept_rows(const fs::path& file, const std::string& header, long last) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  std::string kept = header + "\n";
  std::size_t pos = 0;
  bool first = true;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;  // torn last line of a killed run
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    if (first) {
      first = false;
      if (line != header)
        throw InputError("cannot continue " + file.string() +
                         ": its columns differ from this run's (remove it or use another "
                         "output folder)");
      continue;
    }
    long step = 0;
    const auto r = std::from_chars(line.data(), line.data() + line.size(), step);
    if (r.ec != std::errc() || step > last) continue;
    kept += line + "\n";
  }
  return kept;
}

}  // namespace

CsvSeries::CsvSeries(fs::path file, const std::string& header, long continue_after)
    : file_(std::move(file)) {
  std::error_code ec;
  if (continue_after >= 0 && fs::exists(file_, ec))
    write_file_atomic(file_, kept_rows(file_, header, continue_after));
  else
    write_file_atomic(file_, header + "\n");
  fd_ = ::open(file_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0)
    throw RunError("cannot open " + file_.string() + " for appending: " + std::strerror(errno));
}

CsvSeries::~CsvSeries() {
  if (fd_ >= 0) ::close(fd_);
}

void CsvSeries::append(const std::string& lines) {
  const char* p = lines.data();
  std::size_t left = lines.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw RunError("cannot write " + file_.string() + ": " +
                     std::strerror(n < 0 ? errno : ENOSPC));
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

std::string csv_number(double v) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace armando
