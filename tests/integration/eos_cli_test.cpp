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
  for (const char* m : {"ideal_gas", "polynomial", "shock", "puff"})
    EXPECT_NE(r.out.find(m), std::string::npos) << m;
}

}  // namespace
