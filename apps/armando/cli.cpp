#include "cli.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <cstring>
#include <exception>
#include <new>

#include "armando/error.hpp"

namespace armando::app {

int bad_input(const std::string& msg) {
  std::fprintf(stderr, "armando: error: %s\n", msg.c_str());
  return exit_bad_input;
}

bool wants_help(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "-h") == 0 || std::strcmp(argv[i], "--help") == 0) return true;
  return false;
}

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    return bad_input(e.what());
  } catch (const YAML::Exception& e) {
    return bad_input(std::string("YAML: ") + e.what());
  } catch (const RunError& e) {
    spdlog::default_logger()->flush();
    std::fprintf(stderr, "armando: error: %s\n", e.what());
    return exit_run_failed;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "armando: error: out of memory\n");
    return exit_run_failed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "armando: internal error: %s\n", e.what());
    return exit_run_failed;
  }
}

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') {
      o += '\\';
      o += ch;
    } else if (ch == '\n') {
      o += "\\n";
    } else if (static_cast<unsigned char>(ch) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(ch));
      o += buf;
    } else {
      o += ch;
    }
  }
  return o + "\"";
}

void setup_logging(bool quiet, const std::string& log_file) {
  std::vector<spdlog::sink_ptr> sinks;
  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  console->set_level(quiet ? spdlog::level::warn : spdlog::level::info);
  console->set_pattern("%^[%l]%$ %v");
  sinks.push_back(console);
  if (!log_file.empty()) {
    auto file = std::make_shared<spdlog::sinks::basic_file_sink_mt>(log_file, true);
    file->set_level(spdlog::level::debug);
    file->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%l] %v");
    sinks.push_back(file);
  }
  auto logger = std::make_shared<spdlog::logger>("armando", sinks.begin(), sinks.end());
  logger->set_level(spdlog::level::debug);
  logger->flush_on(spdlog::level::warn);
  spdlog::set_default_logger(logger);
}

}  // namespace armando::app
