/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: states outside the table of their material are flagged
 * (gas_out_of_table_from_internal_energy, eos_table_flag) and counted in
 * eoskit eval's report on stderr; the functions still answer there
 * (SWIFT's extrapolation).  Every configuration: the gas builds have no
 * table (always 0).  The driver's flags and summary are tested in
 * test_sph.cc. */
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "eos.h"
#include "eos/error.hpp"
#include "eos/table_flags.hpp"
#include "equation_of_state.h"
#include "test_util.hpp"

namespace {

class OutOfTable : public eoskit::test::CleanEos {};

constexpr int low_rho = eos_table_density_low, high_rho = eos_table_density_high;
constexpr int low_u = eos_table_energy_low, high_u = eos_table_energy_high;

#if defined(EOS_PLANETARY)

struct Case {
  int id;
  float rho, u;
  int flags;
};

TEST_F(OutOfTable, EveryFamilyFlagsItsTableEdges) {
  eoskit::test::TempDir d;
  std::ofstream(d.file("sesame.txt")) << eoskit::test::ideal_gas_sesame_text(20240101);
  std::ofstream(d.file("hm80.txt")) << eoskit::test::smooth_hm80_text(20230710, -5, 5, 9, 20);
  const int ids[] = {0, 101, 202, 900};
  ASSERT_EQ(eoskit::test::init_from_yaml("EoS:\n  planetary_custom_0_table_file: " +
                                             d.file("sesame.txt") +
                                             "\n  planetary_HM80_rock_table_file: " +
                                             d.file("hm80.txt") + "\n",
                                         ids, 4),
            EOS_SUCCESS)
      << eos_last_error_message();
  /* SESAME-style: rho 1e-2 .. 1e3 kg/m^3, u = 1e4 T with T 10 .. 1e5 K;
   * HM80: ln rho -5 .. 5, ln u 9 .. 20; Tillotson granite: rho_min 1,
   * rho_max 1e5 kg/m^3; the ideal gas has no table. */
  const Case cases[] = {
      {900, 1.f, 1e6f, 0},         {900, 1e-3f, 1e6f, low_rho},  {900, 1e4f, 1e6f, high_rho},
      {900, 1.f, 1e4f, low_u},     {900, 1.f, 1e10f, high_u},    {900, 1e4f, 1e10f, high_rho | high_u},
      {900, -1.f, 1e6f, low_rho},  {900, 1.f, 0.f, low_u},       {900, NAN, 1e6f, 0},
      {202, 1.f, 1e6f, 0},         {202, 1e-3f, 1e6f, low_rho},  {202, 1e3f, 1e6f, high_rho},
      {202, 1.f, 1e3f, low_u},     {202, 1.f, 1e9f, high_u},     {202, 0.f, 0.f, low_rho | low_u},
      {101, 2700.f, 1e6f, 0},      {101, 0.5f, 1e6f, low_rho},   {101, 2e5f, 1e6f, high_rho},
      {0, 1e-30f, 1e30f, 0},       {300, 1.f, 1e6f, eos_table_not_loaded},
  };
  for (const Case &c : cases) {
    const auto id = (enum eos_planetary_material_id)c.id;
    EXPECT_EQ(gas_out_of_table_from_internal_energy(c.rho, c.u, id), c.flags)
        << "material " << c.id << " rho " << c.rho << " u " << c.u;
    /* Outside, the functions still answer (extrapolation), as SWIFT does. */
    if (c.flags && c.flags != eos_table_not_loaded && c.rho > 0.f && c.u > 0.f) {
      EXPECT_TRUE(std::isfinite(gas_pressure_from_internal_energy(c.rho, c.u, id)));
    }
  }
}

TEST_F(OutOfTable, EvalReportsTheCountsPerMaterial) {
  eoskit::test::TempDir d;
  std::ofstream(d.file("sesame.txt")) << eoskit::test::ideal_gas_sesame_text(20240101);
  eoskit::test::TempFile params("EoS:\n  planetary_custom_0_table_file: " + d.file("sesame.txt") +
                                "\n");
  std::istringstream in("900 1 1e6\n900 1e-3 1e6\n900 1e4 1e10\n0 1 1\n101 0.5 1e6\n");
  std::ostringstream out, err;
  eoskit::cli::EvalOptions opt;
  opt.params = params.path();
  EXPECT_EQ(eoskit::cli::run_eval(in, out, err, opt), 0) << err.str();
  const std::string e = err.str();
  EXPECT_NE(e.find("eoskit eval: material 900 (custom table 0): 2 of 3 states outside its table "
                   "(density below 1, above 1; u below 0, above 1)"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("eoskit eval: material 101 (Tillotson granite): 1 of 1 states outside its "
                   "table (density below 1, above 0; u below 0, above 0)"),
            std::string::npos)
      << e;
  EXPECT_EQ(e.find("material 0 (ideal gas):"), std::string::npos) << e;
  /* Every line is still answered on stdout. */
  const std::string o = out.str();
  EXPECT_EQ(std::count(o.begin(), o.end(), '\n'), 5) << o;
}

#else

TEST_F(OutOfTable, GasBuildsHaveNoTable) {
#if defined(EOS_ISOTHERMAL_GAS)
  ASSERT_EQ(eoskit::test::init_from_yaml("EoS:\n  isothermal_internal_energy: 3\n"), EOS_SUCCESS);
#else
  ASSERT_EQ(eos_init(nullptr), EOS_SUCCESS);
#endif
  for (float x : {0.f, -1.f, 1e-30f, 1.f, 1e30f, INFINITY, NAN})
    EXPECT_EQ(gas_out_of_table_from_internal_energy(x, x), 0);
  eos_clean();
  std::istringstream in("0 1 1\n0 1e-30 1e30\n");
  std::ostringstream out, err;
  eoskit::cli::EvalOptions opt;
#if defined(EOS_ISOTHERMAL_GAS)
  eoskit::test::TempFile params("EoS:\n  isothermal_internal_energy: 3\n");
  opt.params = params.path();
#endif
  EXPECT_EQ(eoskit::cli::run_eval(in, out, err, opt), 0) << err.str();
  EXPECT_EQ(err.str().find("outside its table"), std::string::npos) << err.str();
}

#endif

/* The counts and their report, independent of the build. */
TEST_F(OutOfTable, CountsMergeAndReport) {
  eoskit::OutOfTableCounts a, b;
  a.add(0, 0);
  a.add(0, low_rho | low_u);
  b.add(0, high_u);
  b.add(0, 0);
  a.merge(b);
  EXPECT_EQ(a.outside(), 2);
  EXPECT_NE(a.report("> ").find("> material 0 ("), std::string::npos) << a.report("> ");
  EXPECT_NE(a.report("").find("2 of 4 states outside its table (density below 1, above 0; u "
                              "below 1, above 1)"),
            std::string::npos)
      << a.report("");
  eoskit::OutOfTableCounts none;
  none.add(5, 0);
  EXPECT_EQ(none.report("x"), "");
  EXPECT_EQ(a.states(), 4);
}

/* What a checkpoint keeps of them: serialise() and restore() round trip. */
TEST_F(OutOfTable, CountsRoundTripThroughACheckpoint) {
  eoskit::OutOfTableCounts a, back;
  a.add(0, 0);
  a.add(300, low_rho | high_u);
  a.add(300, low_u);
  back.add(7, 0); /* replaced, not added to */
  back.restore(a.serialise());
  EXPECT_TRUE(back == a);
  EXPECT_EQ(back.report(""), a.report(""));
  EXPECT_EQ(back.states(), 3);
  std::vector<long long> bad = a.serialise();
  bad.pop_back();
  try {
    back.restore(bad);
    ADD_FAILURE() << "a list of the wrong length was accepted";
  } catch (const eoskit::Error &e) {
    EXPECT_NE(std::string(e.what()).find("expected 8 per material"), std::string::npos)
        << e.what();
  }
}

}  // namespace
