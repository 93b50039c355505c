// import-legacy / export-legacy through the real binary: the 2008 report's Figure 14 case
// written by hand, the tolerant reading rules, every malformed-input rule with its message,
// the input folder left byte for byte as it was, and import -> export -> import reproducing
// every number.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>

#include "armando/io/particle_file.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::read_text;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

// The input.sph of the report's Figure 14 (keys several to a line, as the interface wrote
// them), with V_PART on for a floor of virtual particles.
const char* kFigure14 =
    "PA_SPH 0 NNPS 1 SLE 0 SKF 0 DENS_METHOD 0\n"
    "AVG_VEL 0 V_PART 1 VISC 0\n"
    "ART_VISC 1 ART_HEAT 0 EXT_HEAT 0\n"
    "GRAVITY 0 TIMESTEP 5.000000e-007 STEPS 80 REFRESH 1\n"
    "SAVESTEP 4 TRFLUKA 0.0000e+000 0.0000e+000 0.0000e+000 SFFLUKA 1.0000e-002 EFFLUKA "
    "1.6020e-010 NPFLUKA 5.0000e+012 DTFLUKA 2.0000e-004\n"
    "MAT 21 1 4 1.354e4 1.49e3 1.96 2.047 MAT 21 5 6 -1.5e5 0\n";

class Legacy : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("armando_legacy_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    old_ = root_ / "old";
    fs::create_directories(old_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }

  // A mercury block of n^3 particles (dx 1 mm) above a floor of (n+4)^2 x 2 virtual particles
  // with normal +z, written as old files are: Fortran exponents, ragged spacing.
  void write_block(int n = 4, const std::string& sph = kFigure14) {
    write_text(old_ / "input.sph", sph);
    const double dx = 1e-3, m = 13540 * dx * dx * dx;
    std::string xv = std::to_string(n * n * n) + "\n", st, ot;
    int idx = 0;
    char buf[256];
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          ++idx;
          std::snprintf(buf, sizeof buf, "%d  %.6E %.6E   %.6E 0.0D+00 0.0D+00 0.0D+00\n", idx,
                        (i + 0.5) * dx, (j + 0.5) * dx, (k + 1.5) * dx);
          xv += buf;
          std::snprintf(buf, sizeof buf, "%d %.8E 0.1354D+05 0.0 0.0\n", idx, m);
          st += buf;
          std::snprintf(buf, sizeof buf, "%d 21 %.5E\n", idx, 1.3 * dx);
          ot += buf;
        }
    write_text(old_ / "f_xv.dat", xv);
    write_text(old_ / "f_state.dat", st);
    write_text(old_ / "f_other.dat", ot);
    const int nv = (n + 4) * (n + 4) * 2;
    std::string vxv = std::to_string(nv) + "\n", vst, vot;
    for (int i = -2; i < n + 2; ++i)
      for (int j = -2; j < n + 2; ++j)
        for (int k = 0; k < 2; ++k) {
          ++idx;
          std::snprintf(buf, sizeof buf, "%d %.6E %.6E %.6E 0 0 1\n", idx, (i + 0.5) * dx,
                        (j + 0.5) * dx, (0.5 - k) * dx);
          vxv += buf;
          std::snprintf(buf, sizeof buf, "%d 0.0 1.354E+04 0 0\n", idx);
          vst += buf;
          std::snprintf(buf, sizeof buf, "%d -21 %.5E\n", idx, 1.3 * dx);
          vot += buf;
        }
    write_text(old_ / "v_xv.dat", vxv);
    write_text(old_ / "v_state.dat", vst);
    write_text(old_ / "v_other.dat", vot);
  }

  std::map<std::string, std::string> snapshot_of(const fs::path& dir) const {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(dir))
      if (e.is_regular_file()) files[e.path().string()] = read_text(e.path());
    return files;
  }

  armando::testing::CommandResult import(const fs::path& out, const std::string& extra = "") {
    return run_command(armando_exe() + " import-legacy " + old_.string() + " -o " + out.string() +
                       " " + extra);
  }

  // Import must fail with exit 2, the message must contain `what`, and the legacy folder must
  // be as it was.
  void expect_refused(const std::string& what) {
    const auto before = snapshot_of(old_);
    const auto r = import(root_ / "new");
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << "expected '" << what << "' in: " << r.err;
    EXPECT_EQ(snapshot_of(old_), before);
  }

  void replace_in(const std::string& file, const std::string& from, const std::string& to) {
    std::string s = read_text(old_ / file);
    const auto at = s.find(from);
    ASSERT_NE(at, std::string::npos) << from << " not in " << file;
    s.replace(at, from.size(), to);
    write_text(old_ / file, s);
  }

  fs::path root_, old_;
};

