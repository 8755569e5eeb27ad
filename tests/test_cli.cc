/* eoskit tests: the eval and info subcommands, on strings. */
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "equation_of_state.h"
#include "test_util.hpp"

using eoskit::test::flt_eps;
using eoskit::test::rel_err;

namespace {

struct Outcome {
  int status;
  std::string out, err;
};

eoskit::test::TempFile *params_file() {
#if defined(EOS_ISOTHERMAL_GAS)
  static eoskit::test::TempFile f(
      "EoS:\n  isothermal_internal_energy: 3.\n  mean_molecular_weight: 1.\n");
#else
  static eoskit::test::TempFile f("EoS:\n  mean_molecular_weight: 1.\n");
#endif
  return &f;
}

Outcome eval(const std::string &input) {
  std::istringstream in(input);
  std::ostringstream out, err;
  eoskit::cli::EvalOptions opt;
  opt.params = params_file()->path();
  const int status = eoskit::cli::run_eval(in, out, err, opt);
  return {status, out.str(), err.str()};
}

std::vector<std::vector<double>> rows(const std::string &text) {
  std::vector<std::vector<double>> r;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream l(line);
    std::vector<double> v;
    for (double x; l >> x;) v.push_back(x);
    r.push_back(v);
  }
  return r;
}

TEST(Eval, AnswersEveryGoodLineInSI) {
  const Outcome r = eval("# a comment\n\n0 2 3\n0 1000 1e6   # trailing comment\n");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("<stdin>"), std::string::npos) << r.err; /* no line reported */
  const auto v = rows(r.out);
  ASSERT_EQ(v.size(), 2u);
  const double g = hydro_gamma_d;
#if defined(EOS_ISOTHERMAL_GAS)
  const double u = 3.;
#else
  const double u = 3.;
#endif
  ASSERT_EQ(v[0].size(), 7u);
  EXPECT_EQ(v[0][0], 0.);
  EXPECT_EQ(v[0][1], 2.);
  EXPECT_EQ(v[0][2], 3.);
  EXPECT_LE(rel_err(v[0][3], (g - 1) * 2. * u), 4 * flt_eps);
  EXPECT_LE(rel_err(v[0][4], std::sqrt(g * (g - 1) * u)), 4 * flt_eps);
  /* T = (g-1) mu m_p u / k_B with mu = 1 (SI internal units by default). */
  EXPECT_LE(rel_err(v[0][5], (g - 1) * 1.67262192369e-27 * u / 1.380649e-23), 4 * flt_eps);
  EXPECT_TRUE(std::isfinite(v[0][6]));
#if !defined(EOS_ISOTHERMAL_GAS)
  EXPECT_LE(rel_err(v[1][3], (g - 1) * 1000. * 1e6), 4 * flt_eps);
#endif
}

/* Each malformed line is named by number; the good ones are answered. */
TEST(Eval, MalformedLinesAreReportedAndTheRestAnswered) {
  const Outcome r = eval("0 1 1\nabc\n0 1\n0 -1 3\n0 1 nan\n0 1 -5\n0 x 1\n1.5 1 1\n0 1 1 1\n0 4 4\n");
  EXPECT_EQ(r.status, 1);
  const auto v = rows(r.out);
  ASSERT_EQ(v.size(), 2u) << r.out;
  EXPECT_EQ(v[1][1], 4.);
  for (int line = 2; line <= 9; ++line)
    EXPECT_NE(r.err.find("<stdin>:" + std::to_string(line) + ":"), std::string::npos)
        << "line " << line << " not reported in:\n" << r.err;
  EXPECT_EQ(r.err.find("<stdin>:1:"), std::string::npos);
  EXPECT_EQ(r.err.find("<stdin>:10:"), std::string::npos);
  EXPECT_NE(r.err.find("RHO '-1' must be a finite density > 0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("expected 3 fields"), std::string::npos);
}

#if !defined(EOS_PLANETARY)
TEST(Eval, OnlyMaterialZeroInNonPlanetaryBuilds) {
  const Outcome r = eval("300 8000 1e6\n0 1 1\n");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("<stdin>:1: material 300 is not available"), std::string::npos) << r.err;
  EXPECT_EQ(rows(r.out).size(), 1u);
}
#endif

TEST(Eval, EmptyInputIsFine) {
  const Outcome r = eval("");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "");
}

TEST(Eval, BadParameterFileFailsClearly) {
  std::istringstream in("0 1 1\n");
  std::ostringstream out, err;
  eoskit::cli::EvalOptions opt;
  opt.params = "/nonexistent/params.yml";
  EXPECT_EQ(eoskit::cli::run_eval(in, out, err, opt), 1);
  EXPECT_NE(err.str().find("/nonexistent/params.yml"), std::string::npos);
  EXPECT_EQ(out.str(), "");
}

TEST(Info, ShowsTheConfigurationAndAFullMatrix) {
  std::ostringstream out, err;
  eoskit::cli::InfoOptions opt;
  opt.params = params_file()->path();
  EXPECT_EQ(eoskit::cli::run_info(out, err, opt), 0) << err.str();
  const std::string s = out.str();
  EXPECT_NE(s.find(std::string("Equation of state: ") + EOSKIT_EOS_NAME), std::string::npos);
  EXPECT_NE(s.find(std::string("Adiabatic index gamma: ") + EOSKIT_GAMMA_NAME),
            std::string::npos);
  EXPECT_NE(s.find("UnitMass_in_cgs = 1000"), std::string::npos);
  EXPECT_NE(s.find("P(rho,u)"), std::string::npos);
  EXPECT_NE(s.find("rho(P,T)"), std::string::npos);
  EXPECT_EQ(s.find("FAIL"), std::string::npos) << s;
}

}  // namespace
