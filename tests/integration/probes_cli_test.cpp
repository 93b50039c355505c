// output.probes and `armando probe` through the real binary: a gas at rest with uniform
// rho, e and p reads back exactly at every probe point (Shepard normalisation) in the
// run's probe files, `armando probe` on the run's snapshot gives the run's own numbers, and
// bad probe declarations are bad input (exit 2) naming the file, line and key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "csv_table.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::read_csv;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

// rho 1, e 2.5, ideal gas 1.4: p = 1 everywhere at step 0.
std::string gas_case(const std::string& probes) {
  return R"(name: gas
dimension: 2
kernel: cubic_spline
density: continuity
time: {dt: 1.0e-4, steps: 4}
materials:
  gas: {eos: ideal_gas, gamma: 1.4}
particles:
  - {shape: box, min: [0, 0], max: [0.2, 0.2], dx: 0.01, rho: 1.0, e: 2.5, h_factor: 1.3}
terms:
  - {type: pressure}
output:
  checkpoint: false
  writers: [{type: hdf5, every: 2}]
  probes:
)" + probes;
}

const std::string good_probes =
    "    - {name: centre, type: point, at: [0.1, 0.1], every: 2}\n"
    "    - {name: across, type: line, from: [0.06, 0.1], to: [0.14, 0.1], n: 5}\n"
    "    - {name: square, type: plane, origin: [0.06, 0.06, 0], u: [0.08, 0, 0], "
    "v: [0, 0.08, 0], nu: 3, nv: 2}\n";

fs::path scratch(const std::string& name) {
  return armando::testing::fresh_scratch("armando_probes_cli_test", name);
}

armando::testing::CommandResult check(const std::string& probes) {
  const fs::path c = write_text(scratch("bad") / "gas.yaml", gas_case(probes));
  return run_command(armando_exe() + " check " + c.string());
}

}  // namespace

