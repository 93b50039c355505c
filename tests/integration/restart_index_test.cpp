// A run restarted into its own folder continues its time series: the EnSight .case and the
// XDMF list every snapshot of the run (the earlier run's and the restarted one's), exactly as
// an uninterrupted run lists them, and the log goes on (issue 10, item 7).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::fresh_scratch;
using armando::testing::read_text;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

std::string blast(const std::string& writers) {
  return R"(name: blast
dimension: 2
density: continuity
time: {dt: 1.0e-4, steps: 30}
materials:
  gas: {eos: ideal_gas, gamma: 1.4}
particles:
  - {shape: sphere, centre: [0, 0], radius: 0.1, dx: 0.01, rho: 1.0, e: 1.0,
     heat_peak_e: 20.0, heat_sigma: 0.02, heat_centre: [0, 0], h_factor: 1.3}
terms: [{type: pressure}, {type: artificial_viscosity}]
output:
  checkpoint_every: 10
  writers: )" +
         writers + "\n";
}

// Run to step 30 in `full`; in `part` run to step 12, then restart there from step 10.
void run_both(const fs::path& d, const std::string& writers) {
  const fs::path c = write_text(d / "blast.yaml", blast(writers));
  const std::string run = armando_exe() + " run " + c.string() + " --quiet --output ";
  auto r = run_command(run + (d / "full").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_command(run + (d / "part").string() + " --steps 12");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_command(run + (d / "part").string() + " --restart " +
                  (d / "part" / "checkpoint_000010.h5").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

// Every HDF5 file an XDMF names exists; the steps it lists, in order.
std::string xdmf_steps(const fs::path& xdmf) {
  const std::string t = read_text(xdmf);
  std::string steps;
  const std::regex grid("Grid Name=\"step_([0-9]+)\"");
  for (auto it = std::sregex_iterator(t.begin(), t.end(), grid); it != std::sregex_iterator(); ++it)
    steps += (*it)[1].str() + " ";
  const std::regex item("Format=\"HDF\">([^:<]+):");
  for (auto it = std::sregex_iterator(t.begin(), t.end(), item); it != std::sregex_iterator(); ++it)
    EXPECT_TRUE(fs::exists(xdmf.parent_path() / (*it)[1].str())) << (*it)[1].str();
  return steps;
}

}  // namespace

TEST(RestartIndex, EnsightCaseListsTheWholeRun) {
  const fs::path d = fresh_scratch("armando_restart_index", "ensight");
  run_both(d, "[{type: ensight, every: 5}]");
  const std::string full = read_text(d / "full" / "blast.case");
  ASSERT_NE(full.find("number of steps: 7"), std::string::npos) << full;
  EXPECT_EQ(read_text(d / "part" / "blast.case"), full);
  // The log holds both runs.
  const std::string log = read_text(d / "part" / "armando.log");
  EXPECT_NE(log.find("done: 12 steps"), std::string::npos) << log;
  const std::size_t first = log.find("case 'blast'");
  ASSERT_NE(first, std::string::npos) << log;
  EXPECT_NE(log.find("case 'blast'", first + 1), std::string::npos) << log;
  EXPECT_NE(log.find("step 30 of "), std::string::npos) << log;  // the progress line
}

TEST(RestartIndex, XdmfListsTheWholeRunPerSnapshot) {
  const fs::path d = fresh_scratch("armando_restart_index", "xdmf");
  run_both(d, "[{type: hdf5, every: 5}]");
  EXPECT_EQ(xdmf_steps(d / "full" / "blast.xdmf"), "0 5 10 15 20 25 30 ");
  EXPECT_EQ(read_text(d / "part" / "blast.xdmf"), read_text(d / "full" / "blast.xdmf"));
}

TEST(RestartIndex, XdmfListsTheWholeRunFromOneFilePerRun) {
  const fs::path d = fresh_scratch("armando_restart_index", "xdmf_run_file");
  run_both(d, "[{type: hdf5, every: 5, per_snapshot: false}]");
  EXPECT_EQ(xdmf_steps(d / "part" / "blast.xdmf"), "0 5 10 15 20 25 30 ");
  // The earlier run's file is kept (it holds steps 0-10); the restart wrote its own.
  const std::string x = read_text(d / "part" / "blast.xdmf");
  EXPECT_NE(x.find("blast.h5:/snapshots/0000000005/"), std::string::npos) << x;
  EXPECT_NE(x.find("blast_from_000010.h5:/snapshots/0000000030/"), std::string::npos) << x;
}
