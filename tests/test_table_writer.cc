/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* Tests of the table writers (table_writer.hpp): write -> read gives the
 * same doubles bit for bit (synthetic tables with awkward values, and the
 * real tables of the mirror read, written and read again), the file is the
 * format SWIFT documents (header line counts), and every refusal names the
 * field, leaving no file behind. */
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "eos/error.hpp"
#include "tables/table_reader.hpp"
#include "tables/table_writer.hpp"
#include "test_util.hpp"

namespace fs = std::filesystem;
using eoskit::Error;
using eoskit::test::TempDir;
using namespace eoskit::tables;

namespace {

/* Same bits, or both NaN (NaN is written "nan"). */
void expect_same(const std::vector<double> &a, const std::vector<double> &b, const char *what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(a[i]) && std::isnan(b[i])) continue;
    ASSERT_EQ(0, std::memcmp(&a[i], &b[i], sizeof(double)))
        << what << "[" << i << "]: " << a[i] << " read back as " << b[i];
  }
}

void expect_same(const SesameTable &a, const SesameTable &b) {
  EXPECT_EQ(a.version_date, b.version_date);
  EXPECT_EQ(a.num_rho, b.num_rho);
  EXPECT_EQ(a.num_T, b.num_T);
  expect_same(a.rho, b.rho, "rho");
  expect_same(a.T, b.T, "T");
  expect_same(a.u, b.u, "u");
  expect_same(a.P, b.P, "P");
  expect_same(a.c, b.c, "c");
  expect_same(a.s, b.s, "s");
}

void expect_same(const Hm80Table &a, const Hm80Table &b) {
  EXPECT_EQ(a.version_date, b.version_date);
  EXPECT_EQ(a.num_rho, b.num_rho);
  EXPECT_EQ(a.num_u, b.num_u);
  expect_same({a.log_rho_min, a.log_rho_max, a.log_u_min, a.log_u_max, a.log_rho_step,
               a.log_u_step},
              {b.log_rho_min, b.log_rho_max, b.log_u_min, b.log_u_max, b.log_rho_step,
               b.log_u_step},
              "limits and steps");
  expect_same(a.P, b.P, "P");
  expect_same(a.T, b.T, "T");
}

/* Values a decimal writer gets wrong most easily. */
const double kAwkward[] = {0.1,
                           1. / 3.,
                           -0.0,
                           5e-324,
                           2.2250738585072014e-308,
                           1.7976931348623157e308,
                           -2.4e10,
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN(),
                           123456789012345678.,
                           6.13281250e+01};
constexpr size_t kNumAwkward = sizeof kAwkward / sizeof kAwkward[0];

SesameTable awkward_sesame(int nr, int nt) {
  SesameTable t;
  t.version_date = 20240101;
  t.num_rho = nr;
  t.num_T = nt;
  for (int i = 0; i < nr; ++i) t.rho.push_back(i == 0 ? 0. : std::pow(10., 0.37 * i - 3.));
  for (int j = 0; j < nt; ++j) t.T.push_back(j == 0 ? 0. : 100. * std::pow(1.7, j) / 3.);
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j < nt; ++j) {
      const size_t k = size_t(i * nt + j);
      t.u.push_back(kAwkward[k % kNumAwkward]);
      t.P.push_back(std::exp(0.3 * i + 0.11 * j) / 7.);
      t.c.push_back(kAwkward[(k + 3) % kNumAwkward]);
      t.s.push_back(-1e-7 * (j + 1) / 3.);
    }
  return t;
}

Hm80Table awkward_hm80(int nr, int nu) {
  Hm80Table t;
  t.version_date = 20230710;
  t.num_rho = nr;
  t.num_u = nu;
  t.log_rho_min = -6.9077552789821368;
  t.log_rho_max = 9.9034875525361272;
  t.log_u_min = 1. / 3.;
  t.log_u_max = 20.723265836946411;
  for (int i = 0; i < nr * nu; ++i) {
    t.P.push_back(kAwkward[size_t(i) % kNumAwkward]);
    t.T.push_back(std::exp(0.01 * i) / 9.);
  }
  return t;
}

