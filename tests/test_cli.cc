/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: the eval and info subcommands, on strings. */
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <streambuf>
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

/* "0\0garbage 1 1" used to be answered as "0 1 1": every byte of a token
 * must belong to the number. */
TEST(Eval, NulAndOtherBytesMakeALineMalformed) {
  const Outcome r = eval(std::string("0\0garbage 1 1\n0 1\0 1\n0 1 1\x01\n0 2 3\n", 33));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("<stdin>:1: MAT_ID '0\\x00garbage' is not an integer"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("<stdin>:2: RHO '1\\x00' is not a number"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("<stdin>:3: U '1\\x01' is not a number"), std::string::npos) << r.err;
  EXPECT_EQ(rows(r.out).size(), 1u) << r.out;
}

/* The kernels work in single precision: a value they would see as inf, 0 or
 * a denormal is refused with its line (1e308 used to be echoed while FLT_MAX
 * was computed, 1e-320 silently flushed to 0). */
TEST(Eval, ValuesOutsideTheFloatRangeAreRefused) {
  const Outcome r = eval("0 1e308 1\n0 1e-320 1\n0 1 1e-320\n0 1 1e39\n0 1e-40 1\n0 1 0\n"
                         "0 3.4e38 1\n0 1e999 1\n");
  EXPECT_EQ(r.status, 1);
  for (int line = 1; line <= 5; ++line)
    EXPECT_NE(r.err.find("<stdin>:" + std::to_string(line) + ":"), std::string::npos)
        << line << "\n" << r.err;
  EXPECT_NE(r.err.find("<stdin>:1: RHO '1e308' is outside the single-precision range of the "
                       "kernels (1.17549435e-38 to 3.40282347e+38 in internal units)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("<stdin>:8: RHO '1e999' is outside the single-precision range"),
            std::string::npos)
      << r.err;
  const auto v = rows(r.out);
  ASSERT_EQ(v.size(), 2u) << r.out;
  EXPECT_EQ(v[0][2], 0.);
  EXPECT_EQ(v[1][1], 3.4e38); /* the echo is the value used */
}

/* A 1 MB token or binary bytes are quoted to about 60 characters. */
TEST(Eval, LongAndBinaryTokensAreQuotedShort) {
  std::string big(1000000, 'x');
  big[3] = '\xff';
  const Outcome r = eval("0 " + big + " 1\n");
  EXPECT_EQ(r.status, 1);
  EXPECT_LT(r.err.size(), 400u) << r.err.substr(0, 400);
  EXPECT_NE(r.err.find("RHO 'xxx\\xffxxxx"), std::string::npos) << r.err.substr(0, 400);
  EXPECT_NE(r.err.find("'... (1000000 bytes) is not a number"), std::string::npos)
      << r.err.substr(0, 400);
}

namespace {
/* Input that arrives one line at a time (nothing more is waiting until the
 * line is consumed), and output that records how many lines had been given
 * out at each flush. */
class LineFeeder : public std::streambuf {
 public:
  explicit LineFeeder(std::vector<std::string> lines) : lines_(std::move(lines)) {}
  size_t given = 0;

 protected:
  int_type underflow() override {
    if (given == lines_.size()) return traits_type::eof();
    cur_ = lines_[given++] + "\n";
    setg(&cur_[0], &cur_[0], &cur_[0] + cur_.size());
    return traits_type::to_int_type(cur_[0]);
  }
  std::streamsize showmanyc() override { return 0; }

 private:
  std::vector<std::string> lines_;
  std::string cur_;
};
class FlushLog : public std::stringbuf {
 public:
  explicit FlushLog(const LineFeeder &in) : in_(in) {}
  std::vector<size_t> at; /* lines given out at each flush with output */
 protected:
  int sync() override {
    if (str().size() > seen_) at.push_back(in_.given);
    seen_ = str().size();
    return 0;
  }
 private:
  const LineFeeder &in_;
  size_t seen_ = 0;
};
/* Output that cannot be written (a full disk). */
class FullDisk : public std::streambuf {
 protected:
  int_type overflow(int_type) override { return traits_type::eof(); }
  std::streamsize xsputn(const char *, std::streamsize) override { return 0; }
};
}  // namespace

/* eval used to read everything first: now each line is answered before the
 * next one is read when nothing more is waiting (a program that writes a line
 * and waits for the answer gets it). */
TEST(Eval, AnswersFollowTheInputLineByLine) {
  LineFeeder feed({"0 1 1", "# a comment", "0 2 3", "0 4 5"});
  FlushLog log(feed);
  std::istream in(&feed);
  std::ostream out(&log);
  std::ostringstream err;
  eoskit::cli::EvalOptions opt;
  opt.params = params_file()->path();
  EXPECT_EQ(eoskit::cli::run_eval(in, out, err, opt), 0) << err.str();
  EXPECT_EQ(log.at, (std::vector<size_t>{1, 3, 4})) << log.str();
  EXPECT_EQ(rows(log.str()).size(), 3u);
}

/* The answers are laid out by a printf-free formatter: each field is the
 * text printf("%.9g") gives, also where rounding moves the exponent across
 * %g's switch between fixed and scientific notation. */
TEST(Eval, FieldsAreFormattedAsPrintfG9) {
  const double values[] = {1.,         2.,          0.1,         1e-4,        9.9999999996e-5,
                           1.2345678912e-5, 123456789., 999999999.5, 1e9,   12345.6789012,
                           3.14159265358979, 1e30,    1.5e-30,     0.000123,    100.,
                           1.00000000049, 5e-38,     3e38,        7.77e-10,    4.2e17};
  std::string in;
  for (double v : values) {
    char b[64];
    std::snprintf(b, sizeof b, "0 %.17g 1\n", v);
    in += b;
  }
  const Outcome r = eval(in);
  EXPECT_EQ(r.status, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  for (double v : values) {
    ASSERT_TRUE(std::getline(lines, line)) << v;
    std::istringstream f(line);
    std::string id, rho;
    f >> id >> rho;
    char want[64];
    std::snprintf(want, sizeof want, "%.9g", v);
    EXPECT_EQ(rho, want) << line;
    for (std::string field; f >> field;) {
      std::snprintf(want, sizeof want, "%.9g", std::strtod(field.c_str(), nullptr));
      EXPECT_EQ(field, want) << line;
    }
  }
}

TEST(Eval, AnswersThatCannotBeWrittenAreAnError) {
  FullDisk full;
  std::ostream out(&full);
  std::istringstream in("0 1 1\n0 2 2\n");
  std::ostringstream err;
  eoskit::cli::EvalOptions opt;
  opt.params = params_file()->path();
  EXPECT_EQ(eoskit::cli::run_eval(in, out, err, opt), 1);
  EXPECT_NE(err.str().find("eoskit eval: cannot write the answers to standard output"),
            std::string::npos)
      << err.str();
}

#if defined(EOS_PLANETARY)
/* One material that cannot be loaded (no tables) used to silence every
 * line; now the others are answered, it is reported once with the reason,
 * and the exit status says that lines were left unanswered. */
TEST(Eval, AMaterialThatCannotLoadDoesNotSilenceTheRest) {
  const Outcome r = eval("0 1 1\n300 8000 1e6\n0 2 3\n300 9000 1e6\n");
  EXPECT_EQ(r.status, 1);
  const auto v = rows(r.out);
  ASSERT_EQ(v.size(), 2u) << r.out;
  EXPECT_EQ(v[1][1], 2.);
  const std::string once = "material 300 (SESAME iron 2140) could not be loaded";
  const size_t at = r.err.find(once);
  ASSERT_NE(at, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(once, at + 1), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("needs its table"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2 lines of material 300 not answered"), std::string::npos) << r.err;
}

/* The C side: allow_partial loads what it can and says why the rest failed;
 * without it (the default) the first failure fails eos_init. */
TEST(Eval, PartialInitialisationReportsEachFailure) {
  const int ids[2] = {0, 300};
  eos_init_options o{};
  o.material_ids = ids;
  o.num_material_ids = 2;
  eos_error_handler_t *old = eos_set_error_handler(nullptr);
  EXPECT_EQ(eos_init_with_options(&o), EOS_EFILE);
  EXPECT_EQ(eos_is_initialised(), 0);
  o.allow_partial = 1;
  ASSERT_EQ(eos_init_with_options(&o), EOS_SUCCESS) << eos_last_error_message();
  eos_set_error_handler(old);
  EXPECT_EQ(eos_material_error(0), nullptr);
  EXPECT_EQ(eos_material_error(101), nullptr); /* not requested */
  ASSERT_NE(eos_material_error(300), nullptr);
  EXPECT_NE(std::string(eos_material_error(300)).find("needs its table"), std::string::npos);
  EXPECT_TRUE(std::isfinite(gas_pressure_from_internal_energy(1.f, 1.f, eos_planetary_id_idg_def)));
  EXPECT_TRUE(std::isnan(gas_pressure_from_internal_energy(8000.f, 1e6f, eos_planetary_id_SESAME_iron)));
  eos_clean();
  EXPECT_EQ(eos_material_error(300), nullptr);
}

/* Two densities of a table that are equal once in float: the message names
 * the file, the line and both values (it used to give indices only). */
TEST(Eval, TableDensitiesEqualInFloatNameTheirLines) {
  const std::vector<double> rho = {0., 1., 1.00000001, 2., 4.}, T = {0., 100., 1000., 1e4};
  std::string text = eoskit::test::sesame_table_text(
      "float-equal densities", 20220714, rho, T, [&](size_t i, size_t j) {
        const double u = 1e5 * (1. + (double)i) * (1. + (double)j);
        return std::array<double, 4>{u, 1e3 * (1. + (double)i + (double)j), 1e3, 1e3 * (1. + (double)j)};
      });
  /* One density per line: lines 15 to 19. */
  const size_t at = [&] {
    size_t p = 0;
    for (int k = 0; k < 14; ++k) p = text.find('\n', p) + 1;
    return p;
  }();
  const size_t end = text.find('\n', at);
  std::string axis = text.substr(at, end - at);
  for (char &ch : axis)
    if (ch == ' ') ch = '\n';
  text = text.substr(0, at) + axis + text.substr(end);
  eoskit::test::TempDir dir;
  std::ofstream(dir.file("custom.txt")) << text;
  eoskit::test::TempFile params("EoS:\n  planetary_custom_0_table_file: " + dir.file("custom.txt") + "\n");
  std::istringstream in("900 1.5 1e6\n");
  std::ostringstream out, err;
  eoskit::cli::EvalOptions opt;
  opt.params = params.path();
  EXPECT_EQ(eoskit::cli::run_eval(in, out, err, opt), 1);
  EXPECT_NE(err.str().find(dir.file("custom.txt") + ":17: densities 1 and 2 (1 and 1.00000001 "
                           "kg/m^3, lines 16 and 17) are equal in single precision"),
            std::string::npos)
      << err.str();
}
#endif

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
