/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* Tests of the table inspection (inspect_*_table, on tables built in
 * memory) and of the ten real tables of the mirror (found as tests/tables.sh
 * says: EOSKIT_TABLE_MIRROR, ../shared/eos_tables beside the source tree, or
 * examples/EoSTables): dimensions, spot values read off the files by hand,
 * and the defects that the mirror's README documents.  The readers' error
 * paths are in test_table_reader.cc. */
#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <sys/stat.h>

#include "eos/error.hpp"
#include "tables/table_reader.hpp"
#include "test_util.hpp"

namespace fs = std::filesystem;
using eoskit::Error;
using namespace eoskit::tables;

namespace {

/* ---------------------------------------------------------------------- */
/* inspect_*() on tables built in memory. */

SesameTable synthetic_sesame(int nr, int nt) {
  SesameTable t;
  t.path = "synthetic";
  t.num_rho = nr;
  t.num_T = nt;
  for (int i = 0; i < nr; ++i) t.rho.push_back(1.0 + i);
  for (int j = 0; j < nt; ++j) t.T.push_back(100.0 * (j + 1));
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j < nt; ++j) {
      t.u.push_back(1.0 + j);
      t.P.push_back(1e5 * (1 + j));
      t.c.push_back(100.0 + j);
      t.s.push_back(10.0 + j);
    }
  return t;
}

TEST(InspectSesame, FindsEachDefectKindAndItsFirstLocation) {
  SesameTable t = synthetic_sesame(3, 5);
  auto at = [&](std::vector<double> &v, int i, int j) -> double & {
    return v[static_cast<size_t>(i * 5 + j)];
  };
  at(t.u, 0, 4) = std::numeric_limits<double>::infinity();
  at(t.u, 1, 3) = at(t.u, 1, 2) - 0.5;
  at(t.u, 2, 4) = at(t.u, 2, 3);
  at(t.P, 0, 1) = -5.0;
  at(t.P, 1, 2) = 1e40;
  at(t.P, 2, 2) = 0.1;
  for (int j = 0; j < 5; ++j) at(t.c, 1, j) = 50.0;
  at(t.c, 2, 3) = at(t.c, 2, 2) - 1.0;
  at(t.c, 0, 0) = -1e-7;
  at(t.s, 2, 0) = 0.0;

  const TableDefects d = inspect_sesame_table(t);
  struct Want {
    const char *name;
    const Defect &got;
    long count;
    int i_rho, i_T;
  };
  const Want wants[] = {
      {"non_finite", d.non_finite, 1, 0, 4},
      {"u_decreasing", d.u_decreasing, 1, 1, 3},
      {"u_flat", d.u_flat, 1, 2, 4},
      {"u_non_positive", d.u_non_positive, 0, -1, -1},
      {"P_non_positive", d.P_non_positive, 1, 0, 1},
      {"P_too_large", d.P_too_large, 1, 1, 2},
      {"P_isolated_spike", d.P_isolated_spike, 1, 1, 2},
      {"P_isolated_drop", d.P_isolated_drop, 1, 2, 2},
      {"c_non_positive", d.c_non_positive, 1, 0, 0},
      {"c_decreasing", d.c_decreasing, 1, 2, 3},
      {"c_independent_of_T", d.c_independent_of_T, 1, 1, -1},
      {"s_non_positive", d.s_non_positive, 1, 2, 0},
      {"P_decreasing", d.P_decreasing, 0, -1, -1},
      {"T_non_positive", d.T_non_positive, 0, -1, -1},
      {"T_decreasing", d.T_decreasing, 0, -1, -1},
  };
  for (const Want &w : wants) {
    SCOPED_TRACE(w.name);
    EXPECT_EQ(w.got.count, w.count);
    EXPECT_EQ(w.got.i_rho, w.i_rho);
    EXPECT_EQ(w.got.i_T, w.i_T);
  }
  EXPECT_FALSE(d.clean());
  const std::string s = d.summary();
  EXPECT_NE(s.find("synthetic (SESAME, 3 x 5)"), std::string::npos) << s;
  EXPECT_NE(s.find("u falling with T: 1 of 12 T-steps"), std::string::npos)
      << s;
  EXPECT_NE(s.find("first at i_rho=1, i_T=3"), std::string::npos) << s;
  EXPECT_NE(s.find("rows with c independent of T: 1 of 3"), std::string::npos)
      << s;
}