std::vector<std::string> lines_of(const std::string &path) {
  std::ifstream f(path);
  std::vector<std::string> out;
  for (std::string l; std::getline(f, l);) out.push_back(l);
  return out;
}

size_t header_lines(const std::string &path) {
  size_t n = 0;
  for (const auto &l : lines_of(path)) {
    if (l.empty() || l[0] != '#') break;
    ++n;
  }
  return n;
}

TEST(TableWriter, SesameRoundTripIsBitIdentical) {
  TempDir d;
  const SesameTable t = awkward_sesame(7, 5);
  write_sesame_table(d.file("t.txt"), t, "awkward values");
  EXPECT_EQ(size_t(kSesameHeaderLines), header_lines(d.file("t.txt")));
  EXPECT_EQ("# Material awkward values", lines_of(d.file("t.txt"))[0]);
  const SesameTable back = read_sesame_table(d.file("t.txt"), 20240101);
  expect_same(t, back);
  /* Written again from what was read: the same text. */
  write_sesame_table(d.file("u.txt"), back, "awkward values");
  EXPECT_EQ(lines_of(d.file("t.txt")), lines_of(d.file("u.txt")));
}

TEST(TableWriter, SesameRowsAreTOuterRhoInner) {
  TempDir d;
  SesameTable t = awkward_sesame(3, 2);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) t.u[size_t(i * 2 + j)] = 10 * i + j;
  write_sesame_table(d.file("t.txt"), t, "order");
  const auto l = lines_of(d.file("t.txt"));
  /* Header, date, sizes, rho, T, then rows (i_T, i_rho) = (0,0) (0,1) (0,2) (1,0). */
  ASSERT_GE(l.size(), size_t(kSesameHeaderLines + 4 + 6));
  EXPECT_EQ("3 2", l[kSesameHeaderLines + 1]);
  const size_t row0 = kSesameHeaderLines + 4;
  EXPECT_EQ(0u, l[row0].rfind("0e+00 ", 0)) << l[row0];
  EXPECT_EQ(0u, l[row0 + 1].rfind("1e+01 ", 0)) << l[row0 + 1];
  EXPECT_EQ(0u, l[row0 + 2].rfind("2e+01 ", 0)) << l[row0 + 2];
  EXPECT_EQ(0u, l[row0 + 3].rfind("1e+00 ", 0)) << l[row0 + 3];
}

TEST(TableWriter, Hm80RoundTripIsBitIdentical) {
  TempDir d;
  const Hm80Table t = awkward_hm80(6, 4);
  write_hm80_table(d.file("h.txt"), t, "HM80 awkward");
  EXPECT_EQ(size_t(kHm80HeaderLines), header_lines(d.file("h.txt")));
  Hm80Table back = read_hm80_table(d.file("h.txt"), 0);
  /* The steps are the reader's, from the limits: compare with those. */
  Hm80Table want = t;
  want.log_rho_step = back.log_rho_step;
  want.log_u_step = back.log_u_step;
  EXPECT_EQ((t.log_rho_max - t.log_rho_min) / (t.num_rho - 1), back.log_rho_step);
  expect_same(want, back);
}

TEST(TableWriter, RealTablesRoundTripBitIdentical) {
  EOSKIT_NEED_TABLES("SESAME_iron_2140.txt", "SS08_water.txt", "CMS19_H.txt", "HM80_ice.txt");
  TempDir d;
  const std::string dir = eoskit::test::table_dir();
  for (const char *f : {"SESAME_iron_2140.txt", "SS08_water.txt", "CMS19_H.txt"}) {
    SCOPED_TRACE(f);
    const SesameTable t = read_sesame_table(dir + "/" + f, 0);
    write_sesame_table(d.file(f), t, f);
    expect_same(t, read_sesame_table(d.file(f), t.version_date));
    /* The same defects in the copy (inspection sees the same table). */
    EXPECT_EQ(inspect_sesame_table(t).summary().substr(dir.size() + 1 + std::strlen(f)),
              inspect_sesame_table(read_sesame_table(d.file(f), 0))
                  .summary()
                  .substr(d.file(f).size()));
  }
  const Hm80Table h = read_hm80_table(dir + "/HM80_ice.txt", 0);
  write_hm80_table(d.file("HM80_ice.txt"), h, "HM80_ice");
  expect_same(h, read_hm80_table(d.file("HM80_ice.txt"), h.version_date));
}

