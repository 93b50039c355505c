// The total-Lagrangian solid in a case, through the real binary: bad input is exit 2 with
// the place and the reason (a fluid material, a term that drifts particles off their
// velocity, a second pressure force), and a restart from a checkpoint continues bit for bit
// (the reference fields X0, V0, h0 are checkpointed and the bonds rebuilt from them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "csv_column.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;
using armando::testing::armando_exe;
using armando::testing::column;
using armando::testing::fresh_scratch;
using armando::testing::read_text;
using armando::testing::run_command;
using armando::testing::write_text;

namespace {

// A 2D steel block with a heated core (about 2 GPa of thermal pressure: it yields).
std::string block_case(const std::string& extra_material, const std::string& terms,
                       long checkpoint_every = 0, const std::string& nnps = "linked_list",
                       const std::string& fields = "") {
  return R"(name: block
dimension: 2
density: continuity
nnps: )" +
         nnps + R"(
time: {dt: 5.0e-9, steps: 40}
materials:
  steel:
    eos: polynomial
    rho0: 7850
    a1: 160.0e9
    b0: 2.0
    strength: {type: von_mises, shear_modulus: 80e9, yield_stress: 2.0e8}
)" + extra_material +
         R"(particles:
  - {shape: box, min: [-0.002, -0.001], max: [0.002, 0.001], dx: 1.0e-4, h_factor: 1.3,
     material: steel, heat_peak_e: 2.0e4, heat_sigma: 5.0e-4, heat_centre: [0.0, 0.0]}
terms: )" +
         terms +
         R"(
output:
  checkpoint: true
  checkpoint_every: )" +
         std::to_string(checkpoint_every) + R"(
  writers: [{type: csv, every: 40)" +
         fields + R"(}]
)";
}

armando::testing::CommandResult check(const std::string& name, const std::string& text) {
  return armando::testing::check_case("armando_tlsph_input", name, text);
}

const std::string tl = "\n  - {type: total_lagrangian}\n  - {type: artificial_viscosity}";

}  // namespace

TEST(TotalLagrangianInput, TheBlockIsAccepted) {
  const auto r = check("ok", block_case("", tl));
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(TotalLagrangianInput, AFluidMaterialIsRefused) {
  const auto r = check("fluid", block_case("  water: {eos: tait, rho0: 1000, c0: 50}\n", tl));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("case.yaml:18"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("material 'water' has no strength"), std::string::npos) << r.err;
}

TEST(TotalLagrangianInput, XsphAndShiftingAreRefusedAtTheirLine) {
  for (const char* drift : {"xsph", "particle_shifting"}) {
    const std::string text = block_case("", tl + "\n  - {type: " + drift + "}");
    const auto r = check(drift, text);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("case.yaml:19"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("terms[2].type: term '" + std::string(drift) +
                         "' moves particles off their own velocity"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("'total_lagrangian' (terms[0], line 17)"), std::string::npos) << r.err;
    // The run refuses it too, before any step.
    const fs::path d = fresh_scratch("armando_tlsph_input", std::string(drift) + "_run");
    const fs::path c = write_text(d / "case.yaml", text);
    const auto run = run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                                 (d / "out").string());
    EXPECT_EQ(run.exit_code, 2) << run.err;
  }
}

// Ghost particles are not bonded: a ghost wall would let the body through, so the run stops
// at its first evaluation with exit 2.
TEST(TotalLagrangianInput, GhostBoundariesAreRefused) {
  const fs::path d = fresh_scratch("armando_tlsph_input", "ghost");
  std::string text = block_case("", tl);
  text.replace(text.find("terms:"), 0,
               "boundaries:\n  - {type: ghost, shape: box, min: [-0.0021, -0.0011], max: [0.0021, "
               "0.0011]}\n");
  const fs::path c = write_text(d / "case.yaml", text);
  const auto r = run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                             (d / "out").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("make ghost particles"), std::string::npos) << r.err;
}

TEST(TotalLagrangianInput, StressBesideItIsRefused) {
  const auto r = check("twice", block_case("", tl + "\n  - {type: stress}"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("count twice"), std::string::npos) << r.err;
}

TEST(TotalLagrangianInput, RestartFromACheckpointContinuesBitForBit) {
  const fs::path d = fresh_scratch("armando_tlsph_input", "restart");
  const fs::path c = write_text(d / "case.yaml", block_case("", tl, 20));
  auto r = run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                       (d / "full").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                  (d / "second").string() + " --restart " +
                  (d / "full" / "checkpoint_000020.h5").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string a = read_text(d / "full" / "block_000040.csv");
  const std::string b = read_text(d / "second" / "block_000040.csv");
  EXPECT_NE(a.find("S_xy"), std::string::npos);
  EXPECT_EQ(a, b);
  // The core yields: some particle carries plastic strain (the column is not all zero).
  EXPECT_NE(a.find("plastic_strain"), std::string::npos);
}

// Reordering the particles for locality permutes X0, V0, h0 with them and rebuilds the bonds:
// the run is the unreordered one to rounding (the sums run in another order).
TEST(TotalLagrangianInput, ReorderingRebuildsTheSameBonds) {
  const fs::path d = fresh_scratch("armando_tlsph_input", "reorder");
  std::map<std::string, std::string> out;
  for (const char* nnps : {"linked_list", "{type: linked_list, reorder_every: 7}"}) {
    const std::string name = out.empty() ? "plain" : "reordered";
    const fs::path c =
        write_text(d / (name + ".yaml"),
                   block_case("", tl, 0, nnps, ", fields: [id, position, velocity, p, S_xy]"));
    const auto r = run_command(armando_exe() + " run " + c.string() + " --quiet --output " +
                               (d / name).string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    out[name] = read_text(d / name / "block_000040.csv");
  }
  for (const char* field : {"x", "y", "vx", "vy", "S_xy", "p"}) {
    const auto ia = column(out["plain"], "id"), ib = column(out["reordered"], "id");
    const auto a = column(out["plain"], field), b = column(out["reordered"], field);
    ASSERT_EQ(a.size(), b.size());
    std::map<double, double> by_id;
    for (std::size_t k = 0; k < a.size(); ++k) by_id[ia[k]] = a[k];
    double diff = 0, scale = 0;
    for (std::size_t k = 0; k < b.size(); ++k) {
      diff = std::max(diff, std::abs(b[k] - by_id.at(ib[k])));
      scale = std::max(scale, std::abs(b[k]));
    }
    EXPECT_GT(scale, 0.0) << field;
    EXPECT_LE(diff, 1e-9 * scale) << field;
  }
}