TEST(InspectSesame, CleanTableAndSizeMismatch) {
  SesameTable t = synthetic_sesame(4, 6);
  const TableDefects d = inspect_sesame_table(t);
  EXPECT_TRUE(d.clean());
  EXPECT_NE(d.summary().find("no defects found"), std::string::npos);
  t.P.pop_back();
  try {
    inspect_sesame_table(t);
    ADD_FAILURE() << "no error";
  } catch (const Error &e) {
    EXPECT_EQ(e.status(), EOS_EINVAL);
    EXPECT_NE(std::string(e.what()).find("array P has 23 entries, expected 24"),
              std::string::npos)
        << e.what();
  }
  t.num_rho = 0;
  EXPECT_THROW(inspect_sesame_table(t), Error);
}

TEST(InspectHm80, FindsEachDefectKind) {
  Hm80Table t;
  t.path = "synthetic-hm80";
  t.num_rho = 3;
  t.num_u = 4;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) {
      t.P.push_back(1e3 * (1 + j) * (1 + i));
      t.T.push_back(10.0 * (1 + j));
    }
  t.P[1 * 4 + 2] = t.P[1 * 4 + 1] - 1.0;                     /* P falls */
  t.T[0 * 4 + 0] = 0.0;                                      /* T <= 0 */
  t.T[2 * 4 + 1] = 5.0;                                      /* T falls */
  t.P[2 * 4 + 3] = std::numeric_limits<double>::quiet_NaN(); /* NaN */
  const TableDefects d = inspect_hm80_table(t);
  EXPECT_EQ(d.format, "HM80");
  EXPECT_EQ(d.P_decreasing.count, 1);
  EXPECT_EQ(d.P_decreasing.i_rho, 1);
  EXPECT_EQ(d.P_decreasing.i_T, 2);
  EXPECT_EQ(d.T_non_positive.count, 1);
  EXPECT_EQ(d.T_non_positive.i_rho, 0);
  EXPECT_EQ(d.T_decreasing.count, 1);
  EXPECT_EQ(d.T_decreasing.i_rho, 2);
  EXPECT_EQ(d.T_decreasing.i_T, 1);
  EXPECT_EQ(d.non_finite.count, 1);
  EXPECT_EQ(d.non_finite.i_T, 3);
  EXPECT_EQ(d.P_non_positive.count, 0);
  EXPECT_NE(d.summary().find("P falling with u: 1 of 9 u-steps"),
            std::string::npos)
      << d.summary();
  EXPECT_NE(d.summary().find("i_u=2"), std::string::npos) << d.summary();
  t.T.resize(3);
  EXPECT_THROW(inspect_hm80_table(t), Error);
}

/* ---------------------------------------------------------------------- */
/* The real tables of the mirror. */

class RealTables : public ::testing::Test {
 protected:
  void SetUp() override {
    EOSKIT_NEED_TABLES("HM80_HHe.txt", "HM80_ice.txt", "HM80_rock.txt", "SESAME_iron_2140.txt",
                       "SESAME_basalt_7530.txt", "SESAME_water_7154.txt", "SS08_water.txt",
                       "CMS19_H.txt", "CMS19_He.txt", "CD21_HHe.txt");
    dir_ = eoskit::test::table_dir();
  }
  std::string path(const char *name) const { return (dir_ / name).string(); }
  SesameTable sesame(const char *name, long version = 20220714) const {
    return read_sesame_table(path(name), version);
  }
  Hm80Table hm80(const char *name) const {
    return read_hm80_table(path(name), 20230710);
  }
  fs::path dir_;
};

