// Inputs that used to be accepted silently: duplicate keys and second YAML documents, paths
// in names, loose --set indices, a spray onto its own input, bad values in a particle file,
// restarts from a checkpoint of another case or with broken values, oversized case files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "armando/io/checkpoint.hpp"
#include "armando/io/particle_file.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::fresh_scratch;
using armando::testing::read_text;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

std::string tube(const std::string& extra = "", const std::string& name = "tube") {
  return "name: " + name + R"(
dimension: 1
density: summation
time:
  dt: 0.001
  steps: 4
materials:
  gas: {eos: ideal_gas, gamma: 1.4}
particles:
  - {shape: box, min: [0], max: [1], dx: 0.01, e: 2.5, h: 0.02}
terms: [{type: pressure}]
output: {checkpoint_every: 2, writers: [{type: csv, every: 2}]}
)" + extra;
}

armando::testing::CommandResult check_text(const fs::path& d, const std::string& text,
                                           const std::string& extra = "") {
  const fs::path f = write_text(d / "case.yaml", text);
  return run_command(armando_exe() + " check " + f.string() + " " + extra);
}

}  // namespace

TEST(InputGuard, DuplicateKeyNamesBothLines) {
  const fs::path d = fresh_scratch("armando_guard", "dup");
  std::string t = tube();
  t.replace(t.find("  steps: 4\n"), 11, "  steps: 4\n  dt: 0.002\n");
  const auto r = check_text(d, t);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("case.yaml:7:3: duplicate key 'dt' (first at line 5)"), std::string::npos)
      << r.err;
}

TEST(InputGuard, SecondYamlDocumentIsRefused) {
  const fs::path d = fresh_scratch("armando_guard", "docs");
  const auto r = check_text(d, tube() + "---\nname: other\n");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("second YAML document"), std::string::npos) << r.err;
}

TEST(InputGuard, NamesAreFileNamesNotPaths) {
  const fs::path d = fresh_scratch("armando_guard", "paths");
  auto r = check_text(d, tube("", "../../escape"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("name '../../escape' must be a file name"), std::string::npos) << r.err;
  std::string t = tube();
  t.replace(t.find("output: {"), 9, "output: {log_file: ../../x.log, ");
  r = check_text(d, t);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("output.log_file '../../x.log' must be a file name"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(d.parent_path().parent_path() / "x.log"));
}

TEST(InputGuard, SetIndicesAreWholeNumbers) {
  const fs::path d = fresh_scratch("armando_guard", "set");
  for (const char* key : {"terms.1e3.alpha=1", "terms.1foo.alpha=1", "terms.-1.alpha=1"}) {
    const auto r = check_text(d, tube(), std::string("--set ") + key);
    EXPECT_EQ(r.exit_code, 2) << key << r.err;
    EXPECT_NE(r.err.find("must be a list index"), std::string::npos) << key << r.err;
  }
  EXPECT_EQ(check_text(d, tube(), "--set terms.0.type=pressure").exit_code, 0);
}

TEST(InputGuard, CaseFileSizeIsCapped) {
  const auto r = run_command("timeout 20 " + armando_exe() + " check /dev/zero");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("larger than 16 MiB"), std::string::npos) << r.err;
}

TEST(InputGuard, SprayRefusesToOverwriteItsInput) {
  const fs::path d = fresh_scratch("armando_guard", "spray");
  const fs::path mesh = fs::path(ARMANDO_SOURCE_DIR) / "tests" / "data" / "meshes";
  const fs::path copy = d / "v.geo";
  fs::copy_file(mesh / "cube.geo", copy);
  const std::string before = read_text(copy);
  const auto r = run_command(armando_exe() + " spray " + copy.string() + " --dx 0.01 -o " +
                             (d / "." / "v.geo").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("is the input mesh"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(copy), before);
}

TEST(InputGuard, BadValuesInAParticleFileAreNamed) {
  const fs::path d = fresh_scratch("armando_guard", "file");
  armando::ParticleSet ps;
  ps.dim = 1;
  for (int i = 0; i < 5; ++i) {
    const std::size_t k = ps.add_real();
    ps.x[0][k] = 0.01 * i;
    ps.m[k] = 0.01;
    ps.h[k] = 0.02;
    ps.rho[k] = 1.0;
    ps.id[k] = static_cast<std::uint64_t>(i);
  }
  const std::string c = R"(
name: f
dimension: 1
time: {dt: 0.001, steps: 2}
materials:
  gas: {eos: ideal_gas, gamma: 1.4}
particles:
  - {shape: file, path: p.h5, material: gas}
terms: [{type: pressure}]
)";
  write_text(d / "f.yaml", c);
  for (const double bad : {-1.0, std::nan("")}) {
    ps.rho[3] = bad;
    armando::write_particle_file(d / "p.h5", ps, {"gas"});
    const auto r = run_command(armando_exe() + " run " + (d / "f.yaml").string() + " --output " +
                               (d / "out").string() + " --overwrite");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("dataset 'rho' holds"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("at index 3"), std::string::npos) << r.err;
  }
}

