// Helpers shared by the io_* unit tests: scratch folders, sample particle sets, and running
// the independent Python readers in tests/io/.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "armando/particles.hpp"

namespace armando::test {

inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto d = std::filesystem::path(ARMANDO_BINARY_DIR) / "test-output" / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::filesystem::path io_script(const std::string& name) {
  return std::filesystem::path(ARMANDO_SOURCE_DIR) / "tests" / "io" / name;
}

// Run a shell command; returns its stdout, sets *status to its exit code.
inline std::string run_capture(const std::string& cmd, int* status) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) {
    *status = -1;
    return out;
  }
  char buf[65536];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int rc = ::pclose(p);
  *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

inline bool have_program(const std::string& name) {
  int st = 0;
  run_capture("command -v " + name + " >/dev/null 2>&1", &st);
  return st == 0;
}

// A set of n real particles with distinct, known values: particle i has position
// (i, 2i, 3i) * 1e-3 m (components beyond dim zero), velocity (i, -i, 0.5i), rho 1000 + i,
// p 1e5 + 10 i, e 1e3 + i, c 1500 + i, m 1e-6 (1 + i), h 2e-3, material i % 2,
// kind wall for every 5th, id 100 + i; extras temperature (K) = 300 + i and a
// 2-component "strain" = (i, -i) * 1e-4.
inline ParticleSet sample_particles(std::size_t n, int dim) {
  ParticleSet ps;
  ps.dim = dim;
  ps.add_field("temperature", 1, "K");
  ps.add_field("strain", 2, "");
  for (std::size_t i = 0; i < n; ++i) ps.add_real();
  for (std::size_t i = 0; i < n; ++i) {
    const double d = static_cast<double>(i);
    const double pos[3] = {d * 1e-3, 2 * d * 1e-3, 3 * d * 1e-3};
    const double vel[3] = {d, -d, 0.5 * d};
    for (int k = 0; k < 3; ++k) {
      ps.x[k][i] = k < dim ? pos[k] : 0.0;
      ps.v[k][i] = k < dim ? vel[k] : 0.0;
    }
    ps.rho[i] = 1000 + d;
    ps.p[i] = 1e5 + 10 * d;
    ps.e[i] = 1e3 + d;
    ps.c[i] = 1500 + d;
    ps.m[i] = 1e-6 * (1 + d);
    ps.h[i] = 2e-3;
    ps.material[i] = static_cast<int>(i % 2);
    ps.kind[i] = i % 5 == 0 ? Kind::wall : Kind::fluid;
    ps.id[i] = 100 + i;
    ps.field("temperature").data[i] = 300 + d;
    ps.field("strain").data[2 * i] = d * 1e-4;
    ps.field("strain").data[2 * i + 1] = -d * 1e-4;
  }
  return ps;
}

}  // namespace armando::test