/* u/P/c/s at (i_rho, i_T) of a SESAME table. */
double at(const std::vector<double> &v, const SesameTable &t, int i, int j) {
  return v.at(static_cast<size_t>(i) * static_cast<size_t>(t.num_T) +
              static_cast<size_t>(j));
}

TEST_F(RealTables, AllTenLoadWithTheirVersionDate) {
  struct Entry {
    const char *file;
    bool hm80;
    long version;
    int nr, nt;
  };
  const Entry entries[] = {
      {"HM80_HHe.txt", true, 20230710, 100, 100},
      {"HM80_ice.txt", true, 20230710, 100, 100},
      {"HM80_rock.txt", true, 20230710, 100, 100},
      {"SESAME_iron_2140.txt", false, 20220714, 101, 23},
      {"SESAME_basalt_7530.txt", false, 20220714, 71, 37},
      {"SESAME_water_7154.txt", false, 20220714, 66, 37},
      {"SS08_water.txt", false, 20220714, 275, 218},
      {"CMS19_H.txt", false, 20220905, 281, 121},
      {"CMS19_He.txt", false, 20220905, 281, 121},
      {"CD21_HHe.txt", false, 20220905, 241, 121},
  };
  for (const Entry &e : entries) {
    SCOPED_TRACE(e.file);
    if (e.hm80) {
      const Hm80Table t = read_hm80_table(path(e.file), e.version);
      EXPECT_EQ(t.num_rho, e.nr);
      EXPECT_EQ(t.num_u, e.nt);
      EXPECT_EQ(t.P.size(), static_cast<size_t>(e.nr * e.nt));
      EXPECT_EQ(t.T.size(), static_cast<size_t>(e.nr * e.nt));
    } else {
      const SesameTable t = read_sesame_table(path(e.file), e.version);
      EXPECT_EQ(t.num_rho, e.nr);
      EXPECT_EQ(t.num_T, e.nt);
      EXPECT_EQ(t.rho.size(), static_cast<size_t>(e.nr));
      EXPECT_EQ(t.T.size(), static_cast<size_t>(e.nt));
      EXPECT_EQ(t.u.size(), static_cast<size_t>(e.nr * e.nt));
    }
    /* A stale expectation must be refused with the refetch hint. */
    try {
      if (e.hm80)
        read_hm80_table(path(e.file), 20010101);
      else
        read_sesame_table(path(e.file), 20010101);
      ADD_FAILURE() << "wrong version accepted";
    } catch (const Error &err) {
      EXPECT_EQ(err.status(), EOS_EVERSION);
      EXPECT_NE(std::string(err.what()).find("get_eos_tables.sh"),
                std::string::npos);
      EXPECT_NE(std::string(err.what()).find("line " +
                                             std::to_string(e.hm80 ? 12 : 13)),
                std::string::npos);
    }
  }
}