TEST(InputGuard, RestartChecksTheCaseAndEveryValue) {
  const fs::path d = fresh_scratch("armando_guard", "restart");
  const fs::path c = write_text(d / "tube.yaml", tube());
  auto r = run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                       (d / "a").string() + " --steps 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path ck = d / "a" / "checkpoint_000002.h5";
  ASSERT_TRUE(fs::exists(ck));

  // Another case: other material parameters.
  std::string other = tube();
  other.replace(other.find("gamma: 1.4"), 10, "gamma: 1.67");
  const fs::path c2 = write_text(d / "other.yaml", other);
  r = run_command(armando_exe() + " run " + c2.string() + " --quiet --output " +
                  (d / "b").string() + " --restart " + ck.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("was written by a different case (materials differ)"), std::string::npos)
      << r.err;
  r = run_command(armando_exe() + " run " + c2.string() + " --quiet --output " +
                  (d / "b").string() + " --restart " + ck.string() + " --restart-anyway");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // A longer run of the same case is the same physics.
  r = run_command(armando_exe() + " run " + c.string() + " --quiet --output " + (d / "c").string() +
                  " --restart " + ck.string() + " --steps 6");
  EXPECT_EQ(r.exit_code, 0) << r.err;

  // Broken values: NaN density, NaN time, negative step.
  armando::CheckpointState st;
  const armando::ParticleSet good = armando::read_checkpoint(ck, st);
  struct Broken {
    const char* what;
    void (*apply)(armando::ParticleSet&, armando::CheckpointState&);
  };
  const Broken broken[] = {
      {"'rho' holds nan at index 7",
       [](armando::ParticleSet& p, armando::CheckpointState&) { p.rho[7] = std::nan(""); }},
      {"time nan",
       [](armando::ParticleSet&, armando::CheckpointState& s) { s.time = std::nan(""); }},
      {"step -5 is negative",
       [](armando::ParticleSet&, armando::CheckpointState& s) { s.step = -5; }},
      {"next_dt", [](armando::ParticleSet&, armando::CheckpointState& s) {
         s.scalars["next_dt"] = std::nan("");
       }}};
  for (const auto& b : broken) {
    armando::ParticleSet p = good;
    armando::CheckpointState s = st;
    b.apply(p, s);
    const fs::path bad = d / "bad.h5";
    armando::write_checkpoint(bad, p, s);
    r = run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                    (d / "x").string() + " --restart " + bad.string() + " --restart-anyway");
    EXPECT_EQ(r.exit_code, 2) << b.what << "\n" << r.err;
    EXPECT_NE(r.err.find(b.what), std::string::npos) << r.err;
  }
  // Missing integrator state: the leap-frog's predictor reads the last rates (a, de/dt,
  // drho/dt) at every step but the first, with or without the next dt in the checkpoint.
  for (const char* gone : {"rates.a0", "rates.dedt", "rates.drhodt"}) {
    armando::CheckpointState s = st;
    ASSERT_TRUE(s.scalars.count("next_dt"));
    ASSERT_TRUE(s.extra.count(gone)) << gone;
    s.extra.erase(gone);
    const fs::path file = d / (std::string("no_") + gone + ".h5");
    armando::write_checkpoint(file, good, s);
    r = run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                    (d / (std::string("y_") + gone)).string() + " --restart " + file.string());
    EXPECT_EQ(r.exit_code, 2) << gone << "\n" << r.err;
    EXPECT_NE(r.err.find(std::string("lacks '/checkpoint/extra/") + gone + "'"), std::string::npos)
        << r.err;
  }
  // An integrator that reads no rates (predictor-corrector): the accelerations are needed
  // when the next dt is not in the checkpoint (its force condition reads them), and only then.
  std::string pc_text = tube();
  pc_text.replace(pc_text.find("dimension: 1"), 12,
                  "dimension: 1\nintegrator: predictor_corrector");
  const fs::path pc = write_text(d / "tube_pc.yaml", pc_text);
  r = run_command(armando_exe() + " run " + pc.string() + " --quiet --output " +
                  (d / "pc").string() + " --steps 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  armando::CheckpointState pst;
  const armando::ParticleSet pgood =
      armando::read_checkpoint(d / "pc" / "checkpoint_000002.h5", pst);
  EXPECT_EQ(pst.extra.count("rates.dedt"), 0u) << "the predictor-corrector keeps no de/dt";
  {
    armando::CheckpointState s = pst;
    ASSERT_TRUE(s.scalars.count("next_dt"));
    s.extra.erase("rates.a0");
    s.scalars.erase("next_dt");
    armando::write_checkpoint(d / "pc_norates.h5", pgood, s);
    r = run_command(armando_exe() + " run " + pc.string() + " --quiet --output " +
                    (d / "pcy").string() + " --restart " + (d / "pc_norates.h5").string());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("lacks '/checkpoint/extra/rates.a0'"), std::string::npos) << r.err;
  }
  {
    armando::CheckpointState s = pst;
    for (const char* a : {"rates.a0", "rates.a1", "rates.a2"}) s.extra.erase(a);
    armando::write_checkpoint(d / "pc_nodt_rates.h5", pgood, s);
    r = run_command(armando_exe() + " run " + pc.string() + " --quiet --output " +
                    (d / "pcz").string() + " --restart " + (d / "pc_nodt_rates.h5").string());
    EXPECT_EQ(r.exit_code, 0) << "the next dt is in the checkpoint\n" << r.err;
  }
}
