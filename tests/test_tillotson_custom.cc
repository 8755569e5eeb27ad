/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: custom Tillotson materials (MaterialIDs 190-199) from SWIFT's
 * parameter files: a good file gives the built-in granite's P, and every
 * error path names the file, line and parameter.  Internal units are cgs. */
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "equation_of_state.h"
#include "test_util.hpp"

using eoskit::test::TempFile;

namespace {

const char *units_yaml =
    "InternalUnitSystem:\n"
    "  UnitMass_in_cgs: 1\n  UnitLength_in_cgs: 1\n  UnitVelocity_in_cgs: 1\n"
    "  UnitCurrent_in_cgs: 1\n  UnitTemp_in_cgs: 1\n";

const Til_params &til(int id) { return eos_planetary_material(id)->p.Til; }

/* ------------------------------------------------------------------------ */
/* Custom Tillotson materials (190-199) from SWIFT's parameter files.       */

const char *granite_file =
    "# custom Tillotson: granite\n# line 2\n# line 3\n# line 4\n# line 5\n"
    "2680.0 0.5 1.3 1.8e10 1.8e10\n"
    "1.6e7 3.5e6 1.8e7 5.0 5.0\n"
    "0.0 0.0 0.01 790.0\n"
    "100.0 1.0e5 1.0 1.0e5\n";

int init_custom(const std::string &file_text, std::string *message, int id = 193,
                bool with_key = true) {
  TempFile f(file_text, ".txt");
  std::string yaml = std::string(units_yaml) + "EoS:\n";
  if (with_key)
    yaml += "  planetary_Til_custom_" + std::to_string(id - 190) + "_param_file: " + f.path() + "\n";
  const int ids[2] = {101, id};
  eos_set_error_handler(nullptr);
  const int st = eoskit::test::init_from_yaml(yaml, ids, 2);
  eos_set_default_error_handler();
  if (message) *message = eos_last_error_message();
  return st;
}

TEST(TillotsonCustom, GoodFileMatchesBuiltInGranite) {
  std::string msg;
  ASSERT_EQ(init_custom(granite_file, &msg), EOS_SUCCESS) << msg;
  const Til_params &g = til(101), &c = til(193);
  for (double eta = 0.2; eta < 20; eta *= 1.3)
    for (double u = 0; u < 1e12; u = u * 3 + 1e4) {
      const float r = (float)(eta * g.rho_0), e = (float)u;
      EXPECT_EQ(Til_pressure_from_internal_energy(r, e, &c),
                Til_pressure_from_internal_energy(r, e, &g));
      EXPECT_EQ(Til_soundspeed_from_internal_energy(r, e, &c),
                Til_soundspeed_from_internal_energy(r, e, &g));
      EXPECT_EQ(Til_entropy_from_internal_energy(r, e, &c),
                Til_entropy_from_internal_energy(r, e, &g));
      EXPECT_EQ(Til_temperature_from_internal_energy(r, e, &c),
                Til_temperature_from_internal_energy(r, e, &g));
      EXPECT_EQ(gas_pressure_from_internal_energy(r, e, eos_planetary_id_Til_custom_3),
                gas_pressure_from_internal_energy(r, e, eos_planetary_id_Til_granite));
    }
  eos_clean();
}

struct BadCase {
  const char *what;
  std::string text;
  int status;
  std::vector<std::string> must_contain;
};

std::string with_line(int line, const std::string &new_line) {
  std::vector<std::string> lines;
  std::string cur;
  for (char ch : std::string(granite_file)) {
    if (ch == '\n') {
      lines.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  lines[line - 1] = new_line;
  std::string out;
  for (auto &l : lines) out += l + "\n";
  return out;
}

TEST(TillotsonCustom, EveryErrorPath) {
  const std::vector<BadCase> cases = {
      {"short header", "# a\n# b\n# c\n", EOS_EPARSE, {":3:", "header"}},
      {"missing parameters", with_line(9, ""), EOS_EPARSE, {"rho_cold_min", "missing", "14 of"}},
      {"missing last parameter", with_line(9, "100.0 1.0e5 1.0"), EOS_EPARSE, {"rho_max", "missing"}},
      {"not a number", with_line(7, "1.6e7 3.5e6 abc 5.0 5.0"), EOS_EPARSE,
       {":7:", "u_cv", "'abc'", "not a number"}},
      {"trailing junk in a number", with_line(6, "2680.0x 0.5 1.3 1.8e10 1.8e10"), EOS_EPARSE,
       {":6:", "rho_0", "not a number"}},
      {"extra value", with_line(9, "100.0 1.0e5 1.0 1.0e5 7"), EOS_EPARSE,
       {":9:", "unexpected value '7'"}},
      {"nan", with_line(6, "nan 0.5 1.3 1.8e10 1.8e10"), EOS_EINVAL, {":6:", "rho_0", "finite"}},
      {"inf", with_line(6, "2680.0 0.5 1.3 inf 1.8e10"), EOS_EINVAL, {":6:", "parameter A", "finite"}},
      {"beyond float", with_line(6, "2680.0 0.5 1.3 1e39 1.8e10"), EOS_EINVAL, {"parameter A", "float"}},
      {"negative rho_0", with_line(6, "-2680.0 0.5 1.3 1.8e10 1.8e10"), EOS_EINVAL,
       {":6:", "rho_0", "> 0"}},
      {"negative a", with_line(6, "2680.0 -0.5 1.3 1.8e10 1.8e10"), EOS_EINVAL, {"parameter a ", ">= 0"}},
      {"negative b", with_line(6, "2680.0 0.5 -1.3 1.8e10 1.8e10"), EOS_EINVAL, {"parameter b ", ">= 0"}},
      {"zero A", with_line(6, "2680.0 0.5 1.3 0 1.8e10"), EOS_EINVAL, {"parameter A ", "> 0"}},
      {"negative B", with_line(6, "2680.0 0.5 1.3 1.8e10 -1"), EOS_EINVAL, {"parameter B ", ">= 0"}},
      {"zero u_0", with_line(7, "0 3.5e6 1.8e7 5.0 5.0"), EOS_EINVAL, {":7:", "u_0", "> 0"}},
      {"negative u_iv", with_line(7, "1.6e7 -3.5e6 1.8e7 5.0 5.0"), EOS_EINVAL, {"u_iv", ">= 0"}},
      {"u_cv <= u_iv", with_line(7, "1.6e7 3.5e6 3.5e6 5.0 5.0"), EOS_EINVAL, {"u_cv", "u_cv > u_iv"}},
      {"negative alpha", with_line(7, "1.6e7 3.5e6 1.8e7 -5.0 5.0"), EOS_EINVAL, {"alpha", ">= 0"}},
      {"negative beta", with_line(7, "1.6e7 3.5e6 1.8e7 5.0 -5.0"), EOS_EINVAL, {"beta", ">= 0"}},
      {"eta_min > 1", with_line(8, "1.5 0.0 0.01 790.0"), EOS_EINVAL, {":8:", "eta_min", "<= 1"}},
      {"eta_zero > eta_min", with_line(8, "0.8 0.9 0.01 790.0"), EOS_EINVAL,
       {"eta_zero", "eta_zero <= eta_min"}},
      {"negative P_min", with_line(8, "0.0 0.0 -0.01 790.0"), EOS_EINVAL, {"P_min", ">= 0"}},
      {"zero C_V", with_line(8, "0.0 0.0 0.01 0"), EOS_EINVAL, {"C_V", "> 0"}},
      {"zero rho_cold_min", with_line(9, "0 1.0e5 1.0 1.0e5"), EOS_EINVAL, {":9:", "rho_cold_min"}},
      {"rho_cold_max <= rho_cold_min", with_line(9, "100.0 50.0 1.0 1.0e5"), EOS_EINVAL,
       {"rho_cold_max"}},
      {"zero rho_min", with_line(9, "100.0 1.0e5 0 1.0e5"), EOS_EINVAL, {"rho_min", "> 0"}},
      {"rho_max <= rho_min", with_line(9, "100.0 1.0e5 1.0 0.5"), EOS_EINVAL, {"rho_max"}},
      {"rho_0 below rho_min", with_line(9, "100.0 1.0e5 3000 1.0e5"), EOS_EINVAL,
       {"rho_min", "rho_min < rho_0"}},
      {"rho_0 above rho_max", with_line(9, "100.0 1.0e5 1.0 2000"), EOS_EINVAL,
       {"rho_max", "rho_0 < rho_max"}},
  };
  for (const BadCase &c : cases) {
    std::string msg;
    EXPECT_EQ(init_custom(c.text, &msg), c.status) << c.what << ": " << msg;
    EXPECT_NE(msg.find("/tmp/eoskit-test-"), std::string::npos) << c.what << ": " << msg;
    for (const auto &w : c.must_contain)
      EXPECT_NE(msg.find(w), std::string::npos) << c.what << ": '" << w << "' not in: " << msg;
    EXPECT_FALSE(eos_is_initialised()) << c.what;
  }
  /* A comment after the numbers is allowed. */
  std::string msg;
  EXPECT_EQ(init_custom(std::string(granite_file) + "# the end\n", &msg), EOS_SUCCESS) << msg;
  eos_clean();
  /* No key; a key naming a missing file. */
  EXPECT_NE(init_custom(granite_file, &msg, 190, false), EOS_SUCCESS);
  EXPECT_NE(msg.find("planetary_Til_custom_0_param_file"), std::string::npos) << msg;
  {
    const std::string yaml = std::string(units_yaml) +
                             "EoS:\n  planetary_Til_custom_9_param_file: /nonexistent/til.txt\n";
    const int ids[1] = {199};
    eos_set_error_handler(nullptr);
    EXPECT_EQ(eoskit::test::init_from_yaml(yaml, ids, 1), EOS_EFILE);
    eos_set_default_error_handler();
    msg = eos_last_error_message();
    EXPECT_NE(msg.find("/nonexistent/til.txt"), std::string::npos) << msg;
    EXPECT_NE(msg.find("planetary_Til_custom_9_param_file"), std::string::npos) << msg;
  }
}

}  // namespace