TEST_F(RealTables, Hm80SpotValues) {
  const Hm80Table h = hm80("HM80_HHe.txt");
  EXPECT_EQ(h.log_rho_min, -2.302585);
  EXPECT_EQ(h.log_rho_max, 6.907755);
  EXPECT_EQ(h.log_u_min, 9.210340);
  EXPECT_EQ(h.log_u_max, 22.33270);
  EXPECT_DOUBLE_EQ(h.log_rho_step, (6.907755 + 2.302585) / 99);
  EXPECT_EQ(h.P[0], 2.664279e+04);       /* line 14, first */
  EXPECT_EQ(h.P[1], 2.598729e+04);       /* line 14, second */
  EXPECT_EQ(h.P[99], 2.488988e+02);      /* line 14, last */
  EXPECT_EQ(h.P[50 * 100 + 50], 3.492777e+07); /* line 64, 51st */
  EXPECT_EQ(h.P[99 * 100 + 99], 3.009852e+11); /* line 113, last */
  EXPECT_EQ(h.T[0], 1.162873e+00);       /* line 114, first */
  EXPECT_EQ(h.T[50 * 100 + 50], 8.761426e+02); /* line 164, 51st */
  EXPECT_EQ(h.T[99 * 100 + 99], 8.602433e+04); /* last line */

  const Hm80Table ice = hm80("HM80_ice.txt");
  EXPECT_EQ(ice.log_rho_max, 8.699515);
  EXPECT_EQ(ice.P[0], 1.224635e+06);
  EXPECT_EQ(ice.P[99 * 100], 1.164510e+12);
  EXPECT_EQ(ice.T[99 * 100 + 99], 1.362464e+06);
  const Hm80Table rock = hm80("HM80_rock.txt");
  EXPECT_EQ(rock.log_u_max, 2.072327e+01);
  EXPECT_EQ(rock.P[50 * 100 + 50], 5.020598e+08);
  EXPECT_EQ(rock.T[0], 3.410403e+01);
}

TEST_F(RealTables, SesameSpotValues) {
  /* (i_rho=2, i_T=1) sits on line 17 + num_rho + 2 of each file. */
  const SesameTable fe = sesame("SESAME_iron_2140.txt");
  EXPECT_EQ(fe.rho[0], 0.0);
  EXPECT_EQ(fe.rho[1], 6.13281250e+01);
  EXPECT_EQ(fe.rho[100], 1.57000000e+08);
  EXPECT_EQ(fe.T[1], 2.90121250e+02);
  EXPECT_EQ(fe.T[22], 3.71355200e+08);
  EXPECT_EQ(at(fe.u, fe, 0, 0), 7.23584911e+06);
  EXPECT_EQ(at(fe.c, fe, 0, 0), -1.00000000e+03);
  EXPECT_EQ(at(fe.u, fe, 2, 1), 7.47158348e+06);
  EXPECT_EQ(at(fe.c, fe, 2, 1), 3.75514391e+04);
  EXPECT_EQ(at(fe.u, fe, 100, 22), 3.31059997e+12);
  EXPECT_EQ(at(fe.P, fe, 100, 22), 3.37095487e+20);

  const SesameTable ba = sesame("SESAME_basalt_7530.txt");
  EXPECT_EQ(at(ba.P, ba, 2, 1), -2.06721859e+03);
  EXPECT_EQ(at(ba.s, ba, 2, 1), 8.09267610e+03);
  EXPECT_EQ(ba.T[36], 1.16048500e+09);

  const SesameTable wa = sesame("SESAME_water_7154.txt");
  EXPECT_EQ(at(wa.P, wa, 2, 1), 2.59806968e+02);
  EXPECT_EQ(at(wa.s, wa, 65, 36), 5.30232240e+04);

  const SesameTable ss = sesame("SS08_water.txt");
  EXPECT_EQ(ss.rho[1], 5.00000007e-11);
  EXPECT_EQ(ss.T[217], 2.00000000e+05);
  EXPECT_EQ(at(ss.u, ss, 2, 1), 3.36379752e+01);
  EXPECT_EQ(at(ss.P, ss, 2, 1), 3.06245149e-07);
  EXPECT_EQ(at(ss.c, ss, 274, 217), -1.00000000e-07);

  const SesameTable h = sesame("CMS19_H.txt", 20220905);
  EXPECT_EQ(h.rho[0], 1.00000000e-05);
  EXPECT_EQ(h.T[0], 1.00000000e+02);
  EXPECT_EQ(at(h.P, h, 0, 0), 4.12477250e+00);
  EXPECT_EQ(at(h.c, h, 2, 1), 8.17325227e+02);
  /* Line 4750 = 17 + 16*281 + 237: "inf 3.73336112e+98 1.59775620e+40 inf". */
  EXPECT_TRUE(std::isinf(at(h.u, h, 237, 16)));
  EXPECT_EQ(at(h.P, h, 237, 16), 3.73336112e+98);
  EXPECT_EQ(at(h.c, h, 237, 16), 1.59775620e+40);
  EXPECT_TRUE(std::isinf(at(h.s, h, 237, 16)));

  const SesameTable he = sesame("CMS19_He.txt", 20220905);
  EXPECT_EQ(at(he.P, he, 130, 1), 7.57774523e-01); /* line 428 */
  EXPECT_EQ(at(he.s, he, 130, 1), 1.18013041e+05);

  const SesameTable cd = sesame("CD21_HHe.txt", 20220905);
  EXPECT_EQ(cd.rho[0], 1.00000000e-03);
  EXPECT_EQ(at(cd.u, cd, 2, 1), 9.85903326e+05);
  EXPECT_EQ(at(cd.s, cd, 240, 120), 6.14394441e+04);
}