TEST_F(Legacy, Figure14ImportsChecksAndRunsFromItsFolder) {
  write_block();
  const auto before = snapshot_of(old_);
  const auto r = import(root_ / "new");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(snapshot_of(old_), before) << "the importer touched its input folder";
  EXPECT_NE(r.out.find("64 particles"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("128 wall particles"), std::string::npos) << r.out;

  // Every setting names its legacy key.
  const std::string yaml = read_text(root_ / "new" / "case.yaml");
  EXPECT_NE(yaml.find("# MAT 21 parameter 5 (line 6)"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("# PA_SPH 0 (line 1)"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("# TIMESTEP 5.000000e-007 (line 4)"), std::string::npos) << yaml;

  const auto chk =
      run_command(armando_exe() + " check " + (root_ / "new" / "case.yaml").string() + " --print");
  ASSERT_EQ(chk.exit_code, 0) << chk.err;
  for (const char* want :
       {"eos: shock", "rho0: 13540", "c0: 1490", "gamma0: 1.96", "s: 2.047",
        "min_pressure: -150000", "form: \"product\"", "boundaries:", "dt: 5e-07", "steps: 80"})
    EXPECT_NE(chk.out.find(want), std::string::npos) << want << " not in\n" << chk.out;

  // Runs from inside the new folder (its files are relative to the case).
  const auto run = run_command("cd " + (root_ / "new").string() + " && " + armando_exe() +
                               " run case.yaml --steps 4 --output out --quiet");
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_TRUE(fs::exists(root_ / "new" / "out" / "case.yaml") || fs::exists(root_ / "new" / "out"));
  EXPECT_EQ(snapshot_of(old_), before);
}

TEST_F(Legacy, ParticlesKeepEveryNumberAndTheWallNormals) {
  write_block(3);
  ASSERT_EQ(import(root_ / "new").exit_code, 0);
  std::vector<std::string> names;
  const auto ps = armando::read_particle_file(root_ / "new" / "particles.h5", &names);
  ASSERT_EQ(ps.size(), 27u);
  EXPECT_EQ(names, std::vector<std::string>{"material_21"});
  EXPECT_DOUBLE_EQ(ps.x[2][0], 1.5e-3);
  EXPECT_DOUBLE_EQ(ps.rho[0], 13540.0);
  EXPECT_DOUBLE_EQ(ps.h[0], 1.3e-3);
  EXPECT_NEAR(ps.m[0], 13540e-9, 1e-16);
  const auto walls = armando::read_particle_file(root_ / "new" / "walls.h5");
  ASSERT_EQ(walls.size(), 7u * 7u * 2u);
  EXPECT_EQ(walls.kind[0], armando::Kind::wall);
  ASSERT_TRUE(walls.has_field("normal"));
  EXPECT_DOUBLE_EQ(walls.field("normal").data[2], 1.0);
  EXPECT_DOUBLE_EQ(walls.v[2][0], 0.0) << "normals are not velocities";
  // V_PART 1 becomes boundary/repulsive on the points when the build has it (no mass
  // needed), else fixed wall particles, which weigh in the pair sums and need a mass.
  const std::string yaml = read_text(root_ / "new" / "case.yaml");
  if (yaml.find("type: repulsive, shape: points") == std::string::npos) {
    EXPECT_GT(walls.m[0], 0.0) << "mass-0 virtual particles get the mean fluid mass";
  } else {
    EXPECT_EQ(walls.m[0], 0.0) << "wall points are geometry: their mass is kept as read";
    EXPECT_EQ(yaml.find("path: walls.h5, kind: wall"), std::string::npos)
        << "wall points are not particles of the run";
  }
}

TEST_F(Legacy, ToleratesOldFormAndReportsIt) {
  // Blank lines, values on the next line, D exponents, the single-parameter MAT form, and
  // trailing text after the settings.
  write_block(2,
              "\n  PA_SPH   1 NNPS 2 SLE 1 SKF 2 DENS_METHOD 2   ! comment-like junk\n\n"
              "ART_VISC 1 TIMESTEP\n 0.5D-06 STEPS 3 SAVESTEP 1\n"
              "MAT 21 1 1 0.1354D+05\nMAT 21 2 4 1.49D3 1.96 2.047d0\nMAT 21 5 5 -0.15E+06\n");
  const auto r = import(root_ / "new", "--json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ignored text after the settings: '! comment-like junk'"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("NNPS 2 (tree search) becomes the linked-list grid"), std::string::npos);
  EXPECT_NE(r.out.find("h = 2.0 (m/rho)^(1/d)"), std::string::npos);
  const auto chk =
      run_command(armando_exe() + " check " + (root_ / "new" / "case.yaml").string() + " --print");
  ASSERT_EQ(chk.exit_code, 0) << chk.err;
  for (const char* want : {"kernel:\n  type: quintic", "normalized_summation", "type: density",
                           "factor: 2", "dt: 5e-07", "min_pressure: -150000", "form: \"squares\""})
    EXPECT_NE(chk.out.find(want), std::string::npos) << want << " not in\n" << chk.out;
}

TEST_F(Legacy, UnknownKeyNamesLineAndNearestKey) {
  write_block(2, "TIMESTEPP 1e-7 STEPS 2\nMAT 21 1 4 13540 1490 1.96 2.047\n");
  expect_refused("input.sph:1: unknown key 'TIMESTEPP'; did you mean 'TIMESTEP'?");
}

TEST_F(Legacy, KeyGivenTwice) {
  write_block(2, "TIMESTEP 1e-7 STEPS 2\nSTEPS 3\nMAT 21 1 4 13540 1490 1.96 2.047\n");
  expect_refused("input.sph:2: STEPS is given twice (first at line 1)");
}

TEST_F(Legacy, MatParameterTheEosDoesNotHave) {
  write_block(2, "TIMESTEP 1e-7 STEPS 2\nMAT 21 1 4 13540 1490 1.96 2.047\nMAT 21 7 7 1.0\n");
  expect_refused("input.sph:3: MAT 21 sets parameter 7, but the shock EOS has 6");
}

TEST_F(Legacy, MatParameterSetTwice) {
  write_block(2, "TIMESTEP 1e-7 STEPS 2\nMAT 21 1 4 13540 1490 1.96 2.047\nMAT 21 4 4 2.0\n");
  expect_refused("input.sph:3: MAT 21 sets parameter 4 (s) again (first at line 2)");
}

TEST_F(Legacy, MaterialWithoutMatLine) {
  write_block(2, "TIMESTEP 1e-7 STEPS 2\nMAT 22 1 4 13540 1490 1.96 2.047\n");
  expect_refused("particles use material 21 but no MAT line gives its parameters");
}

TEST_F(Legacy, UndocumentedOptionCode) {
  write_block(2, "SKF 7 TIMESTEP 1e-7 STEPS 2\nMAT 21 1 4 13540 1490 1.96 2.047\n");
  expect_refused(
      "input.sph:1: SKF 7 is not a documented code (codes: 0 cubic_spline, 1 "
      "gaussian, 2 quintic)");
}

TEST_F(Legacy, IndexThatSkips) {
  write_block(2);
  replace_in("f_xv.dat", "\n2 ", "\n3 ");
  expect_refused("f_xv.dat:3: particle index 3 where 2 was expected");
}

TEST_F(Legacy, IndexThatRepeats) {
  write_block(2);
  replace_in("f_state.dat", "\n2 ", "\n1 ");
  expect_refused("f_state.dat:2: particle index 1 where 2 was expected");
}

TEST_F(Legacy, RowCountsThatDiffer) {
  write_block(2);
  std::string s = read_text(old_ / "f_other.dat");
  s.erase(s.rfind('\n', s.size() - 2) + 1);  // drop the last row
  write_text(old_ / "f_other.dat", s);
  expect_refused("f_other.dat: 7 rows, but f_xv.dat holds 8 particles");
}

TEST_F(Legacy, CountLineThatDisagrees) {
  write_block(2);
  replace_in("f_xv.dat", "8\n", "9\n");
  expect_refused("f_xv.dat:1: the count says 9 particles but the file holds 8 rows");
}

TEST_F(Legacy, MissingFile) {
  write_block(2);
  fs::remove(old_ / "v_state.dat");
  expect_refused("v_state.dat: missing");
}

TEST_F(Legacy, NotANumber) {
  write_block(2);
  replace_in("f_state.dat", "0.1354D+05", "0.1354Q+05");
  expect_refused("f_state.dat:1: 5 numbers expected, found 2 before '0.1354Q+05");
}

TEST_F(Legacy, NeverWritesIntoItsInputFolder) {
  write_block(2);
  const auto before = snapshot_of(old_);
  const auto r = run_command(armando_exe() + " import-legacy " + old_.string() + " -o " +
                             (old_ / "converted").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is inside the legacy folder"), std::string::npos) << r.err;
  const auto r2 =
      run_command(armando_exe() + " import-legacy " + old_.string() + " -o " + old_.string());
  EXPECT_EQ(r2.exit_code, 2);
  EXPECT_EQ(snapshot_of(old_), before);
  EXPECT_FALSE(fs::exists(old_ / "converted"));
  // A second import into the same folder needs --overwrite.
  ASSERT_EQ(import(root_ / "new").exit_code, 0);
  const auto again = import(root_ / "new");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("--overwrite"), std::string::npos) << again.err;
  EXPECT_EQ(import(root_ / "new", "--overwrite").exit_code, 0);
}

// Case text without comments and the name line: what the numbers and choices are.
std::string settings_of(const std::string& yaml) {
  std::string out, line;
  std::istringstream in(yaml);
  while (std::getline(in, line)) {
    if (const auto h = line.find('#'); h != std::string::npos) line.erase(h);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    if (line.empty() || line.rfind("name:", 0) == 0) continue;
    out += line + "\n";
  }
  return out;
}

TEST_F(Legacy, ImportExportImportReproducesEveryNumber) {
  write_block(3,
              "PA_SPH 1 NNPS 1 SLE 0 SKF 1 DENS_METHOD 1 AVG_VEL 1 V_PART 1 VISC 1 ART_VISC 1 "
              "ART_HEAT 1 GRAVITY 1\nTIMESTEP 1.2345678901234567e-7 STEPS 3 REFRESH 2 SAVESTEP "
              "3\nMAT 21 1 6 13540 1490 1.96 2.047 -1.5e5 1.526e-3\n");
  ASSERT_EQ(import(root_ / "new1").exit_code, 0);
  const auto ex =
      run_command(armando_exe() + " export-legacy " + (root_ / "new1" / "case.yaml").string() +
                  " -o " + (root_ / "old2").string());
  ASSERT_EQ(ex.exit_code, 0) << ex.err;
  EXPECT_EQ(ex.out.find("does not fit"), std::string::npos) << ex.out;
  const auto r2 = run_command(armando_exe() + " import-legacy " + (root_ / "old2").string() +
                              " -o " + (root_ / "new2").string());
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_EQ(settings_of(read_text(root_ / "new1" / "case.yaml")),
            settings_of(read_text(root_ / "new2" / "case.yaml")));
  for (const char* f : {"particles.h5", "walls.h5"}) {
    const auto a = armando::read_particle_file(root_ / "new1" / f);
    const auto b = armando::read_particle_file(root_ / "new2" / f);
    ASSERT_EQ(a.size(), b.size()) << f;
    for (std::size_t i = 0; i < a.size(); ++i) {
      for (int d = 0; d < 3; ++d) {
        EXPECT_EQ(a.x[d][i], b.x[d][i]);
        EXPECT_EQ(a.v[d][i], b.v[d][i]);
      }
      EXPECT_EQ(a.m[i], b.m[i]);
      EXPECT_EQ(a.rho[i], b.rho[i]);
      EXPECT_EQ(a.p[i], b.p[i]);
      EXPECT_EQ(a.e[i], b.e[i]);
      EXPECT_EQ(a.h[i], b.h[i]);
      EXPECT_EQ(a.kind[i], b.kind[i]);
    }
    if (a.has_field("normal")) {
      ASSERT_TRUE(b.has_field("normal")) << f;
      EXPECT_EQ(a.field("normal").data, b.field("normal").data);
    }
  }
}

TEST_F(Legacy, ExportSaysWhatDoesNotFit) {
  // The shock tube: signal viscosity has no legacy switch.
  const auto r = run_command(armando_exe() + " export-legacy " + std::string(ARMANDO_SOURCE_DIR) +
                             "/configs/sod.yaml -o " + (root_ / "sod").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("does not fit: term signal_viscosity has no legacy switch"),
            std::string::npos)
      << r.out;
  EXPECT_NE(read_text(root_ / "sod" / "input.sph").find("MAT 1 1 4 1 1.4"), std::string::npos);
  // A CFL-driven case has no TIMESTEP.
  const auto cfl = run_command(armando_exe() + " export-legacy " + std::string(ARMANDO_SOURCE_DIR) +
                               "/configs/sod.yaml --set time.dt=0 " +
                               "--set time.end_time=0.2 -o " + (root_ / "cfl").string());
  EXPECT_EQ(cfl.exit_code, 2);
  EXPECT_NE(cfl.err.find("time.dt is 0"), std::string::npos) << cfl.err;
}

}  // namespace

namespace {

// The report's examples travel to the old layout and back, and run after the round trip.
TEST_F(Legacy, ReportExamplesRoundTripThroughTheLegacyLayout) {
  const std::string jet =
      std::string(ARMANDO_SOURCE_DIR) + "/configs/legacy_examples/mercury_jet/case.yaml";
  const std::string coarse =
      " --set particles.0.dx=2.5e-3 --set particles.1.dx=2.5e-3 --set particles.2.dx=2.5e-3";
  const auto ex = run_command(armando_exe() + " export-legacy " + jet + coarse + " -o " +
                              (root_ / "jet_old").string());
  ASSERT_EQ(ex.exit_code, 0) << ex.err;
  EXPECT_EQ(ex.out.find("does not fit"), std::string::npos) << ex.out;
  const auto im = run_command(armando_exe() + " import-legacy " + (root_ / "jet_old").string() +
                              " -o " + (root_ / "jet_new").string());
  ASSERT_EQ(im.exit_code, 0) << im.err;
  // The +200 K of the heated middle arrives as specific energy 200 * 139 J/kg.
  const auto ps = armando::read_particle_file(root_ / "jet_new" / "particles.h5");
  double e_max = 0;
  for (double e : ps.e) e_max = std::max(e_max, e);
  EXPECT_DOUBLE_EQ(e_max, 27800.0);
  const auto run = run_command("cd " + (root_ / "jet_new").string() + " && " + armando_exe() +
                               " run case.yaml --steps 3 --output out --quiet");
  EXPECT_EQ(run.exit_code, 0) << run.err;
}

}  // namespace

namespace {

// G_PART 1: free-slip ghost walls on the virtual particles' points and normals.
// The energy a run's sources deposited, from its log line ("" when absent).
std::string deposited(const std::string& log) {
  const std::string key = "energy deposited by sources: ";
  const std::size_t at = log.find(key);
  return at == std::string::npos
             ? ""
             : log.substr(at + key.size(), log.find('\n', at) - at - key.size());
}

// A FLUKA-heated example, reduced: exported (EXT_HEAT with its fluka_binning), re-imported,
// and run from its new folder, depositing the same energy as the case itself.
void fluka_example_round_trip(const fs::path& root, const std::string& name,
                              const std::string& reduce, const std::string& steps,
                              const std::string& allowed_misfit) {
  const std::string src =
      std::string(ARMANDO_SOURCE_DIR) + "/configs/legacy_examples/" + name + "/case.yaml";
  const fs::path old_dir = root / (name + "_old"), new_dir = root / (name + "_new");
  const auto ex =
      run_command(armando_exe() + " export-legacy " + src + reduce + " -o " + old_dir.string());
  ASSERT_EQ(ex.exit_code, 0) << ex.err;
  std::string misfits = ex.out;
  if (!allowed_misfit.empty() && misfits.find(allowed_misfit) != std::string::npos) {
    const std::size_t at = misfits.rfind('\n', misfits.find(allowed_misfit));
    const std::size_t from = at == std::string::npos ? 0 : at;
    misfits.erase(from, misfits.find('\n', from + 1) - from);
  }
  EXPECT_EQ(misfits.find("does not fit"), std::string::npos) << ex.out;
  const std::string sph = read_text(old_dir / "input.sph");
  EXPECT_NE(sph.find("EXT_HEAT 1"), std::string::npos) << sph;
  ASSERT_TRUE(fs::exists(old_dir / "fluka_binning"));
  const auto im =
      run_command(armando_exe() + " import-legacy " + old_dir.string() + " -o " + new_dir.string());
  ASSERT_EQ(im.exit_code, 0) << im.err;
  const std::string yaml = read_text(new_dir / "case.yaml");
  EXPECT_NE(yaml.find("type: fluka"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("# EXT_HEAT 1"), std::string::npos) << yaml;
  const auto a =
      run_command(armando_exe() + " run " + src + reduce + " --steps " + steps +
                  " --set output.writers=[] --output " + (root / (name + "_a")).string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const auto b = run_command("cd " + new_dir.string() + " && " + armando_exe() +
                             " run case.yaml --steps " + steps + " --output out");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_FALSE(deposited(a.err).empty()) << a.err;
  EXPECT_EQ(deposited(a.err), deposited(b.err));
}

TEST_F(Legacy, GraphiteWaveExampleRoundTripsWithItsFlukaHeating) {
  fluka_example_round_trip(root_, "graphite_wave",
                           " --set particles.0.dx=1.2e-3 --set particles.1.dx=1.2e-3 "
                           "--set particles.1.radius=0.0336",
                           "14", "wall particles without a 'normal' field");
}

TEST_F(Legacy, MercuryCurtainExampleRoundTripsWithItsFlukaHeating) {
  fluka_example_round_trip(root_, "mercury_curtain", " --set particles.0.dx=4e-3", "5", "");
}

TEST_F(Legacy, GhostFlagMakesGhostWallsOnTheVirtualParticles) {
  std::string sph = kFigure14;
  sph.replace(sph.find("V_PART 1"), 8, "V_PART 1 G_PART 1");
  write_block(3, sph);
  const auto r = import(root_ / "new");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(boundary/ghost)"), std::string::npos) << r.out;
  const std::string yaml = read_text(root_ / "new" / "case.yaml");
  EXPECT_NE(yaml.find("{type: ghost, shape: points, points: walls.h5}"), std::string::npos) << yaml;
  const auto run =
      run_command("cd " + (root_ / "new").string() + " && " + armando_exe() +
                  " run case.yaml --steps 3 --output out --quiet --summary-json s.json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string s = read_text(root_ / "new" / "s.json");
  EXPECT_NE(s.find("\"particles\": 27,"), std::string::npos)
      << "virtual particles are geometry: " << s;
  EXPECT_EQ(s.find("\"ghosts\": 0,"), std::string::npos) << s;
  // And back: the points are the virtual particles again.
  const auto ex =
      run_command(armando_exe() + " export-legacy " + (root_ / "new" / "case.yaml").string() +
                  " -o " + (root_ / "old2").string());
  ASSERT_EQ(ex.exit_code, 0) << ex.err;
  EXPECT_NE(read_text(root_ / "old2" / "input.sph").find("G_PART 1"), std::string::npos);
  EXPECT_EQ(read_text(root_ / "old2" / "v_xv.dat").substr(0, 3), "98\n");
  const auto again = run_command(armando_exe() + " import-legacy " + (root_ / "old2").string() +
                                 " -o " + (root_ / "new2").string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(armando::read_particle_file(root_ / "new2" / "walls.h5").field("normal").data,
            armando::read_particle_file(root_ / "new" / "walls.h5").field("normal").data);
}

}  // namespace
