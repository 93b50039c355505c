// armando convert through the real binary: hdf5 -> csv -> hdf5 gives back every value of
// every field bit for bit (both hold exact doubles), with the steps; a folder converts as a
// series in step order; the EnSight and VTU writers make their series files; an unknown
// format is bad input listing the valid ones. (VTK's own reader reads the VTU files in
// tests/python/test_convert_vtk.py.)
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "armando/io/fields.hpp"
#include "armando/io/particle_file.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::read_text;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

fs::path scratch(const std::string& name) {
  return armando::testing::fresh_scratch("armando_convert_test", name);
}

// A 2D gas with a temperature field, snapshots at steps 0, 2, 4.
fs::path run_case(const fs::path& d) {
  const fs::path c = write_text(d / "gas.yaml", R"(name: gas
dimension: 2
kernel: cubic_spline
density: continuity
time: {dt: 1.0e-4, steps: 4}
materials:
  gas: {eos: ideal_gas, gamma: 1.4, specific_heat: 718}
particles:
  - {shape: box, min: [0, 0], max: [0.1, 0.05], dx: 0.01, rho: 1.0, e: 2.5, h_factor: 1.3}
terms: [{type: pressure}]
output: {checkpoint: false, writers: [{type: hdf5, every: 2}]}
)");
  const fs::path out = d / "run";
  const auto r = run_command("OMP_NUM_THREADS=1 " + armando_exe() + " run " + c.string() +
                             " --output " + out.string() + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return out;
}

void expect_same(const armando::ParticleSet& a, const armando::ParticleSet& b) {
  ASSERT_EQ(a.n_real, b.n_real);
  EXPECT_EQ(a.dim, b.dim);
  const auto names_a = armando::output_field_names(a);
  EXPECT_EQ(names_a, armando::output_field_names(b));
  for (const auto& f : armando::output_fields(a)) {
    std::vector<double> va, vb;
    armando::gather(a, f, va);
    armando::gather(b, f, vb);
    EXPECT_EQ(va, vb) << f.name;
  }
}

}  // namespace

TEST(Convert, Hdf5ToCsvToHdf5GivesBackEveryValue) {
  const fs::path d = scratch("round");
  const fs::path run = run_case(d);
  auto r = run_command(armando_exe() + " convert " + run.string() + " --to csv -o " +
                       (d / "csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("3 snapshots"), std::string::npos) << r.out;
  for (const char* f : {"gas_000000.csv", "gas_000002.csv", "gas_000004.csv"})
    EXPECT_TRUE(fs::exists(d / "csv" / f)) << f;
  r = run_command(armando_exe() + " convert " + (d / "csv").string() + " --to hdf5 -o " +
                  (d / "back").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (long step : {0L, 2L, 4L}) {
    char name[32];
    std::snprintf(name, sizeof name, "gas_%06ld.h5", step);
    const auto original = armando::read_particle_file(run / name);
    const auto back = armando::read_particle_file(d / "back" / name);
    expect_same(original, back);
    EXPECT_GT(original.field("temperature").data[0], 0.0);
  }
  EXPECT_TRUE(fs::exists(d / "back" / "gas.xdmf"));
}

TEST(Convert, EnsightAndVtuSeries) {
  const fs::path d = scratch("series");
  const fs::path run = run_case(d);
  auto r = run_command(armando_exe() + " convert " + run.string() + " --to ensight -o " +
                       (d / "ens").string() + " --every 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 snapshots"), std::string::npos) << r.out;
  const std::string cas = read_text(d / "ens" / "gas.case");
  EXPECT_NE(cas.find("number of steps: 2"), std::string::npos) << cas;
  r = run_command(armando_exe() + " convert " + (run / "gas_000004.h5").string() +
                  " --to pvd --fields rho,p -o " + (d / "vtu").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string vtu = read_text(d / "vtu" / "gas_000004.vtu");
  EXPECT_NE(vtu.find("Name=\"rho\""), std::string::npos);
  EXPECT_EQ(vtu.find("Name=\"e\""), std::string::npos);  // not selected
  EXPECT_NE(read_text(d / "vtu" / "gas.pvd").find("file=\"gas_000004.vtu\""), std::string::npos);
}

TEST(Convert, BadInput) {
  auto r = run_command(armando_exe() + " convert x.h5 --to vtk");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown format 'vtk'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("vtu, pvd, csv, ensight, hdf5"), std::string::npos) << r.err;
  r = run_command(armando_exe() + " convert missing.h5 --to csv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.h5"), std::string::npos) << r.err;
  const fs::path d = scratch("bad");
  const fs::path run = run_case(d);
  r = run_command(armando_exe() + " convert " + run.string() + " --to csv --fields rho,rhoo -o " +
                  (d / "o").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("rhoo"), std::string::npos) << r.err;
}