double share(const Defect &d, const TableDefects &t) {
  return static_cast<double>(d.count) /
         (static_cast<double>(t.num_rho) * (t.num_T - 1));
}

TEST_F(RealTables, KnownDefectsOfTheReadmeAreFound) {
  /* u falls with T on 11-13 % of T-steps (README; measured 10.5 % and
   * 13.5 %), mostly at high density. */
  for (const char *f : {"CMS19_H.txt", "CD21_HHe.txt"}) {
    SCOPED_TRACE(f);
    const SesameTable t = sesame(f, 20220905);
    const TableDefects d = inspect_sesame_table(t);
    EXPECT_GT(share(d.u_decreasing, d), 0.09);
    EXPECT_LT(share(d.u_decreasing, d), 0.15);
    long high = 0;
    for (int i = 0; i < t.num_rho; ++i)
      for (int j = 1; j < t.num_T; ++j)
        if (t.rho[i] > 1e7 && at(t.u, t, i, j) < at(t.u, t, i, j - 1)) ++high;
    EXPECT_GT(2 * high, d.u_decreasing.count) << "mostly at rho > 1e7";
  }

  /* CMS19: pressures up to ~4e98 Pa, a u = inf entry (H); isolated
   * P ~ 0.76 Pa among ~1e12 Pa neighbours (He). */
  const SesameTable h = sesame("CMS19_H.txt", 20220905);
  const TableDefects dh = inspect_sesame_table(h);
  EXPECT_GE(dh.non_finite.count, 1);
  EXPECT_EQ(dh.non_finite.i_rho, 237);
  EXPECT_EQ(dh.non_finite.i_T, 16);
  EXPECT_GE(dh.P_too_large.count, 1);
  double P_max = 0;
  for (double p : h.P) P_max = std::max(P_max, p);
  EXPECT_GT(P_max, 1e98);
  EXPECT_LT(P_max, 1e99);
  const SesameTable he = sesame("CMS19_He.txt", 20220905);
  const TableDefects dhe = inspect_sesame_table(he);
  EXPECT_GE(dhe.P_isolated_drop.count, 1);
  const int i = dhe.P_isolated_drop.i_rho, j = dhe.P_isolated_drop.i_T;
  EXPECT_NEAR(at(he.P, he, i, j), 0.76, 0.01);
  /* The drop is the whole T[1] = 112 K column from rho ~ 30 kg/m^3 up, so
   * its neighbours grow with rho from ~1e6 Pa to beyond 1e12 Pa. */
  EXPECT_EQ(j, 1);
  EXPECT_GT(dhe.P_isolated_drop.count, 100);
  long drops_among_1e12 = 0;
  for (int a = 0; a < he.num_rho; ++a)
    if (std::fabs(at(he.P, he, a, 1) - 0.757774523) < 1e-9 &&
        at(he.P, he, a, 0) > 1e12 && at(he.P, he, a, 2) > 1e12)
      ++drops_among_1e12;
  EXPECT_GT(drops_among_1e12, 0);

  /* SESAME-style tables have P <= 0 regions. */
  for (const char *f : {"SESAME_iron_2140.txt", "SESAME_basalt_7530.txt",
                        "SESAME_water_7154.txt", "SS08_water.txt"}) {
    SCOPED_TRACE(f);
    EXPECT_GT(inspect_sesame_table(sesame(f)).P_non_positive.count, 0);
  }
  /* The README places the iron 2140 tension "below ~7000 kg/m^3 at
   * 1e3-1e5 K"; in the mirrored file it is at 330-7700 kg/m^3 and
   * T = 290-580 K (down to -2.4e10 Pa), and every P above 1e3 K is
   * positive.  Check what the file holds, past the placeholder row and
   * column. */
  const SesameTable fe = sesame("SESAME_iron_2140.txt");
  long tension_cold = 0, non_positive_hot = 0;
  for (int a = 1; a < fe.num_rho; ++a)
    for (int b = 1; b < fe.num_T; ++b) {
      const double p = at(fe.P, fe, a, b);
      if (fe.rho[a] < 7700 && fe.T[b] < 1e3 && p < 0) ++tension_cold;
      if (fe.T[b] >= 1e3 && p <= 0) ++non_positive_hot;
    }
  EXPECT_GT(tension_cold, 30);
  EXPECT_EQ(non_positive_hot, 0);

  /* The iron 2140 sound speed does not depend on T: every row past the
   * rho = 0 placeholder. */
  const TableDefects dfe = inspect_sesame_table(fe);
  EXPECT_EQ(dfe.c_independent_of_T.count, fe.num_rho - 1);
  EXPECT_EQ(dfe.c_decreasing.count, 0);

  /* SS08: c falls with T on ~20 % of T-steps. */
  const TableDefects dss = inspect_sesame_table(sesame("SS08_water.txt"));
  EXPECT_GT(share(dss.c_decreasing, dss), 0.18);
  EXPECT_LT(share(dss.c_decreasing, dss), 0.22);

  /* Every summary is one readable report starting with the file. */
  EXPECT_EQ(dss.summary().find(path("SS08_water.txt")), 0u);
}

