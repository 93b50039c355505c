#include "cli.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <cstring>
#include <exception>
#include <new>

#include "armando/error.hpp"
#include "armando/run_log.hpp"

namespace armando::app {

int bad_input(const std::string& msg) {
  std::fprintf(stderr, "armando: error: %s\n", msg.c_str());
  return exit_bad_input;
}

namespace {
// The terminal and the run's log (when one is open) both get the reason.
int run_failed(const std::string& msg) {
  log_to_file_only("error", msg);
  std::fprintf(stderr, "armando: %s\n", msg.c_str());
  return exit_run_failed;
}
}  // namespace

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
    return run_failed(std::string("error: ") + e.what());
  } catch (const std::bad_alloc&) {
    return run_failed("error: out of memory");
  } catch (const std::exception& e) {
    return run_failed(std::string("internal error: ") + e.what());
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

void setup_logging(bool quiet) {
  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  console->set_level(quiet ? spdlog::level::warn : spdlog::level::info);
  console->set_pattern("%^[%l]%$ %v");
  auto logger = std::make_shared<spdlog::logger>("armando", console);
  logger->set_level(spdlog::level::debug);
  logger->flush_on(spdlog::level::debug);
  spdlog::set_default_logger(logger);
}

}  // namespace armando::app