/* The error, its status, and no file at the path afterwards. */
template <class F>
void expect_refused(F write, const std::string &path, int status, const std::string &part) {
  try {
    write();
    FAIL() << "no error; expected one containing '" << part << "'";
  } catch (const Error &e) {
    EXPECT_EQ(status, e.status()) << e.what();
    EXPECT_NE(std::string::npos, std::string(e.what()).find(part)) << e.what();
    EXPECT_NE(std::string::npos, std::string(e.what()).find(path)) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(TableWriter, RefusesWhatTheReaderWouldRefuse) {
  TempDir d;
  const std::string p = d.file("bad.txt");
  auto sesame = [&](auto edit, const std::string &part) {
    SesameTable t = awkward_sesame(4, 3);
    edit(t);
    expect_refused([&] { write_sesame_table(p, t, "bad"); }, p, EOS_EINVAL, part);
  };
  sesame([](SesameTable &t) { t.version_date = 2024011; }, "version_date 2024011");
  sesame([](SesameTable &t) { t.version_date = 20241301; }, "YYYYMMDD");
  sesame([](SesameTable &t) { t.num_rho = 1; }, "num_rho = 1");
  sesame([](SesameTable &t) { t.num_T = int(kMaxAxisPoints) + 1; }, "num_T = 100001");
  sesame([](SesameTable &t) { t.rho.pop_back(); }, "rho has 3 values (expected 4");
  sesame([](SesameTable &t) { t.s.push_back(1.); }, "s has 13 values (expected 12");
  sesame([](SesameTable &t) { t.rho[2] = NAN; }, "rho[2] = nan");
  sesame([](SesameTable &t) { t.T[1] = -1.; }, "T[1] = -1 (expected a finite value >= 0)");
  sesame([](SesameTable &t) { t.rho[3] = t.rho[2]; }, "rho[3]");
  sesame([](SesameTable &t) { t.T[2] = 1.; }, "strictly increasing");
  expect_refused([&] { write_sesame_table(p, awkward_sesame(4, 3), "two\nlines"); }, p,
                 EOS_EINVAL, "line break");
  auto hm80 = [&](auto edit, const std::string &part) {
    Hm80Table t = awkward_hm80(4, 3);
    edit(t);
    expect_refused([&] { write_hm80_table(p, t, "bad"); }, p, EOS_EINVAL, part);
  };
  hm80([](Hm80Table &t) { t.num_u = 0; }, "num_u = 0");
  hm80([](Hm80Table &t) { t.T.pop_back(); }, "T has 11 values (expected 12");
  hm80([](Hm80Table &t) { t.log_u_max = INFINITY; }, "log_u_max is not finite");
  hm80([](Hm80Table &t) { t.log_rho_max = t.log_rho_min; }, "log_rho_max is not above");
  hm80([](Hm80Table &t) { t.version_date = 0; }, "version_date 0");
}

TEST(TableWriter, UnwritablePathIsAFileErrorAndLeavesNothing) {
  TempDir d;
  const std::string missing = d.file("no/such/dir/t.txt");
  expect_refused([&] { write_sesame_table(missing, awkward_sesame(3, 3), "x"); }, missing,
                 EOS_EFILE, "cannot create");
  /* A directory in the way: refused, the directory and its content kept. */
  fs::create_directory(d.file("dir"));
  std::ofstream(d.file("dir/keep")) << "x";
  try {
    write_hm80_table(d.file("dir"), awkward_hm80(3, 3), "x");
    FAIL() << "no error";
  } catch (const Error &e) {
    EXPECT_EQ(EOS_EFILE, e.status());
    EXPECT_NE(std::string::npos, std::string(e.what()).find(d.file("dir")));
  }
  EXPECT_TRUE(fs::exists(d.file("dir/keep")));
  /* Nothing else was left in the folder (no temporary file). */
  size_t n = 0;
  for (const auto &e : fs::directory_iterator(d.path())) n += e.path().filename() != "dir";
  EXPECT_EQ(0u, n);
}

}  // namespace
