// The field list every writer shares, and the HDF5 particle file (sprayer / importer / setup).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>

#include "../io/io_test_util.hpp"
#include "armando/error.hpp"
#include "armando/io/fields.hpp"
#include "armando/io/particle_file.hpp"

namespace fs = std::filesystem;
using namespace armando;

namespace {

TEST(OutputFields, CanonicalOrderThenOutputExtras) {
  ParticleSet ps = test::sample_particles(3, 2);
  ps.add_field("internal", 1, "", true, false);  // output=false: never offered
  const auto names = output_field_names(ps);
  EXPECT_EQ(names, (std::vector<std::string>{"position", "velocity", "rho", "p", "e", "c", "m", "h",
                                             "material", "kind", "id", "strain", "temperature"}));
  const auto all = output_fields(ps);
  EXPECT_EQ(all[0].components, 3) << "vectors always carry 3 components";
  EXPECT_EQ(all[0].unit, "m");
  EXPECT_EQ(all[11].components, 2);
  EXPECT_EQ(all[12].unit, "K");
}

TEST(OutputFields, SelectionAndErrors) {
  const ParticleSet ps = test::sample_particles(3, 3);
  const auto sel = select_fields(ps, {"temperature", "velocity"});
  ASSERT_EQ(sel.size(), 2u);
  EXPECT_EQ(sel[0].name, "velocity");
  EXPECT_EQ(sel[1].name, "temperature");
  EXPECT_EQ(select_fields(ps, {}).size(), 13u);
  try {
    select_fields(ps, {"temperatur"}, "writer 'hdf5'");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("writer 'hdf5'"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'temperature'"), std::string::npos) << m;
    EXPECT_NE(m.find("known: position, velocity, rho"), std::string::npos) << m;
  }
}

TEST(OutputFields, GatherCoversRealParticlesOnly) {
  ParticleSet ps = test::sample_particles(4, 3);
  ps.add_ghost(1);
  const auto all = output_fields(ps);
  std::vector<double> buf;
  gather(ps, all[0], buf);  // position, interleaved
  ASSERT_EQ(buf.size(), 12u);
  EXPECT_DOUBLE_EQ(buf[3 * 2 + 0], 2e-3);
  EXPECT_DOUBLE_EQ(buf[3 * 2 + 2], 6e-3);
  gather(ps, all[10], buf);  // id
  EXPECT_EQ(buf, (std::vector<double>{100, 101, 102, 103}));
  gather(ps, all[11], buf);  // strain, 2 components
  ASSERT_EQ(buf.size(), 8u);
  EXPECT_DOUBLE_EQ(buf[2 * 3 + 1], -3e-4);
  std::vector<float> f;
  gather_component(ps, all[1], 1, f);  // vy
  EXPECT_EQ(f, (std::vector<float>{0.f, -1.f, -2.f, -3.f}));
}

TEST(ParticleFile, RoundTripWithMaterialNames) {
  const fs::path dir = test::scratch_dir("particle_file");
  ParticleSet ps = test::sample_particles(50, 2);
  ps.add_ghost(0);  // ghosts are not part of a particle file
  write_particle_file(dir / "p.h5", ps, {"graphite", "steel"});
  std::vector<std::string> mats;
  const ParticleSet back = read_particle_file(dir / "p.h5", &mats);
  EXPECT_EQ(mats, (std::vector<std::string>{"graphite", "steel"}));
  EXPECT_EQ(back.dim, 2);
  ASSERT_EQ(back.size(), 50u);
  EXPECT_EQ(back.n_real, 50u);
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(back.x[k], std::vector<double>(ps.x[k].begin(), ps.x[k].begin() + 50));
  EXPECT_EQ(back.m, std::vector<double>(ps.m.begin(), ps.m.begin() + 50));
  EXPECT_EQ(back.kind, std::vector<Kind>(ps.kind.begin(), ps.kind.begin() + 50));
  EXPECT_EQ(back.id, std::vector<std::uint64_t>(ps.id.begin(), ps.id.begin() + 50));
  EXPECT_EQ(back.field("strain").components, 2);

  // The documented layout, seen by h5py.
  int st = 0;
  const std::string out = test::run_capture(
      "/usr/bin/python3 " + test::io_script("read_h5.py").string() + " " + (dir / "p.h5").string(),
      &st);
  ASSERT_EQ(st, 0);
  const YAML::Node h = YAML::Load(out);
  EXPECT_EQ(h["datasets"]["/particles/position"]["shape"][0].as<int>(), 50);
  EXPECT_EQ(h["datasets"]["/particles/position"]["shape"][1].as<int>(), 3);
  EXPECT_EQ(h["datasets"]["/particles/velocity"]["dtype"].as<std::string>(), "<f8");
  EXPECT_EQ(h["datasets"]["/particles/material"]["dtype"].as<std::string>(), "<i4");
  EXPECT_EQ(h["datasets"]["/particles/extra/temperature"]["shape"].size(), 1u);
  EXPECT_EQ(h["attributes"]["/particles@dim"].as<int>(), 2);
  EXPECT_EQ(h["attributes"]["/particles@n_real"].as<int>(), 50);
  EXPECT_EQ(h["attributes"]["/particles@material_names"][1].as<std::string>(), "steel");
  EXPECT_EQ(h["attributes"]["/particles/extra/temperature@unit"].as<std::string>(), "K");
  EXPECT_EQ(h["attributes"]["/particles/position@unit"].as<std::string>(), "m");
}

// A minimal file made by another tool (e.g. a mesh sprayer in Python): positions and a few
// fields; the rest take their defaults.
TEST(ParticleFile, ReadsAMinimalFileFromAnotherTool) {
  const fs::path dir = test::scratch_dir("particle_file_foreign");
  const fs::path p = dir / "spray.h5";
  int st = 0;
  test::run_capture(
      "/usr/bin/python3 -c \"import h5py, numpy as np, sys; f = h5py.File(sys.argv[1], 'w'); "
      "g = f.create_group('particles'); g['position'] = np.arange(12.0).reshape(4, 3); "
      "g['m'] = np.full(4, 0.5); g.attrs['material_names'] = [b'water']; f.close()\" " +
          p.string(),
      &st);
  ASSERT_EQ(st, 0);
  std::vector<std::string> mats;
  const ParticleSet ps = read_particle_file(p, &mats);
  EXPECT_EQ(mats, std::vector<std::string>{"water"});
  ASSERT_EQ(ps.size(), 4u);
  EXPECT_EQ(ps.n_real, 4u);
  EXPECT_EQ(ps.dim, 3);
  EXPECT_EQ(ps.x[2][3], 11.0);
  EXPECT_EQ(ps.m[1], 0.5);
  EXPECT_EQ(ps.rho[1], 0.0);
  EXPECT_EQ(ps.id, (std::vector<std::uint64_t>{0, 1, 2, 3}));

  test::run_capture(
      "/usr/bin/python3 -c \"import h5py, sys; f = h5py.File(sys.argv[1], 'w'); "
      "f['particles/m'] = [1.0]; f.close()\" " +
          (dir / "bad.h5").string(),
      &st);
  try {
    read_particle_file(dir / "bad.h5");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.h5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("position"), std::string::npos) << e.what();
  }
  {
    std::ofstream(dir / "text.h5") << "not hdf5\n";
    EXPECT_THROW(read_particle_file(dir / "text.h5"), InputError);
  }
}

}  // namespace
