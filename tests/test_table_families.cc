/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: the HM80 and SESAME-style table families of the planetary
 * EoS (hm80.h, sesame.h, sesame_build.cpp, hm80_build.cpp).
 *
 *  - synthetic ideal-gas tables in both formats, where every answer is
 *    known, for the HM80 IDs, AQUA, ANEOS and the custom IDs;
 *  - P(rho, u) against an independent double-precision transcription of
 *    SWIFT's method on the real mirrored tables;
 *  - every function finite on a sweep including extremes; round trips;
 *  - errors (version mismatch, missing table) naming key and path;
 *  - the ten mirrored tables load and give sane values.
 * Real-table tests are skipped (with EOSKIT_REQUIRE_TABLES=1: failed) only
 * when their tables are not in the table folder (tests/tables.sh). */
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "eos.h"
#include "equation_of_state.h"
#include "tables/table_reader.hpp"
#include "test_util.hpp"
#include "swift_reference.hpp" /* SwiftSesame, SwiftHm80 */

using eoskit::test::rel_err;
using eoskit::test::TempFile;

namespace {

/* ---------------------------------------------------------------- setup -- */

using eoskit::test::table_dir;
using eoskit::test::TempDir;

/* Initialises the planetary EoS with `ids`, a YAML text and a table folder. */
int init(const std::string &yaml, std::vector<int> ids, const std::string &dir = "",
         int verbose = 0) {
  TempFile f(yaml);
  eos_init_options o{};
  o.parameter_file = f.c_str();
  o.table_directory = dir.empty() ? nullptr : dir.c_str();
  o.material_ids = ids.data();
  o.num_material_ids = ids.size();
  o.verbose = verbose;
  return eos_init_with_options(&o);
}

class Families : public eoskit::test::CleanEos {};

/* -------------------------------------------------- synthetic tables ---- */

/* Ideal gas: u = cv T, P = (g-1) rho u, c = sqrt(g (g-1) u),
 * s = cv ln T - (g-1) cv ln rho (SI). */
constexpr double kGamma = 5. / 3., kCv = 1.0e4;
double ig_P(double rho, double u) { return (kGamma - 1) * rho * u; }
double ig_c(double u) { return std::sqrt(kGamma * (kGamma - 1) * u); }
double ig_s(double rho, double T) { return kCv * std::log(T) - (kGamma - 1) * kCv * std::log(rho); }

struct SesameGrid {
  std::vector<double> rho, T;
};

SesameGrid sesame_grid(bool placeholder, int nr = 40, int nT = 36) {
  SesameGrid g;
  if (placeholder) {
    g.rho.push_back(0);
    g.T.push_back(0);
  }
  for (int i = 0; i < nr; ++i) g.rho.push_back(std::pow(10., -3 + 7. * i / (nr - 1)));
  for (int j = 0; j < nT; ++j) g.T.push_back(std::pow(10., 1 + 4. * j / (nT - 1)));
  return g;
}

/* A SESAME-style file; `edit` may change (i_rho, i_T, u, P, c, s). */
template <class Edit>
std::string sesame_text(long version, const SesameGrid &g, Edit edit) {
  std::ostringstream o;
  o.precision(9);
  o << std::scientific;
  for (int k = 0; k < 12; ++k) o << "# synthetic ideal-gas SESAME-style table, line " << k << "\n";
  o << version << "\n" << g.rho.size() << " " << g.T.size() << "\n";
  for (double r : g.rho) o << r << " ";
  o << "\n";
  for (double T : g.T) o << T << " ";
  o << "\n";
  for (size_t j = 0; j < g.T.size(); ++j)
    for (size_t i = 0; i < g.rho.size(); ++i) {
      const double rho = g.rho[i], T = g.T[j];
      double u = 0, P = 0, c = 0, s = 0;
      if (rho > 0 && T > 0) {
        u = kCv * T;
        P = ig_P(rho, u);
        c = ig_c(u);
        s = ig_s(rho, T);
      }
      edit((int)i, (int)j, u, P, c, s);
      o << u << " " << P << " " << c << " " << s << "\n";
    }
  return o.str();
}

std::string sesame_text(long version, const SesameGrid &g) {
  return sesame_text(version, g, [](int, int, double &, double &, double &, double &) {});
}

constexpr double kHmRhoLo = -6.9, kHmRhoHi = 9.2, kHmULo = 9.2, kHmUHi = 20.7;
constexpr int kHmN = 60;

std::string hm80_text(long version) {
  return eoskit::test::hm80_table_text(
      "synthetic ideal-gas HM80 table", version, kHmRhoLo, kHmRhoHi, kHmN, kHmULo, kHmUHi, kHmN,
      [](double rho, double u) { return std::array<double, 2>{ig_P(rho, u), u / kCv}; });
}

void write_file(const std::string &path, const std::string &text) { std::ofstream(path) << text; }

/* ------------------------------------------------------- the functions -- */

using Fn2 = float (*)(float, float, enum eos_planetary_material_id);
struct Named {
  const char *name;
  Fn2 fn;
  bool soundspeed;
};
const Named kFunctions[] = {
    {"internal_energy_from_entropy", gas_internal_energy_from_entropy, false},
    {"pressure_from_entropy", gas_pressure_from_entropy, false},
    {"entropy_from_pressure", gas_entropy_from_pressure, false},
    {"soundspeed_from_entropy", gas_soundspeed_from_entropy, true},
    {"entropy_from_internal_energy", gas_entropy_from_internal_energy, false},
    {"pressure_from_internal_energy", gas_pressure_from_internal_energy, false},
    {"internal_energy_from_pressure", gas_internal_energy_from_pressure, false},
    {"soundspeed_from_internal_energy", gas_soundspeed_from_internal_energy, true},
    {"soundspeed_from_pressure", gas_soundspeed_from_pressure, true},
    {"temperature_from_internal_energy", gas_temperature_from_internal_energy, false},
    {"pressure_from_density_and_temperature", gas_pressure_from_density_and_temperature, false},
    {"density_from_pressure_and_temperature", gas_density_from_pressure_and_temperature, false},
};

/* Every function finite (c_s > 0) on a sweep of inputs including extremes;
 * NaN where an input is NaN. */
void expect_finite_sweep(enum eos_planetary_material_id id) {
  const float vals[] = {0.f,   -1.f,   1e-45f, FLT_MIN, 1e-30f, 1e-10f, 1e-3f,  0.5f,
                        1.f,   10.f,   1e3f,   1e5f,    1e7f,   1e10f,  1e15f,  1e20f,
                        1e30f, FLT_MAX, INFINITY, -INFINITY, NAN};
  long bad = 0;
  for (const auto &f : kFunctions)
    for (float a : vals)
      for (float b : vals) {
        const float r = f.fn(a, b, id);
        if (std::isnan(a) || std::isnan(b) ? !std::isnan(r)
                                           : !std::isfinite(r) || (f.soundspeed && !(r > 0))) {
          if (bad++ < 10)
            ADD_FAILURE() << "material " << id << ": " << f.name << "(" << a << ", " << b
                          << ") = " << r;
        }
      }
  for (float a : vals)
    for (float b : vals) {
      const float r = gas_density_from_pressure_and_internal_energy(a, b, 1e3f, 7.f, id);
      if ((std::isnan(a) || std::isnan(b) ? !std::isnan(r) : !std::isfinite(r)) && bad++ < 10)
        ADD_FAILURE() << "material " << id << ": density_from_pressure_and_internal_energy(" << a
                      << ", " << b << ") = " << r;
    }
  EXPECT_EQ(bad, 0);
}

/* ------------------------------------------------- synthetic: SESAME ---- */

struct Worst {
  double v = 0;
  void add(double e) { v = std::max(v, e); }
};

void check_ideal_gas_sesame(enum eos_planetary_material_id id, const SesameGrid &g,
                            bool placeholder) {
  std::mt19937 rng(1234 + id);
  const size_t o = placeholder ? 1 : 0;
  std::uniform_real_distribution<double> ur(std::log(g.rho[o]) + 0.01,
                                            std::log(g.rho.back()) - 0.01);
  std::uniform_real_distribution<double> uT(std::log(g.T[o + 1]) + 0.01,
                                            std::log(g.T.back()) - 0.01);
  Worst P, T, c, s, PT, rt_s, rt_P, rt_rhoT, rt_rhoPu, sP, cP, cs;
  for (int k = 0; k < 3000; ++k) {
    const float rho = (float)std::exp(ur(rng)), Tk = (float)std::exp(uT(rng));
    const float u = (float)(kCv * Tk);
    P.add(rel_err(gas_pressure_from_internal_energy(rho, u, id), ig_P(rho, u)));
    T.add(rel_err(gas_temperature_from_internal_energy(rho, u, id), u / kCv));
    c.add(rel_err(gas_soundspeed_from_internal_energy(rho, u, id), ig_c(u)));
    const double s_exact = ig_s(rho, u / kCv);
    const float s_got = gas_entropy_from_internal_energy(rho, u, id);
    s.add(std::fabs(s_got - s_exact) / (std::fabs(s_exact) + kCv));
    PT.add(rel_err(gas_pressure_from_density_and_temperature(rho, Tk, id), ig_P(rho, kCv * Tk)));
    rt_s.add(rel_err(gas_internal_energy_from_entropy(rho, s_got, id), u));
    const float Pu = gas_pressure_from_internal_energy(rho, u, id);
    rt_P.add(rel_err(gas_internal_energy_from_pressure(rho, Pu, id), u));
    const float PTv = gas_pressure_from_density_and_temperature(rho, Tk, id);
    rt_rhoT.add(rel_err(gas_density_from_pressure_and_temperature(PTv, Tk, id), rho));
    rt_rhoPu.add(rel_err(gas_density_from_pressure_and_internal_energy(Pu, u, rho * 1.7f, -1.f, id),
                         rho));
    sP.add(std::fabs(gas_entropy_from_pressure(rho, Pu, id) - s_got) / (std::fabs(s_got) + kCv));
    cP.add(rel_err(gas_soundspeed_from_pressure(rho, Pu, id), ig_c(u)));
    cs.add(rel_err(gas_soundspeed_from_entropy(rho, s_got, id), ig_c(u)));
    EXPECT_NEAR(gas_pressure_from_entropy(rho, s_got, id), Pu, 1e-4 * Pu);
  }
  const double tol = 2e-5;
  EXPECT_LT(P.v, tol);
  EXPECT_LT(T.v, tol);
  EXPECT_LT(c.v, tol);
  EXPECT_LT(s.v, 1e-6);
  EXPECT_LT(PT.v, tol);
  EXPECT_LT(rt_s.v, 1e-5);
  EXPECT_LT(rt_P.v, 1e-5);
  EXPECT_LT(rt_rhoT.v, 1e-5);
  EXPECT_LT(rt_rhoPu.v, 1e-5);
  EXPECT_LT(sP.v, 1e-5);
  EXPECT_LT(cP.v, tol);
  EXPECT_LT(cs.v, tol);
  std::printf(
      "[ figures ] SESAME synthetic %d: max rel err P %.2e T %.2e c %.2e s %.2e P(rho,T) %.2e; "
      "round trips u(s) %.2e u(P) %.2e rho(P,T) %.2e rho(P,u) %.2e\n",
      (int)id, P.v, T.v, c.v, s.v, PT.v, rt_s.v, rt_P.v, rt_rhoT.v, rt_rhoPu.v);
}

TEST_F(Families, SyntheticSesameIdealGasForAquaAneosAndCustom) {
  TempDir d;
  const SesameGrid plain = sesame_grid(false), ph = sesame_grid(true);
  write_file(d.file("AQUA_H20.txt"), sesame_text(20220714, plain));
  write_file(d.file("ANEOS_forsterite_S19.txt"), sesame_text(20220714, ph));
  write_file(d.file("ANEOS_iron_S20.txt"), sesame_text(20220714, ph));
  write_file(d.file("ANEOS_Fe85Si15_S20.txt"), sesame_text(20220714, ph));
  write_file(d.file("my_custom.txt"), sesame_text(20200101, ph));
  write_file(d.file("my_custom9.txt"), sesame_text(19991231, plain));
  const std::string yaml = "EoS:\n  planetary_custom_0_table_file: " + d.file("my_custom.txt") +
                           "\n  planetary_custom_9_table_file: " + d.file("my_custom9.txt") +
                           "\n";
  ASSERT_EQ(init(yaml, {304, 400, 401, 402, 900, 909}, d.path()), EOS_SUCCESS)
      << eos_last_error_message();
  check_ideal_gas_sesame(eos_planetary_id_AQUA, plain, false);
  check_ideal_gas_sesame(eos_planetary_id_ANEOS_forsterite, ph, true);
  check_ideal_gas_sesame(eos_planetary_id_ANEOS_iron, ph, true);
  check_ideal_gas_sesame(eos_planetary_id_ANEOS_Fe85Si15, ph, true);
  check_ideal_gas_sesame(eos_planetary_id_custom_0, ph, true);
  check_ideal_gas_sesame(eos_planetary_id_custom_9, plain, false);
  for (auto id : {eos_planetary_id_AQUA, eos_planetary_id_ANEOS_iron, eos_planetary_id_custom_0})
    expect_finite_sweep(id);
  /* A material that was not requested stays unloaded. */
  EXPECT_TRUE(std::isnan(gas_pressure_from_internal_energy(1.f, 1e6f, eos_planetary_id_custom_1)));
}

TEST_F(Families, SyntheticSesameDefectsAreRepairedAndNeverNaN) {
  TempDir d;
  const SesameGrid g = sesame_grid(true, 30, 30);
  /* inf u, an implausible P spike, an isolated drop, tension, u falling with
   * T, c <= 0 markers and an all-zero entropy column (all at once). */
  const std::string text = sesame_text(20240101, g, [](int i, int j, double &u, double &P, double &c,
                                                double &s) {
    s = 0;
    if (i == 10 && j == 12) u = INFINITY;
    if (i == 11 && j == 13) P = 3.7e98;
    if (i == 12 && j == 14) P *= 1e-9;
    if (i >= 3 && i <= 5 && j >= 1 && j <= 3) P = -1e5;
    if (i == 20 && j == 5) u *= 3;
    if (i == 7 && j == 9) c = -1e-7;
  });
  write_file(d.file("t.txt"), text);
  ASSERT_EQ(init("EoS:\n  planetary_custom_3_table_file: " + d.file("t.txt") + "\n", {903}, "", 1),
            EOS_SUCCESS)
      << eos_last_error_message();
  const auto id = eos_planetary_id_custom_3;
  expect_finite_sweep(id);
  /* Repaired entries give the ideal-gas value of their neighbours. */
  const float rho = (float)g.rho[11], u = (float)(kCv * g.T[13]);
  EXPECT_LT(rel_err(gas_pressure_from_internal_energy(rho, u, id), ig_P(rho, u)), 0.05);
  /* The derived entropy rises with T at fixed rho and inverts. */
  float prev = -FLT_MAX;
  for (int j = 2; j < 30; ++j) {
    const float uj = (float)(kCv * g.T[j]);
    const float s = gas_entropy_from_internal_energy(100.f, uj, id);
    EXPECT_GT(s, prev);
    prev = s;
    EXPECT_LT(rel_err(gas_internal_energy_from_entropy(100.f, s, id), uj), 1e-5);
  }
  /* ds = du/T: the difference over a T decade is ~ cv ln 10. */
  const float s1 = gas_entropy_from_internal_energy(100.f, (float)(kCv * 1e3), id);
  const float s2 = gas_entropy_from_internal_energy(100.f, (float)(kCv * 1e4), id);
  EXPECT_NEAR(s2 - s1, kCv * std::log(10.), 0.01 * kCv * std::log(10.));
}

/* --------------------------------------------------- synthetic: HM80 ---- */

TEST_F(Families, SyntheticHm80IdealGas) {
  TempDir d;
  for (const char *f : {"HM80_HHe.txt", "HM80_ice.txt", "HM80_rock.txt"})
    write_file(d.file(f), hm80_text(20230710));
  ASSERT_EQ(init("EoS: {}\n", {200, 201, 202}, d.path()), EOS_SUCCESS) << eos_last_error_message();
  for (auto id : {eos_planetary_id_HM80_HHe, eos_planetary_id_HM80_ice, eos_planetary_id_HM80_rock}) {
    std::mt19937 rng(99 + id);
    std::uniform_real_distribution<double> ur(kHmRhoLo + 0.01, kHmRhoHi - 0.01);
    std::uniform_real_distribution<double> uu(kHmULo + 0.01, kHmUHi - 0.01);
    Worst P, T, c, s, rt_s, rt_P, rt_rhoT, rt_rhoPu, PT;
    for (int k = 0; k < 3000; ++k) {
      const float rho = (float)std::exp(ur(rng)), u = (float)std::exp(uu(rng));
      P.add(rel_err(gas_pressure_from_internal_energy(rho, u, id), ig_P(rho, u)));
      T.add(rel_err(gas_temperature_from_internal_energy(rho, u, id), u / kCv));
      c.add(rel_err(gas_soundspeed_from_internal_energy(rho, u, id), ig_c(u)));
      /* s = 0 at (rho_min, u_min). */
      const double s_exact =
          kCv * (std::log(u) - kHmULo - (kGamma - 1) * (std::log(rho) - kHmRhoLo));
      const float s_got = gas_entropy_from_internal_energy(rho, u, id);
      s.add(std::fabs(s_got - s_exact) / (std::fabs(s_exact) + kCv));
      rt_s.add(rel_err(gas_internal_energy_from_entropy(rho, s_got, id), u));
      const float Pu = gas_pressure_from_internal_energy(rho, u, id);
      rt_P.add(rel_err(gas_internal_energy_from_pressure(rho, Pu, id), u));
      const float Tk = u / (float)kCv;
      const float PTv = gas_pressure_from_density_and_temperature(rho, Tk, id);
      PT.add(rel_err(PTv, ig_P(rho, u)));
      if (rho < 0.9f * std::exp(kHmRhoHi))
        rt_rhoT.add(rel_err(gas_density_from_pressure_and_temperature(PTv, Tk, id), rho));
      rt_rhoPu.add(
          rel_err(gas_density_from_pressure_and_internal_energy(Pu, u, rho / 1.5f, -1.f, id), rho));
      EXPECT_NEAR(gas_pressure_from_entropy(rho, s_got, id), Pu, 1e-4 * Pu);
      EXPECT_LT(rel_err(gas_soundspeed_from_pressure(rho, Pu, id), ig_c(u)), 1e-4);
      EXPECT_LT(rel_err(gas_soundspeed_from_entropy(rho, s_got, id), ig_c(u)), 1e-4);
      EXPECT_NEAR(gas_entropy_from_pressure(rho, Pu, id), s_got, 1e-5 * (std::fabs(s_got) + kCv));
    }
    EXPECT_LT(P.v, 2e-5);
    EXPECT_LT(T.v, 2e-5);
    EXPECT_LT(c.v, 2e-5);
    EXPECT_LT(s.v, 1e-5);
    EXPECT_LT(rt_s.v, 1e-5);
    EXPECT_LT(rt_P.v, 1e-5);
    EXPECT_LT(PT.v, 1e-4);
    EXPECT_LT(rt_rhoT.v, 1e-4);
    EXPECT_LT(rt_rhoPu.v, 1e-5);
    std::printf(
        "[ figures ] HM80 synthetic %d: max rel err P %.2e T %.2e c %.2e s %.2e; round trips "
        "u(s) %.2e u(P) %.2e rho(P,T) %.2e rho(P,u) %.2e\n",
        (int)id, P.v, T.v, c.v, s.v, rt_s.v, rt_P.v, rt_rhoT.v, rt_rhoPu.v);
    expect_finite_sweep(id);
  }
}

/* ------------------------------------------------------------- errors -- */

TEST_F(Families, VersionMismatchNamesKeyAndPath) {
  TempDir d;
  write_file(d.file("AQUA_H20.txt"), sesame_text(20000101, sesame_grid(false)));
  EXPECT_EQ(init("EoS: {}\n", {304}, d.path()), EOS_EVERSION);
  const std::string msg = eos_last_error_message();
  EXPECT_NE(msg.find("EoS:planetary_AQUA_table_file"), std::string::npos) << msg;
  EXPECT_NE(msg.find(d.file("AQUA_H20.txt")), std::string::npos) << msg;
  EXPECT_NE(msg.find("20220714"), std::string::npos) << msg;

  write_file(d.file("h.txt"), hm80_text(20201003));
  EXPECT_EQ(init("EoS:\n  planetary_HM80_rock_table_file: " + d.file("h.txt") + "\n", {202}),
            EOS_EVERSION);
  const std::string msg2 = eos_last_error_message();
  EXPECT_NE(msg2.find("EoS:planetary_HM80_rock_table_file"), std::string::npos) << msg2;
  EXPECT_NE(msg2.find(d.file("h.txt")), std::string::npos) << msg2;
}

TEST_F(Families, MissingTableNamesKeyAndPath) {
  const std::string missing = "/nonexistent-eoskit/SESAME_iron_2140.txt";
  EXPECT_NE(init("EoS:\n  planetary_SESAME_iron_table_file: " + missing + "\n", {300}),
            EOS_SUCCESS);
  const std::string msg = eos_last_error_message();
  EXPECT_NE(msg.find("EoS:planetary_SESAME_iron_table_file"), std::string::npos) << msg;
  EXPECT_NE(msg.find(missing), std::string::npos) << msg;
}

TEST_F(Families, OnlyRequestedMaterialsAreRead) {
  TempDir d;
  write_file(d.file("c.txt"), sesame_text(20240101, sesame_grid(false)));
  /* The HM80 ice key names a file that does not exist: not requested, not read. */
  EXPECT_EQ(init("EoS:\n  planetary_HM80_ice_table_file: /nonexistent/HM80_ice.txt\n"
                 "  planetary_custom_5_table_file: " + d.file("c.txt") + "\n",
                 {905}),
            EOS_SUCCESS)
      << eos_last_error_message();
  EXPECT_TRUE(std::isnan(gas_pressure_from_internal_energy(1.f, 1e6f, eos_planetary_id_HM80_ice)));
  EXPECT_GT(gas_pressure_from_internal_energy(1.f, 1e6f, eos_planetary_id_custom_5), 0.f);
}

/* SWIFT's method, in double: the independent transcriptions of SWIFT's
 * sesame.h and hm80.h preparation and P(rho, u), shared with the accuracy
 * benchmark. */
using swiftref::SwiftHm80;
using swiftref::SwiftSesame;

/* --------------------------------------------------------- real tables -- */

struct RealTable {
  int id;
  const char *file;
  bool hm80;
};
const RealTable kReal[] = {
    {200, "HM80_HHe.txt", true},          {201, "HM80_ice.txt", true},
    {202, "HM80_rock.txt", true},         {300, "SESAME_iron_2140.txt", false},
    {301, "SESAME_basalt_7530.txt", false}, {302, "SESAME_water_7154.txt", false},
    {303, "SS08_water.txt", false},       {305, "CMS19_H.txt", false},
    {306, "CMS19_He.txt", false},         {307, "CD21_HHe.txt", false},
};

/* Fraction and worst relative difference of P vs the transcription. */
template <class Ref>
void compare_with_swift(const RealTable &rt, const Ref &ref, double lr_lo, double lr_hi,
                        double lu_lo, double lu_hi) {
  const auto id = (enum eos_planetary_material_id)rt.id;
  std::mt19937 rng(7 + rt.id);
  std::uniform_real_distribution<double> ur(lr_lo - 0.5, lr_hi + 0.5), uu(lu_lo - 0.5, lu_hi + 0.5);
  long skipped = 0, beyond = 0, knife = 0;
  double worst_ratio = 0;
  std::vector<double> in, out;
  for (int k = 0; k < 40000; ++k) {
    const float rho = (float)std::exp(ur(rng)), u = (float)std::exp(uu(rng));
    bool touched = false, inside = true;
    double budget = 0;
    const double want = ref.pressure(rho, u, &touched, &inside, &budget);
    if (touched || !std::isfinite(want) || want > 1e37) {
      ++skipped;
      continue;
    }
    const double got = gas_pressure_from_internal_energy(rho, u, id);
    ASSERT_TRUE(std::isfinite(got));
    const double e = want == 0 ? std::fabs(got) : rel_err(got, want);
    (inside ? in : out).push_back(e);
    if (want > 0 && got > 0 && budget < HUGE_VAL) {
      const double dl = std::fabs(std::log(got / want));
      /* 1e-6: expf/logf and the final rounding to float. */
      worst_ratio = std::max(worst_ratio, dl / (budget + 1e-6));
      if (dl > budget + 1e-6 && beyond++ < 3 && std::getenv("EOSKIT_DEBUG_FAMILIES"))
        std::printf("beyond %s rho=%.9g u=%.9g got=%.9g want=%.9g budget=%.3g\n", rt.file, rho,
                    u, got, want, budget);
    } else if (budget == HUGE_VAL) {
      ++knife;
    }
  }
  std::sort(in.begin(), in.end());
  std::sort(out.begin(), out.end());
  auto q = [](const std::vector<double> &v, double f) {
    return v.empty() ? 0. : v[(size_t)(f * (v.size() - 1))];
  };
  const long above = std::count_if(in.begin(), in.end(), [](double e) { return e > 1e-5; });
  std::printf(
      "[ figures ] %-22s P vs SWIFT method: in-cell %zu pts median %.1e 99.9%% %.1e max %.1e "
      "(%ld > 1e-5); extrapolated %zu pts median %.1e max %.1e; %ld skipped (repaired stencil); "
      "|d ln P| / float-rounding budget: max %.2f, %ld beyond, %ld at knife edges (cell edges within rounding)\n",
      rt.file, in.size(), q(in, 0.5), q(in, 0.999), q(in, 1.), above, out.size(), q(out, 0.5),
      q(out, 1.), skipped, worst_ratio, beyond, knife);
  /* Every point agrees within the float rounding of SWIFT's single-precision
   * evaluation (in-cell and extrapolated). */
  EXPECT_EQ(beyond, 0) << rt.file;
  EXPECT_LT(q(in, 0.99), 1e-5) << rt.file;
}

TEST_F(Families, RealTablesMatchSwiftAndAreSane) {
  EOSKIT_NEED_TABLES("HM80_HHe.txt", "HM80_ice.txt", "HM80_rock.txt", "SESAME_iron_2140.txt",
                     "SESAME_basalt_7530.txt", "SESAME_water_7154.txt", "SS08_water.txt",
                     "CMS19_H.txt", "CMS19_He.txt", "CD21_HHe.txt");
  const std::string dir = table_dir();
  for (const RealTable &rt : kReal) {
    SCOPED_TRACE(rt.file);
    const std::string path = dir + "/" + rt.file;
    eos_clean();
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_EQ(init("EoS: {}\n", {rt.id}, dir), EOS_SUCCESS) << eos_last_error_message();
    const double ms =
        1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[ figures ] %-22s loaded in %.1f ms\n", rt.file, ms);
    EXPECT_LT(ms, 5000.);
    const auto id = (enum eos_planetary_material_id)rt.id;
    std::vector<std::pair<float, float>> states; /* (rho, u) at clean nodes */
    if (rt.hm80) {
      const auto t = eoskit::tables::read_hm80_table(path, 0);
      const SwiftHm80 ref(t);
      compare_with_swift(rt, ref, t.log_rho_min, t.log_rho_max, t.log_u_min, t.log_u_max);
      /* Node values: P and T of the table (T where it has data). */
      for (int i = 5; i < t.num_rho - 1; i += 17)
        for (int j = 5; j < t.num_u - 1; j += 13) {
          const float rho = std::exp((float)t.log_rho_min + i * (float)ref.lr_step);
          const float u = std::exp((float)t.log_u_min + j * (float)ref.lu_step);
          const size_t k = (size_t)i * t.num_u + j;
          EXPECT_LT(rel_err(gas_pressure_from_internal_energy(rho, u, id), t.P[k]), 1e-4);
          if (t.T[k] > 0 && t.T[k + 1] > 0 && t.T[k + t.num_u] > 0) {
            EXPECT_LT(rel_err(gas_temperature_from_internal_energy(rho, u, id), t.T[k]), 1e-3);
          }
          states.emplace_back(rho, u);
        }
    } else {
      const auto t = eoskit::tables::read_sesame_table(path, 0);
      const SwiftSesame ref(t);
      double lu_lo = 1e300, lu_hi = -1e300;
      for (double v : t.u)
        if (v > 0 && std::isfinite(v)) {
          lu_lo = std::min(lu_lo, std::log(v));
          lu_hi = std::max(lu_hi, std::log(v));
        }
      const double lr_lo = std::log(t.rho[0] > 0 ? t.rho[0] : t.rho[1]);
      compare_with_swift(rt, ref, lr_lo, std::log(t.rho.back()), lu_lo, lu_hi);
      for (int i = 3; i < t.num_rho - 1; i += 11)
        for (int j = 3; j < t.num_T - 1; j += 7) {
          const size_t k = (size_t)i * t.num_T + j;
          const double u = t.u[k];
          if (!(u > 0) || !std::isfinite(u) || !(t.P[k] > 0)) continue;
          /* A node that SWIFT's monotone fix leaves alone (u below every
           * higher-T u of its row, above the previous one): T is the table's. */
          double suffix_min = HUGE_VAL;
          for (int jj = j + 1; jj < t.num_T; ++jj) suffix_min = std::min(suffix_min, t.u[k - j + jj]);
          if (t.u[k - 1] < u && (float)u < (float)suffix_min &&
              logf((float)t.u[k - 1]) < logf((float)u)) {
            const float Tg = gas_temperature_from_internal_energy((float)t.rho[i], (float)u, id);
            EXPECT_LT(rel_err(Tg, t.T[j]), 1e-3) << "node " << i << "," << j;
          }
          states.emplace_back((float)t.rho[i], (float)u);
        }
    }
    /* Sane values and forward round trips at the nodes. */
    double worst_Pu = 0, worst_us = 0, worst_sP = 0, worst_rhoT = 0;
    long not_root = 0;
    for (auto [rho, u] : states) {
      const float P = gas_pressure_from_internal_energy(rho, u, id);
      const float c = gas_soundspeed_from_internal_energy(rho, u, id);
      const float T = gas_temperature_from_internal_energy(rho, u, id);
      EXPECT_TRUE(P > 0 && std::isfinite(P)) << rho << " " << u;
      EXPECT_TRUE(c > 0 && c < 3e8) << rho << " " << u << " c=" << c;
      EXPECT_TRUE(T > 0 && T < 1e10) << rho << " " << u << " T=" << T;
      /* u(rho, P) hits P; u(rho, s(rho, u)) = u; rho(P(rho,T), T) hits P. */
      const float u2 = gas_internal_energy_from_pressure(rho, P, id);
      const float s = gas_entropy_from_internal_energy(rho, u, id);
      const float u3 = gas_internal_energy_from_entropy(rho, s, id);
      worst_sP = std::max(worst_sP,
                          (double)std::fabs(gas_entropy_from_internal_energy(rho, u3, id) - s) /
                              (std::fabs(s) + 1.));
      worst_us = std::max(worst_us, rel_err(u3, u));
      const float PT = gas_pressure_from_density_and_temperature(rho, T, id);
      const float rho2 = gas_density_from_pressure_and_temperature(PT, T, id);
      const double e_rhoT = rel_err(gas_pressure_from_density_and_temperature(rho2, T, id), PT);
      const double e_Pu = rel_err(gas_pressure_from_internal_energy(rho, u2, id), P);
      /* A float-precision root: the residual changes sign within a few
       * float steps of the answer (where P is steep, the residual itself
       * can be large: P(rho) of a liquid rises by decades per percent). */
      auto brackets = [](auto F, float x, double target) {
        const float lo = x * (1 - 8 * FLT_EPSILON), hi = x * (1 + 8 * FLT_EPSILON);
        return (F(lo) - target) * (F(hi) - target) <= 0 || F(x) == target;
      };
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA)
      /* Where P is flat in u or rho (HM80 ice and rock at high density) every
       * point is a root and the residual is the kernel's rounding, which FMA
       * contraction (-march=native) changes between inlined copies. */
      const double tol = 1e-4;
#else
      const double tol = 1e-5;
#endif
      if (!brackets([&](float r) { return (double)gas_pressure_from_density_and_temperature(r, T, id); },
                    rho2, PT) &&
          e_rhoT > tol)
        ++not_root;
      if (!brackets([&](float x) { return (double)gas_pressure_from_internal_energy(rho, x, id); }, u2,
                    P) &&
          e_Pu > tol) {
        ++not_root;
        if (std::getenv("EOSKIT_DEBUG_FAMILIES"))
          std::printf("Pu %s rho=%.9g u=%.9g P=%.9g u2=%.9g P2=%.9g\n", rt.file, rho, u, P, u2,
                      gas_pressure_from_internal_energy(rho, u2, id));
      }
      worst_rhoT = std::max(worst_rhoT, e_rhoT);
      worst_Pu = std::max(worst_Pu, e_Pu);
    }
    std::printf(
        "[ figures ] %-22s round trips at %zu nodes: P(u(rho,P)) %.1e, s(u(rho,s)) %.1e, "
        "u(s(rho,u)) %.1e, P(rho(P,T),T) %.1e; %ld inverses not a float-precision root\n",
        rt.file, states.size(), worst_Pu, worst_sP, worst_us, worst_rhoT, not_root);
    EXPECT_EQ(not_root, 0);
    EXPECT_LT(worst_sP, 1e-4);
    if (rt.hm80) {
      EXPECT_LT(worst_us, 1e-5);
    }
    expect_finite_sweep(id);
  }
}

TEST_F(Families, Iron2140EntropyIsDerivedNotZero) {
  EOSKIT_NEED_TABLES("SESAME_iron_2140.txt");
  const std::string dir = table_dir();
  ASSERT_EQ(init("EoS: {}\n", {300}, dir), EOS_SUCCESS) << eos_last_error_message();
  const auto id = eos_planetary_id_SESAME_iron;
  const float s1 = gas_entropy_from_internal_energy(7800.f, 1e5f, id);
  const float s2 = gas_entropy_from_internal_energy(7800.f, 1e6f, id);
  const float s3 = gas_entropy_from_internal_energy(7800.f, 1e7f, id);
  EXPECT_GT(s2, s1);
  EXPECT_GT(s3, s2);
  EXPECT_LT(rel_err(gas_internal_energy_from_entropy(7800.f, s2, id), 1e6), 1e-4);
}

}  // namespace