TEST(ProbesCli, UniformGasReadsBackExactlyDuringTheRun) {
  const fs::path d = scratch("run");
  const fs::path c = write_text(d / "gas.yaml", gas_case(good_probes));
  const auto r = run_command("OMP_NUM_THREADS=1 " + armando_exe() + " run " + c.string() +
                             " --output " + (d / "out").string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto centre = read_csv(d / "out" / "probe_centre.csv");
  const auto across = read_csv(d / "out" / "probe_across.csv");
  const auto square = read_csv(d / "out" / "probe_square.csv");
  ASSERT_EQ(centre.names.size(), 14u);
  EXPECT_EQ(centre.names[7], "rho");
  ASSERT_EQ(centre.rows.size(), 3u);   // steps 0, 2, 4
  ASSERT_EQ(across.rows.size(), 25u);  // 5 points x steps 0..4
  ASSERT_EQ(square.rows.size(), 30u);  // 6 points x steps 0..4
  EXPECT_DOUBLE_EQ(across.at(4, "x"), 0.14);
  EXPECT_DOUBLE_EQ(square.at(0, "x"), 0.06 + 0.08 / 6);
  for (const auto* t : {&centre, &across, &square})
    for (std::size_t k = 0; k < t->rows.size(); ++k) {
      if (t->at(k, "step") != 0) continue;
      EXPECT_NEAR(t->at(k, "p"), 1.0, 1e-12) << k;
      EXPECT_NEAR(t->at(k, "e"), 2.5, 1e-12) << k;
      EXPECT_EQ(t->at(k, "vx"), 0.0) << k;
    }
  // The edge's rarefaction (c = 1.18) has not reached the centre in 2e-4 s.
  EXPECT_NEAR(centre.at(2, "rho"), centre.at(0, "rho"), 1e-9);

  // armando probe on the snapshot of step 2 gives the run's numbers.
  const auto p =
      run_command(armando_exe() + " probe " + (d / "out" / "gas_000002.h5").string() +
                  " --at 0.1,0.1 --line 0.06,0.1:0.14,0.1:5 -o " + (d / "probe.csv").string());
  ASSERT_EQ(p.exit_code, 0) << p.err;
  const auto cli = read_csv(d / "probe.csv");
  ASSERT_EQ(cli.rows.size(), 6u);
  EXPECT_EQ(cli.names[0], "file");
  EXPECT_EQ(cli.at(0, "step"), 2.0);
  EXPECT_EQ(cli.at(0, "rho"), centre.at(1, "rho"));
  EXPECT_EQ(cli.at(0, "p"), centre.at(1, "p"));
  for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(cli.at(1 + k, "rho"), across.at(10 + k, "rho"));
}

// A csv snapshot probes as its hdf5 twin does, with the time from the run's statistics.csv;
// without the kernel or the m, rho, h columns it is bad input.
TEST(ProbesCli, CsvSnapshotsProbeAsHdf5Does) {
  const fs::path d = scratch("csv");
  std::string text = gas_case("");
  const std::string writers = "  writers: [{type: hdf5, every: 2}]\n";
  text.replace(text.find(writers), writers.size(),
               "  writers:\n"
               "    - {type: hdf5, every: 2}\n"
               "    - {type: csv, every: 2}\n"
               "  statistics: {every: 1}\n");
  text.erase(text.find("  probes:\n"));
  const fs::path c = write_text(d / "gas.yaml", text);
  const auto r = run_command("OMP_NUM_THREADS=1 " + armando_exe() + " run " + c.string() +
                             " --output " + (d / "out").string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string pts = " --at 0.1,0.1 --line 0.005,0.1:0.1,0.1:4";
  const auto h5 = run_command(armando_exe() + " probe " + (d / "out" / "gas_000002.h5").string() +
                              pts + " -o " + (d / "h5.csv").string());
  const auto cs = run_command(armando_exe() + " probe " + (d / "out" / "gas_000002.csv").string() +
                              pts + " --kernel cubic_spline -o " + (d / "csv.csv").string());
  ASSERT_EQ(h5.exit_code, 0) << h5.err;
  ASSERT_EQ(cs.exit_code, 0) << cs.err;
  const auto a = read_csv(d / "h5.csv");
  const auto b = read_csv(d / "csv.csv");
  ASSERT_EQ(a.rows.size(), 5u);
  ASSERT_EQ(b.rows.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(b.at(k, "step"), 2.0);
    EXPECT_DOUBLE_EQ(b.at(k, "time"), a.at(k, "time")) << k;
    for (const char* f : {"weight", "rho", "p", "vx", "vy", "e"})
      EXPECT_NEAR(b.at(k, f), a.at(k, f), 1e-12 * (1 + std::abs(a.at(k, f)))) << f << " " << k;
  }
  EXPECT_LT(b.at(1, "rho"), b.at(0, "rho"));  // the edge point sees the rarefaction

  const auto no_kernel =
      run_command(armando_exe() + " probe " + (d / "out" / "gas_000002.csv").string() + pts);
  EXPECT_EQ(no_kernel.exit_code, 2);
  EXPECT_NE(no_kernel.err.find("--kernel"), std::string::npos) << no_kernel.err;
  const fs::path thin = write_text(d / "thin_000003.csv", "x,y,rho\n0.1,0.1,1\n0.11,0.1,1\n");
  const auto no_mass =
      run_command(armando_exe() + " probe " + thin.string() + pts + " --kernel cubic_spline");
  EXPECT_EQ(no_mass.exit_code, 2);
  EXPECT_NE(no_mass.err.find("needs those columns"), std::string::npos) << no_mass.err;
}

TEST(ProbesCli, BadDeclarationsNameFileLineAndKey) {
  struct Bad {
    std::string probe, needle;
  };
  const Bad bad[] = {
      {"    - {name: a, at: [0.1, 0.1]}\n", "'type'"},
      {"    - {name: a, type: pont, at: [0.1, 0.1]}\n", "point"},
      {"    - {name: a, type: line, to: [0.1, 0.1]}\n", "'from'"},
      {"    - {name: a, type: point, at: [0.1, 0.1], nn: 3}\n", "'nn'"},
      {"    - {name: a, type: point, at: [0.1]}\n", "'at'"},
      {"    - {name: a, type: point, at: [0.1, 0.1, 0.5]}\n", "nonzero"},
      {"    - {name: a/b, type: point, at: [0.1, 0.1]}\n", "'name'"},
      {"    - {name: a, type: point, at: [0.1, 0.1], n: 4}\n", "'n'"},
      {"    - {name: a, type: plane, origin: [0, 0], u: [0, 0], v: [0, 1]}\n", "'u'"},
  };
  for (const auto& b : bad) {
    const auto r = check(b.probe);
    EXPECT_EQ(r.exit_code, 2) << b.probe;
    EXPECT_NE(r.err.find("gas.yaml:16:"), std::string::npos) << b.probe << r.err;
    EXPECT_NE(r.err.find(b.needle), std::string::npos) << b.probe << r.err;
  }
  const auto twice = check(
      "    - {name: a, type: point, at: [0.1, 0.1]}\n"
      "    - {name: a, type: point, at: [0.2, 0.1]}\n");
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.err.find("gas.yaml:17:"), std::string::npos) << twice.err;
  EXPECT_NE(twice.err.find("names two probes"), std::string::npos) << twice.err;
}

TEST(ProbesCli, ProbeCommandRefusesBadPoints) {
  const auto r = run_command(armando_exe() + " probe nothing.h5 --at 1,x");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--at"), std::string::npos) << r.err;
  const auto missing = run_command(armando_exe() + " probe nothing.h5 --at 1,2");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nothing.h5"), std::string::npos) << missing.err;
}
