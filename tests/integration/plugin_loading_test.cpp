// Plugin loading: every error the loader can give, and a plugin built out of tree with
// find_package(armando), loaded by path and selected by name from a case.
#include <gtest/gtest.h>

#include <filesystem>

#include "armando/error.hpp"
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
  const fs::path dir = fs::temp_directory_path() / "armando_oot_plugin";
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
