// Beam sources through the simulation: energy balance of source/fluka on a particle lattice
// covering the binning (Cartesian and R-Phi-Z, within 1 %), exact energy accounting in time
// (constant window, bunch trains, tabulated profile: the energy deposited equals the
// profile's integral to rounding, with both integrators, for windows that do not fall on
// step boundaries), re-sampling, source/deposit, and bad input through the real binary.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "armando/case.hpp"
#include "armando/fluka/binned_field.hpp"
#include "armando/plugin_loader.hpp"
#include "armando/simulation.hpp"
#include "run_command.hpp"
#include "usrbin_samples.hpp"

namespace {

namespace fs = std::filesystem;
using namespace armando;

constexpr double kRho0 = 13540.0, kCv = 139.0, kPrimaries = 1e12, kEnergyFactor = 1.602176634e-10;
constexpr double kDx = 2.5e-3;  // lattice spacing [m]

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("armando_fluka_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// A mercury lattice over [-2, 2]^2 x [0, 8] cm, only the heating term, fixed dt.
std::string lattice_case(const std::string& integrator, double dt, long steps,
                         const std::string& source, const std::string& velocity = "[0, 0, 0]",
                         double dx = kDx) {
  return "name: fluka_energy\ndimension: 3\nkernel: cubic_spline\nnnps: linked_list\n"
         "density: continuity\nsmoothing: constant\nintegrator: " +
         integrator + "\ntime: {dt: " + num(dt) + ", steps: " + std::to_string(steps) +
         "}\nmaterials:\n  hg: {eos: shock, rho0: 13540.0, c0: 1490.0, gamma0: 1.96, s: 2.047, "
         "specific_heat: 139.0}\n"
         "particles:\n  - {shape: box, min: [-0.02, -0.02, 0.0], max: [0.02, 0.02, 0.08], dx: " +
         num(dx) + ", offset: cell, h_factor: 1.3, material: hg, v: " + velocity +
         "}\nterms: [heating]\nsources:\n  - " + source +
         "\noutput: {checkpoint: false, writers: []}\n";
}

struct Deposit {
  double deposited = 0;  // sum m (e_end - e_0) [J]
  double sampled = 0;    // sum E_i V_i of the source's field: what the profile spreads [J]
  std::size_t n = 0;
};

// A simulation of the case text, writing into a fresh folder `out` under dir.
std::unique_ptr<Simulation> simulation(const std::string& yaml, const fs::path& dir,
                                       const std::string& out = "out") {
  Registry& reg = global_registry();
  const Case c = load_case_text(yaml, dir, {}, reg);
  RunOptions opt;
  opt.output_dir = dir / out;
  opt.quiet = true;
  return std::make_unique<Simulation>(c, reg, opt);
}

Deposit run_case(const std::string& yaml, const fs::path& dir, long steps, const char* field) {
  const auto sim = simulation(yaml, dir);
  const ParticleSet& ps = sim->particles();
  std::vector<double> e0(ps.n_real);
  for (std::size_t i = 0; i < ps.n_real; ++i) e0[ps.id[i]] = ps.e[i];
  Deposit r;
  r.n = ps.n_real;
  const auto& f = ps.field(field).data;
  const bool volumetric = std::string(field).find("energy_density") != std::string::npos;
  for (std::size_t i = 0; i < ps.n_real; ++i)
    r.sampled += volumetric ? f[i] * ps.m[i] / ps.rho[i] : f[i] * ps.m[i];
  for (long s = 0; s < steps; ++s) sim->advance();
  for (std::size_t i = 0; i < ps.n_real; ++i) r.deposited += ps.m[i] * (ps.e[i] - e0[ps.id[i]]);
  return r;
}

double beam_energy(const fluka::Detector& d) { return d.integral() * kEnergyFactor * kPrimaries; }

std::string fluka_source(const std::string& file, const std::string& timing) {
  return "{type: fluka, file: " + file + ", primaries: " + num(kPrimaries) + ", " + timing + "}";
}

void write_binning(const fs::path& f, const fluka::Detector& d) {
  fluka::Usrbin u = armando::testing::usrbin_run("energy balance");
  u.detectors.push_back(d);
  fluka::write_usrbin(f, u, fluka::Form::binary);
}

TEST(FlukaEnergy, CartesianLatticeReceivesTheBinningsEnergy) {
  const fs::path dir = scratch("cart");
  const fluka::Detector d = armando::testing::cartesian_gaussian(20, 20, 20);
  write_binning(dir / "cart.bnn", d);
  const double dt = 1e-8;
  const Deposit r = run_case(lattice_case("predictor_corrector", dt, 7,
                                          fluka_source("cart.bnn", "duration: " + num(4.3 * dt))),
                             dir, 7, "sources[0].energy_density");
  const double expected = beam_energy(d);
  std::printf("Cartesian: %zu particles receive %.6g J, the binning holds %.6g J (%.3e)\n", r.n,
              r.deposited, expected, r.deposited / expected - 1);
  EXPECT_NEAR(r.deposited, expected, 0.01 * expected);
  // The time integration adds exactly what the field spreads.
  EXPECT_NEAR(r.deposited, r.sampled, 1e-11 * r.sampled);
  fs::remove_all(dir);
}

TEST(FlukaEnergy, CylindricalLatticeReceivesTheBinningsEnergy) {
  const fs::path dir = scratch("cyl");
  const fluka::Detector d = armando::testing::cylindrical_spot(20, 16, 20);
  write_binning(dir / "cyl.bnn", d);
  const double dt = 1e-8;
  for (const char* integrator : {"leapfrog", "predictor_corrector"}) {
    const Deposit r = run_case(
        lattice_case(integrator, dt, 6, fluka_source("cyl.bnn", "duration: " + num(3 * dt))), dir,
        6, "sources[0].energy_density");
    const double expected = beam_energy(d);
    std::printf("R-Phi-Z (%s): %zu particles receive %.6g J, the binning holds %.6g J (%.3e)\n",
                integrator, r.n, r.deposited, expected, r.deposited / expected - 1);
    EXPECT_NEAR(r.deposited, expected, 0.01 * expected);
    EXPECT_NEAR(r.deposited, r.sampled, 1e-11 * r.sampled);
  }
  fs::remove_all(dir);
}

TEST(FlukaEnergy, BunchTrainsAndTablesDepositExactlyTheirIntegral) {
  const fs::path dir = scratch("bunches");
  write_binning(dir / "cart.bnn", armando::testing::cartesian_gaussian(10, 10, 10));
  const double dt = 1e-8;
  // Bunches shorter than a step, starting and ending inside steps; a triangular table.
  std::ofstream(dir / "profile.txt") << "# t [s]  relative power\n0 0\n"
                                     << num(2.2 * dt) << " 3.0\n"
                                     << num(5.1 * dt) << " 0\n";
  const std::string timings[] = {
      "profile: bunches, start: " + num(0.45 * dt) +
          ", bunches: 3, bunch_length: " + num(0.3 * dt) + ", bunch_spacing: " + num(1.7 * dt),
      "profile: bunches, start: 0, bunches: 4, bunch_length: " + num(1.5 * dt) +
          ", bunch_spacing: " + num(1.5 * dt),
      "profile: table, start: " + num(0.2 * dt) + ", profile_file: profile.txt",
  };
  for (const auto& timing : timings)
    for (const char* integrator : {"leapfrog", "predictor_corrector"}) {
      // A coarser lattice (1024 particles): exactness does not depend on it.
      const Deposit r = run_case(
          lattice_case(integrator, dt, 8, fluka_source("cart.bnn", timing), "[0, 0, 0]", 5e-3), dir,
          8, "sources[0].energy_density");
      EXPECT_NEAR(r.deposited, r.sampled, 1e-12 * r.sampled) << integrator << " " << timing;
      ASSERT_GT(r.sampled, 0);
    }
  // Stopping in the middle of the train: only the bunches so far (2 of 3 here, after the
  // second bunch ends at 0.45 + 1.7 + 0.3 = 2.45 dt and before the third starts at 3.85 dt).
  const Deposit half =
      run_case(lattice_case("predictor_corrector", dt, 3, fluka_source("cart.bnn", timings[0])),
               dir, 3, "sources[0].energy_density");
  EXPECT_NEAR(half.deposited, 2.0 / 3.0 * half.sampled, 1e-12 * half.sampled);
  fs::remove_all(dir);
}

TEST(FlukaSource, ResamplesAtTheCurrentPositions) {
  const fs::path dir = scratch("resample");
  const fluka::Detector d = armando::testing::cartesian_gaussian(10, 10, 10);
  write_binning(dir / "cart.bnn", d);
  const fluka::Usrbin stored = fluka::read_usrbin(dir / "cart.bnn");  // float32 values
  const fluka::BinnedField field(stored.detectors[0], "cart.bnn");
  const double dt = 1e-5, v = 50.0;  // 0.5 mm per step along x
  for (long every : {0L, 1L}) {
    const std::string src =
        fluka_source("cart.bnn", "duration: 1.0, resample_every: " + std::to_string(every));
    const auto sim = simulation(lattice_case("leapfrog", dt, 4, src, "[50.0, 0, 0]"), dir,
                                "out" + std::to_string(every));
    for (int s = 0; s < 4; ++s) sim->advance();
    const ParticleSet& ps = sim->particles();
    const auto& E = ps.field("sources[0].energy_density").data;
    // every = 1: sampled at the start of the last step (one step back); 0: at the start.
    const double back = every == 1 ? v * dt : 4 * v * dt;
    const double scale = kEnergyFactor * kPrimaries / 1e-6;
    double worst = 0, peak = 0;
    for (std::size_t i = 0; i < ps.n_real; ++i) {
      const double want = scale * field.interpolate((ps.x[0][i] - back) / 0.01, ps.x[1][i] / 0.01,
                                                    ps.x[2][i] / 0.01);
      worst = std::max(worst, std::abs(E[i] - want));
      peak = std::max(peak, want);
    }
    EXPECT_LT(worst, 1e-9 * peak) << "resample_every " << every;
  }
  fs::remove_all(dir);
}

TEST(DepositSource, TemperatureRiseInARegion) {
  const fs::path dir = scratch("deposit");
  const double dt = 1e-8;
  const std::string box =
      "{type: deposit, temperature_rise: 200.0, shape: box, lower: [-0.01, -0.01, 0.02], "
      "upper: [0.01, 0.01, 0.05], duration: " +
      num(2.5 * dt) + "}";
  const auto sim = simulation(lattice_case("leapfrog", dt, 4, box), dir);
  for (int s = 0; s < 4; ++s) sim->advance();
  const ParticleSet& ps = sim->particles();
  std::size_t inside = 0;
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    const bool in = std::abs(ps.x[0][i]) <= 0.01 && std::abs(ps.x[1][i]) <= 0.01 &&
                    ps.x[2][i] >= 0.02 && ps.x[2][i] <= 0.05;
    inside += in;
    ASSERT_NEAR(ps.e[i], in ? kCv * 200.0 : 0.0, 1e-9 * kCv * 200.0) << i;
  }
  EXPECT_EQ(inside, 8u * 8u * 12u);
  fs::remove_all(dir);
}

TEST(DepositSource, GaussianAboutAnAxis) {
  const fs::path dir = scratch("deposit_gauss");
  const double dt = 1e-8, sigma = 4e-3;
  const std::string g =
      "{type: deposit, specific_energy: 1000.0, shape: gaussian, centre: [0.001, 0, 0], "
      "axis: [0, 0, 1], sigma: " +
      num(sigma) + ", profile: bunches, bunches: 2, bunch_length: " + num(0.4 * dt) +
      ", bunch_spacing: " + num(dt) + "}";
  const auto sim = simulation(lattice_case("predictor_corrector", dt, 3, g), dir);
  for (int s = 0; s < 3; ++s) sim->advance();
  const ParticleSet& ps = sim->particles();
  for (std::size_t i = 0; i < ps.n_real; ++i) {
    const double dx = ps.x[0][i] - 0.001, dy = ps.x[1][i];
    const double want = 1000.0 * std::exp(-0.5 * (dx * dx + dy * dy) / (sigma * sigma));
    ASSERT_NEAR(ps.e[i], want, 1e-9 * 1000.0) << i;
  }
  fs::remove_all(dir);
}

// ---- bad input through the real binary: exit 2 with the file, record and byte ----

TEST(FlukaCli, BadFilesAndParametersAreExit2) {
  using armando::testing::armando_exe;
  using armando::testing::run_command;
  const fs::path dir = scratch("cli");
  fluka::Usrbin u = armando::testing::usrbin_run("cli");
  u.detectors.push_back(armando::testing::cartesian_gaussian(4, 4, 4));
  const std::string bytes = fluka::format_usrbin_binary(u, false);
  std::ofstream(dir / "cut.bnn", std::ios::binary) << bytes.substr(0, 300);
  std::ofstream(dir / "good.bnn", std::ios::binary) << bytes;
  std::ofstream(dir / "empty.bnn");
  auto r = run_command(armando_exe() + " inspect fluka " + (dir / "cut.bnn").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cut.bnn: record 3 (binning 1 data) at byte 222: record marker says 256 "
                       "bytes but only 74 follow"),
            std::string::npos)
      << r.err;
  r = run_command(armando_exe() + " inspect fluka " + (dir / "empty.bnn").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("empty.bnn: empty file"), std::string::npos) << r.err;
  r = run_command(armando_exe() + " inspect fluka " + (dir / "good.bnn").string() +
                  " --detector 7");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no binning numbered or named '7'; binnings: 1 \"EneDep\""),
            std::string::npos)
      << r.err;
  r = run_command(armando_exe() + " inspect fluka " + (dir / "good.bnn").string() + " --at 1,2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--at needs three coordinates"), std::string::npos) << r.err;
  r = run_command(armando_exe() + " inspect fluka " + (dir / "good.bnn").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("binning 1 \"EneDep\": Cartesian (type 10)"), std::string::npos) << r.out;

  // A case pointing at the truncated file, and one with a bad profile.
  const auto write_case = [&](const std::string& name, const std::string& source) {
    std::ofstream(dir / name) << lattice_case("leapfrog", 1e-8, 2, source);
    return (dir / name).string();
  };
  r = run_command(armando_exe() + " run " +
                  write_case("cut.yaml", fluka_source("cut.bnn", "duration: 1e-7")) + " --output " +
                  (dir / "o1").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cut.bnn: record 3 (binning 1 data) at byte 222"), std::string::npos)
      << r.err;
  r = run_command(armando_exe() + " run " +
                  write_case("nodt.yaml", fluka_source("good.bnn", "profile: constant")) +
                  " --output " + (dir / "o2").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("duration"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("needs a deposition time duration > 0 s (DTFLUKA)"), std::string::npos)
      << r.err;
  r = run_command(
      armando_exe() + " run " +
      write_case("spacing.yaml", fluka_source("good.bnn",
                                              "profile: bunches, bunches: 3, "
                                              "bunch_length: 1e-8, bunch_spacing: 5e-9")) +
      " --output " + (dir / "o3").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bunch_spacing (start to start) must be at least bunch_length"),
            std::string::npos)
      << r.err;
  fs::remove_all(dir);
}

}  // namespace
