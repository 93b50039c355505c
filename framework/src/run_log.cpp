#include "armando/run_log.hpp"

#include <fcntl.h>
#include <spdlog/sinks/base_sink.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <memory>
#include <mutex>

#include "armando/error.hpp"

namespace armando {

namespace {

// One write(2) per line; the first failure is kept (later lines are dropped).
class UnbufferedFileSink final : public spdlog::sinks::base_sink<std::mutex> {
 public:
  UnbufferedFileSink(std::filesystem::path file, int fd) : file_(std::move(file)), fd_(fd) {}
  ~UnbufferedFileSink() override { ::close(fd_); }

  const std::filesystem::path& file() const { return file_; }
  int error() const { return error_.load(); }

 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    if (error_.load() != 0) return;
    spdlog::memory_buf_t line;
    formatter_->format(msg, line);
    const char* p = line.data();
    std::size_t left = line.size();
    while (left > 0) {
      const ssize_t n = ::write(fd_, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        error_ = n < 0 ? errno : ENOSPC;
        return;
      }
      p += n;
      left -= static_cast<std::size_t>(n);
    }
  }
  void flush_() override {}

 private:
  std::filesystem::path file_;
  int fd_;
  std::atomic<int> error_{0};
};

std::shared_ptr<UnbufferedFileSink> g_sink;
std::shared_ptr<spdlog::logger> g_file_only;

}  // namespace

void open_run_log(const std::filesystem::path& file, bool append) {
  const int fd =
      ::open(file.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | (append ? O_APPEND : O_TRUNC), 0644);
  if (fd < 0)
    throw RunError("cannot open the log '" + file.string() + "': " + std::strerror(errno));
  g_sink = std::make_shared<UnbufferedFileSink>(file, fd);
  g_sink->set_level(spdlog::level::debug);
  g_sink->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%l] %v");
  auto logger = spdlog::default_logger();
  logger->sinks().push_back(g_sink);
  logger->set_level(spdlog::level::debug);
  g_file_only = std::make_shared<spdlog::logger>("armando-file", g_sink);
  g_file_only->set_level(spdlog::level::debug);
}

void check_run_log() {
  if (!g_sink) return;
  if (const int err = g_sink->error())
    throw RunError("cannot write the log '" + g_sink->file().string() + "': " + std::strerror(err));
}

void log_to_file_only(const std::string& level, const std::string& line) {
  if (!g_file_only) return;
  g_file_only->log(spdlog::level::from_str(level), line);
}

}  // namespace armando