TEST_F(RealTables, Hm80Defects) {
  /* Not in the README, measured here: in HM80_HHe P falls with u at fixed
   * rho on ~10 % of u-steps (e.g. the whole lowest-density row), and the
   * ice and rock T tables hold T = 0 "no data" entries at high density and
   * low u.  No HM80 table has P <= 0 or non-finite entries. */
  const TableDefects hhe = inspect_hm80_table(hm80("HM80_HHe.txt"));
  EXPECT_GT(hhe.P_decreasing.count, 0);
  EXPECT_EQ(hhe.P_decreasing.i_rho, 0);
  for (const char *f : {"HM80_ice.txt", "HM80_rock.txt"}) {
    SCOPED_TRACE(f);
    const TableDefects d = inspect_hm80_table(hm80(f));
    EXPECT_GT(d.T_non_positive.count, 0);
    EXPECT_GT(d.T_non_positive.i_rho, 50);
    EXPECT_EQ(d.P_non_positive.count, 0);
    EXPECT_EQ(d.non_finite.count, 0);
  }
}

TEST_F(RealTables, ReadsTheLargestTableQuickly) {
  /* A loose guard against accidental quadratic behaviour; the measured
   * time at -O2 is ~4 ms (doc/tables.md). */
  double best_ms = 1e9;
  for (int r = 0; r < 3; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const SesameTable t = sesame("SS08_water.txt");
    const auto t1 = std::chrono::steady_clock::now();
    ASSERT_EQ(t.u.size(), 275u * 218u);
    best_ms = std::min(
        best_ms, std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  RecordProperty("SS08_read_ms", std::to_string(best_ms));
  EXPECT_LT(best_ms, 1000.0);
}

}  // namespace
