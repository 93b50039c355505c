// Plugin loading: every error the loader can give, and a plugin built out of tree with
// find_package(armando), loaded by path and selected by name from a case.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "armando/error.hpp"
#include "armando/kernel.hpp"
#include "armando/plugin_loader.hpp"
#include "armando/registry.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const armando::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// Build the example plugin under `name` once per test run; returns the library path.
fs::path build_example(const std::string& name) {
  const fs::path dir = fs::path(ARMANDO_EXAMPLE_BUILD) / name;
  const fs::path lib = dir / ("lib" + name + ".so");
  const std::string configure = "cmake -S " + std::string(ARMANDO_EXAMPLE_DIR) + " -B " +
                                dir.string() + " -Darmando_DIR=" + ARMANDO_BINARY_DIR +
                                " -DTAIT_LIBRARY_NAME=" + name + " -DCMAKE_BUILD_TYPE=Release";
  auto r = run_command(configure);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  r = run_command("cmake --build " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  return lib;
}

}  // namespace

TEST(PluginLoader, MissingLibraryIsNamed) {
  armando::Registry reg;
  armando::PluginLoader l(reg);
  const std::string msg = error_of([&] { l.load_library("/nonexistent/libnothing.so"); });
  EXPECT_NE(msg.find("/nonexistent/libnothing.so"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not found"), std::string::npos) << msg;
}

TEST(PluginLoader, LibraryWithoutEntryPointIsNotAPlugin) {
  armando::Registry reg;
  armando::PluginLoader l(reg);
  const std::string lib = std::string(ARMANDO_BAD_PLUGIN_DIR) + "/libnot_a_plugin.so";
  const std::string msg = error_of([&] { l.load_library(lib); });
  EXPECT_NE(msg.find("libnot_a_plugin.so"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not an armando plugin"), std::string::npos) << msg;
}

TEST(PluginLoader, AbiMismatchNamesBothVersions) {
  armando::Registry reg;
  armando::PluginLoader l(reg);
  const std::string lib = std::string(ARMANDO_BAD_PLUGIN_DIR) + "/libwrong_abi_plugin.so";
  const std::string msg = error_of([&] { l.load_library(lib); });
  EXPECT_NE(msg.find("libwrong_abi_plugin.so"), std::string::npos) << msg;
  EXPECT_NE(msg.find("ABI " + std::to_string(armando::abi_version + 100)), std::string::npos)
      << msg;
  EXPECT_NE(msg.find("ABI " + std::to_string(armando::abi_version)), std::string::npos) << msg;
}

TEST(PluginLoader, UnknownNameListsKnownNamesAndNearest) {
  armando::Registry& reg = armando::global_registry();
  const std::string msg = error_of([&] { reg.find("eos", "shok"); });
  EXPECT_NE(msg.find("eos 'shok' is not a known eos"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'shock'?"), std::string::npos) << msg;
  for (const char* n : {"ideal_gas", "polynomial", "shock", "puff"})
    EXPECT_NE(msg.find(n), std::string::npos) << msg;
}

TEST(PluginLoader, DefaultFoldersHoldEveryCategory) {
  armando::Registry& reg = armando::global_registry();
  for (const auto& cat :
       {"kernel", "eos", "density", "nnps", "term", "integrator", "smoothing", "writer"})
    EXPECT_FALSE(reg.names(cat).empty()) << cat;
}

TEST(OutOfTreePlugin, BuildsLoadsAndRunsByName) {
  const fs::path lib = build_example("tait_eos");
  ASSERT_TRUE(fs::exists(lib)) << lib;

  // Loaded by path and selected by name from a case.
  const fs::path dir =
      fs::temp_directory_path() / ("armando_oot_plugin_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path case_file = write_text(dir / "tait.yaml", R"(
name: tait_column
dimension: 2
plugins: [)" + lib.string() + R"(]
density: continuity
time: {dt: 1.0e-5, steps: 5}
materials:
  water: {eos: tait_example, rho0: 1000, c0: 20}
particles:
  - {shape: box, min: [0, 0], max: [0.1, 0.1], dx: 0.01, material: water}
terms: [{type: pressure}, {type: artificial_viscosity, alpha: 0.1, beta: 0}]
output:
  writers: [{type: csv, every: 5}]
)");
  auto r = run_command(armando_exe() + " run " + case_file.string() + " --output " +
                       (dir / "out").string() + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "tait_column_000005.csv"));

  // describe finds it through ARMANDO_PLUGIN_PATH.
  r = run_command("ARMANDO_PLUGIN_PATH=" + lib.parent_path().string() + " " + armando_exe() +
                  " describe eos/tait_example");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("c0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("m/s"), std::string::npos) << r.out;

  // The same model name from two libraries is an error naming both files.
  const fs::path copy = build_example("tait_eos_copy");
  armando::Registry reg;
  armando::PluginLoader l(reg);
  l.load_library(lib);
  const std::string msg = error_of([&] { l.load_library(copy); });
  EXPECT_NE(msg.find("duplicate model eos/tait_example"), std::string::npos) << msg;
  EXPECT_NE(msg.find("libtait_eos.so"), std::string::npos) << msg;
  EXPECT_NE(msg.find("libtait_eos_copy.so"), std::string::npos) << msg;
  fs::remove_all(dir);
}

// The same library named by a case's `plugins:` (here through a symbolic link) and found in
// ARMANDO_PLUGIN_PATH is one library: loaded once, not a duplicate-name error.
TEST(OutOfTreePlugin, OneLibraryByTwoRoutesLoadsOnce) {
  // A build folder of its own: ctest runs the tests of this file in parallel processes.
  const fs::path lib = build_example("tait_eos_twice");
  ASSERT_TRUE(fs::exists(lib)) << lib;
  const fs::path dir =
      fs::temp_directory_path() / ("armando_oot_twice_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::create_symlink(lib, dir / "libtait_link.so");
  const fs::path case_file = write_text(dir / "tait.yaml", R"(
dimension: 2
plugins: [)" + (dir / "libtait_link.so").string() + R"(]
time: {dt: 1.0e-5, steps: 1}
materials:
  water: {eos: tait, rho0: 1000, c0: 20}
particles:
  - {shape: box, min: [0, 0], max: [0.1, 0.1], dx: 0.02, material: water}
terms: [{type: pressure}]
output: {writers: []}
)");
  const std::string env = "ARMANDO_PLUGIN_PATH=" + lib.parent_path().string() + " ";
  auto r = run_command(env + armando_exe() + " check " + case_file.string());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  r = run_command(env + armando_exe() + " run " + case_file.string() + " --output " +
                  (dir / "out").string() + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.err.find("duplicate"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

// Configured with no build type, as a first try out of tree usually is, the plugin still
// compiles with the Release flags.
TEST(OutOfTreePlugin, NoBuildTypeStillOptimises) {
  const fs::path dir = fs::path(ARMANDO_EXAMPLE_BUILD) / "no_build_type";
  fs::remove_all(dir);
  const auto r =
      run_command("cmake -S " + std::string(ARMANDO_EXAMPLE_DIR) + " -B " + dir.string() +
                  " -Darmando_DIR=" + ARMANDO_BINARY_DIR + " -DCMAKE_EXPORT_COMPILE_COMMANDS=ON");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string commands = armando::testing::read_text(dir / "compile_commands.json");
  EXPECT_NE(commands.find("-O3"), std::string::npos) << commands;
  EXPECT_NE(commands.find("-DNDEBUG"), std::string::npos) << commands;
}

// The out-of-tree kernel example (docs/examples/wendland_kernel): built with
// find_package(armando) and the installed kernel helpers; normalised to one in 2D and 3D
// (radial midpoint sum), dw the derivative of w (central differences), 1D refused, and a
// case runs with it.
TEST(OutOfTreePlugin, WendlandKernelExampleIsNormalisedAndRuns) {
  const fs::path dir = fs::path(ARMANDO_EXAMPLE_BUILD) / "wendland_kernel";
  auto r = run_command("cmake -S " + std::string(ARMANDO_SOURCE_DIR) +
                       "/docs/examples/wendland_kernel -B " + dir.string() +
                       " -Darmando_DIR=" + ARMANDO_BINARY_DIR);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  r = run_command("cmake --build " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const fs::path lib = dir / "libwendland_kernel.so";

  armando::Registry reg;
  armando::PluginLoader(reg).load_library(lib);
  for (int dim : {2, 3}) {
    armando::ModelContext ctx;
    ctx.dim = dim;
    const auto k = reg.create<armando::Kernel>("wendland_c2_example", armando::Params{}, ctx);
    ASSERT_EQ(k->support(), 2.0);
    const int n = 200000;
    const double dq = 2.0 / n;
    double integral = 0;
    for (int i = 0; i < n; ++i) {
      const double q = (i + 0.5) * dq;
      integral += k->w(q) * (dim == 2 ? 2 * M_PI * q : 4 * M_PI * q * q) * dq;
    }
    EXPECT_NEAR(integral, 1.0, 1e-8) << dim;
    for (double q : {0.1, 0.7, 1.3, 1.9}) {
      const double fd = (k->w(q + 1e-6) - k->w(q - 1e-6)) / 2e-6;
      EXPECT_NEAR(k->dw(q), fd, 1e-7) << dim << " q " << q;
    }
    EXPECT_EQ(k->w(2.0), 0.0);
    double qs[3] = {0.0, 0.5, 1.5}, w[3], gq[3];
    ASSERT_TRUE(k->shape_batch(qs, w, gq, 3));
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(w[i], k->w(qs[i]), 1e-15);
      if (qs[i] > 0) {
        EXPECT_NEAR(gq[i], k->dw(qs[i]) / qs[i], 1e-14);
      }
    }
  }
  armando::ModelContext one;
  one.dim = 1;
  const std::string msg =
      error_of([&] { reg.create<armando::Kernel>("wendland_c2_example", armando::Params{}, one); });
  EXPECT_NE(msg.find("dimension 1 is not supported (2 or 3)"), std::string::npos) << msg;

  const fs::path run_dir =
      fs::temp_directory_path() / ("armando_oot_kernel_" + std::to_string(::getpid()));
  fs::remove_all(run_dir);
  const fs::path case_file = write_text(run_dir / "wendland.yaml", R"(
dimension: 2
plugins: [)" + lib.string() + R"(]
kernel: wendland_c2_example
time: {dt: 1.0e-6, steps: 5}
materials:
  gas: {eos: ideal_gas, gamma: 1.4}
particles:
  - {shape: box, min: [0, 0], max: [0.1, 0.1], dx: 0.01, material: gas, rho: 1, e: 1}
terms: [{type: pressure}]
output: {writers: []}
)");
  r = run_command(armando_exe() + " run " + case_file.string() + " --output " +
                  (run_dir / "out").string() + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  fs::remove_all(run_dir);
}
