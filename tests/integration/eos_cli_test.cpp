// `armando eos`: the program run as a user runs it, output and exit codes checked.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

struct Result {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Result run_armando(const std::string& args) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto err_file = dir / ("armando_eos_cli_" + std::to_string(::getpid()) + ".err");
  const std::string cmd =
      std::string("'") + ARMANDO_APP + "' " + args + " 2>'" + err_file.string() + "'";
  Result r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = slurp(err_file);
  std::filesystem::remove(err_file);
  return r;
}

// {"p": <number>, "c": <number>} -> the two numbers.
bool parse_json(const std::string& s, double& p, double& c) {
  return std::sscanf(s.c_str(), "{\"p\": %lf, \"c\": %lf}", &p, &c) == 2;
}

const std::string mercury = "shock rho0=13540 c0=1490 gamma0=1.96 s=2.047 min_pressure=-1.5e5";

TEST(EosCli, TextOutputAtReferenceState) {
  const Result r = run_armando("eos " + mercury + " --rho 13540 --e 0");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, "p = 0 Pa  c = 1490 m/s\n");
}

TEST(EosCli, JsonOutputMatchesTheHugoniotForm) {
  const Result r = run_armando("eos " + mercury + " --rho 14894 --e 1000 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  double p = 0, c = 0;
  ASSERT_TRUE(parse_json(r.out, p, c)) << r.out;
  // p = p_H + Gamma rho (e - e_H) written out, mu = 0.1.
  const double rho0 = 13540, c0 = 1490, g0 = 1.96, s = 2.047, mu = 14894.0 / 13540.0 - 1.0;
  const double d = 1.0 - (s - 1.0) * mu;
  const double ph = rho0 * c0 * c0 * mu * (1.0 + mu) / (d * d);
  const double eh = 0.5 * ph / rho0 * mu / (1.0 + mu);
  EXPECT_NEAR(p, ph + g0 * rho0 * (1000.0 - eh), 1e-12 * ph);
  EXPECT_GT(c, c0);
}

TEST(EosCli, TensileClampShowsInJson) {
  const Result r = run_armando("eos " + mercury + " --rho=13000 --e=0 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("{\"p\": -150000, \"c\": ", 0), 0u) << r.out;
}

TEST(EosCli, IdealGasSodState) {
  const Result r = run_armando("eos ideal_gas gamma=1.4 --rho 1 --e 2.5 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  double p = 0, c = 0;
  ASSERT_TRUE(parse_json(r.out, p, c)) << r.out;
  EXPECT_NEAR(p, 1.0, 1e-14);
  EXPECT_NEAR(c, std::sqrt(1.4), 1e-14);
}

TEST(EosCli, UnknownModelNamesTheNearest) {
  const Result r = run_armando("eos shok rho0=1 --rho 1 --e 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("armando: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("did you mean 'shock'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("puff"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(EosCli, MisspeltParameter) {
  const Result r = run_armando("eos shock rho0=13540 c0=1490 gama0=1.96 s=2 --rho 1 --e 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.rfind("armando: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("did you mean 'gamma0'"), std::string::npos) << r.err;
}

TEST(EosCli, BadArguments) {
  for (const std::string args :
       {"eos ideal_gas --rho 1", "eos ideal_gas --e 1", "eos --rho 1 --e 1",
        "eos ideal_gas --rho abc --e 1", "eos ideal_gas --rho -1 --e 1",
        "eos ideal_gas --rho 1 --e 1 --bogus", "eos ideal_gas gamma=1.4 gamma=1.5 --rho 1 --e 1",
        "eos ideal_gas stray --rho 1 --e 1", "eos ideal_gas gamma=0.5 --rho 1 --e 1"}) {
    const Result r = run_armando(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(r.err.rfind("armando: error: ", 0), 0u) << args << ": " << r.err;
  }
}

TEST(EosCli, StateBeyondTheHugoniotLimitIsBadInput) {
  const Result r = run_armando("eos " + mercury + " --rho 30000 --e 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("Hugoniot limit"), std::string::npos) << r.err;
}

TEST(EosCli, HelpListsTheModels) {
  const Result r = run_armando("eos --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("usage: armando eos"), std::string::npos) << r.out;
  for (const char* m :
       {"ideal_gas", "polynomial", "shock", "puff", "tait", "tillotson", "tabulated"})
    EXPECT_NE(r.out.find(m), std::string::npos) << m;
}

TEST(EosCli, TaitAndTillotson) {
  double p = 0, c = 0;
  // Tait, 1 % compressed: B (1.01^7 - 1), B = 1000 * 20^2 / 7.
  Result r = run_armando("eos tait rho0=1000 c0=20 --rho 1010 --e 0 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(parse_json(r.out, p, c)) << r.out;
  EXPECT_NEAR(p, 4122.0201204, 1e-6);
  EXPECT_NEAR(c, 20.60602, 1e-9);
  // Granite (Melosh 1989), compressed: the value of tests/unit/eos_test.cpp.
  r = run_armando(
      "eos tillotson rho0=2680 A=18e9 B=18e9 E0=16e6 a=0.5 b=1.3 alpha=5 beta=5 E_iv=3.5e6 "
      "E_cv=18e6 --rho 3000 --e 1e6 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(parse_json(r.out, p, c)) << r.out;
  EXPECT_NEAR(p, 7.620599157885e+09, 1e-2);
  r = run_armando("eos tillotson rho0=2680 A=18e9 --rho 3000 --e 1e6");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("needs parameter 'B'"), std::string::npos) << r.err;
}

TEST(EosCli, TabulatedFromAFileAndItsErrors) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto table = dir / ("armando_eos_cli_table_" + std::to_string(::getpid()) + ".txt");
  // An ideal gas (gamma 1.4) on 2 x 2 nodes: exact in log space.
  std::ofstream(table) << "density 2\n1 10\nenergy 2\n1e5 1e6\npressure\n4e4 4e5\n4e5 4e6\n"
                          "sound_speed\n236.64319132398464 748.3314773547883\n"
                          "236.64319132398464 748.3314773547883\n";
  Result r = run_armando("eos tabulated file=" + table.string() + " rho0=1 --rho 3 --e 3e5 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  double p = 0, c = 0;
  ASSERT_TRUE(parse_json(r.out, p, c)) << r.out;
  EXPECT_NEAR(p, 0.4 * 3 * 3e5, 1e-6);
  EXPECT_NEAR(c, std::sqrt(1.4 * 0.4 * 3e5), 1e-9);
  // Outside the table: bad input here (the state comes from the command line), naming it.
  r = run_armando("eos tabulated file=" + table.string() + " rho0=1 --rho 30 --e 3e5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("outside the table"), std::string::npos) << r.err;
  // A broken table names its file and line.
  std::ofstream(table) << "density 2\n10 1\n";
  r = run_armando("eos tabulated file=" + table.string() + " rho0=1 --rho 3 --e 3e5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(table.string() + ":2:"), std::string::npos) << r.err;
  std::filesystem::remove(table);
}

}  // namespace
