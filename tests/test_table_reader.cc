/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* Tests of the HM80 and SESAME-style table readers (src/tables).
 *
 * Synthetic tables, small and written into a temporary directory, exercise
 * every error path and the index order; the ten real tables of the mirror
 * (found as tests/tables.sh says: EOSKIT_TABLE_MIRROR, ../shared/eos_tables
 * beside the source tree, or examples/EoSTables) check dimensions, spot values read off the files by hand, and the defects
 * that the mirror's README documents. */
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

using Lines = std::vector<std::string>;

std::string join(const Lines &lines, const char *eol = "\n") {
  std::string out;
  for (const std::string &l : lines) out += l + eol;
  return out;
}

std::string num(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.10e", v);
  return buf;
}

/* Each synthetic data value encodes its column and indices, so a transposed
 * or shifted read cannot go unnoticed; all are exact in binary. */
double sesame_value(int column, int i_rho, int i_T) {
  return (column + 1) * 1e6 + i_rho * 1000.0 + i_T * 10.0 + 0.5;
}
double hm80_value(int part, int i_rho, int i_u) {
  return (part + 1) * 1e6 + i_rho * 1000.0 + i_u * 10.0 + 0.25;
}

const double kRho[] = {0.0, 1.5, 10.0, 100.0, 1000.0, 1e4};
const double kT[] = {0.0, 100.0, 1000.0, 1e4, 1e5, 1e6};

/* 12 header lines (lines 1-12), version (13), counts (14), rho (15), T (16),
 * then one "u P c s" row per line from line 17, T outer and rho inner: the
 * row of (i_rho, i_T) is line 17 + i_T*num_rho + i_rho. */
Lines sesame_lines(int nr = 4, int nt = 3) {
  Lines l;
  for (int i = 1; i <= kSesameHeaderLines; ++i)
    l.push_back("# synthetic SESAME-style header line " + std::to_string(i));
  l.push_back("20220714");
  l.push_back(std::to_string(nr) + " " + std::to_string(nt));
  std::string rho, T;
  for (int i = 0; i < nr; ++i) rho += num(kRho[i]) + " ";
  for (int j = 0; j < nt; ++j) T += num(kT[j]) + " ";
  l.push_back(rho);
  l.push_back(T);
  for (int j = 0; j < nt; ++j)
    for (int i = 0; i < nr; ++i) {
      std::string row;
      for (int q = 0; q < 4; ++q) row += num(sesame_value(q, i, j)) + " ";
      l.push_back(row);
    }
  return l;
}

/* 11 header lines, version (12), grid line (13), P rows (14..13+nr), then
 * T rows; ln rho from -1 to 2 and ln u from 5 to 7 (unit steps for 4 x 3). */
Lines hm80_lines(int nr = 4, int nu = 3) {
  Lines l;
  for (int i = 1; i <= kHm80HeaderLines; ++i)
    l.push_back("# synthetic HM80 header line " + std::to_string(i));
  l.push_back("20230710");
  l.push_back("-1.0 2.0 " + std::to_string(nr) + " 5.0 7.0 " +
              std::to_string(nu));
  for (int part = 0; part < 2; ++part)
    for (int i = 0; i < nr; ++i) {
      std::string row;
      for (int j = 0; j < nu; ++j) row += num(hm80_value(part, i, j)) + " ";
      l.push_back(row);
    }
  return l;
}

/* Replaces token k (0-based) of a 1-based line. */
void set_token(Lines &l, int line, int k, const std::string &tok) {
  std::string &s = l.at(static_cast<size_t>(line - 1));
  std::vector<std::string> toks;
  size_t p = 0;
  while (p < s.size()) {
    while (p < s.size() && s[p] == ' ') ++p;
    const size_t q = s.find(' ', p);
    const size_t e = q == std::string::npos ? s.size() : q;
    if (e > p) toks.push_back(s.substr(p, e - p));
    p = e;
  }
  toks.at(static_cast<size_t>(k)) = tok;
  s.clear();
  for (const std::string &t : toks) s += t + " ";
}

class TableReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "eoskit_ttr_XXXXXX").string();
    ASSERT_NE(mkdtemp(&tmpl[0]), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  std::string write(const std::string &name, const std::string &content) {
    const std::string path = (dir_ / name).string();
    std::ofstream f(path, std::ios::binary);
    f << content;
    return path;
  }

  /* Runs f, which must throw eoskit::Error with this status and a message
   * holding every needle. */
  static void expect_error(const std::function<void()> &f, int status,
                           const std::vector<std::string> &needles) {
    try {
      f();
      ADD_FAILURE() << "no eoskit::Error was thrown";
    } catch (const Error &e) {
      const std::string msg = e.what();
      EXPECT_EQ(e.status(), status) << msg;
      for (const std::string &n : needles)
        EXPECT_NE(msg.find(n), std::string::npos)
            << "message lacks \"" << n << "\": " << msg;
    } catch (const std::exception &e) {
      ADD_FAILURE() << "wrong exception type: " << e.what();
    }
  }

  /* A SESAME file that must fail to parse at the given line. */
  void expect_sesame_error(const std::string &content, int status, long line,
                           std::vector<std::string> needles,
                           long expected_version = 20220714) {
    const std::string path = write("bad_" + std::to_string(++n_) + ".txt",
                                   content);
    needles.push_back(path);
    if (line > 0) needles.push_back("line " + std::to_string(line));
    expect_error([&] { read_sesame_table(path, expected_version); }, status,
                 needles);
  }
  void expect_hm80_error(const std::string &content, int status, long line,
                         std::vector<std::string> needles,
                         long expected_version = 20230710) {
    const std::string path = write("bad_" + std::to_string(++n_) + ".txt",
                                   content);
    needles.push_back(path);
    if (line > 0) needles.push_back("line " + std::to_string(line));
    expect_error([&] { read_hm80_table(path, expected_version); }, status,
                 needles);
  }

  fs::path dir_;
  int n_ = 0;
};

/* ---------------------------------------------------------------------- */
/* SESAME-style: correct reads. */

TEST_F(TableReaderTest, SesameRoundTripKeepsValuesAndRhoOuterOrder) {
  const std::string path = write("ok.txt", join(sesame_lines(4, 3)));
  const SesameTable t = read_sesame_table(path, 20220714);
  EXPECT_EQ(t.path, path);
  EXPECT_EQ(t.version_date, 20220714);
  ASSERT_EQ(t.num_rho, 4);
  ASSERT_EQ(t.num_T, 3);
  ASSERT_EQ(t.rho.size(), 4u);
  ASSERT_EQ(t.T.size(), 3u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(t.rho[i], kRho[i]);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(t.T[j], kT[j]);
  const std::vector<double> *cols[4] = {&t.u, &t.P, &t.c, &t.s};
  for (int q = 0; q < 4; ++q) {
    ASSERT_EQ(cols[q]->size(), 12u);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 3; ++j)
        EXPECT_EQ((*cols[q])[i * 3 + j], sesame_value(q, i, j))
            << "column " << q << " i_rho " << i << " i_T " << j;
  }
  EXPECT_TRUE(inspect_sesame_table(t).clean());
}

/* Every value is the very double std::from_chars gives for its token
 * (correctly rounded), for the spellings the tables use and for the edge
 * cases of fast decimal conversion (19-20 digits, 2^53 + 1, |exponent|
 * 22-23, subnormals, the largest double). */
TEST_F(TableReaderTest, NumbersReadExactlyAsFromChars) {
  std::mt19937_64 rng(20261215);
  std::vector<std::string> toks = {
      "0",      "-0",       "0.0",        "-0.000",       "1",          "5.",
      ".5",     "-.25",     "1e22",       "1e23",         "1e-22",      "1e-23",
      "9007199254740992",   "9007199254740993",           "1234567890123456789",
      "12345678901234567890", "0.1",      "0.30000000000000004",      "1.7976931348623157e308",
      "4.9e-324", "2.2250738585072014e-308", "123456789e-30", "1E5",   "1e+05",
      "3.14159265358979323846", "-7.7e-7", "1.59775620e+40", "000012.5000", "1e0"};
  const char *fmts[] = {"%.9e", "%.17g", "%.3f", "%g", "%.15e", "%.8E", "%.0f", "%.6e"};
  while (toks.size() < 4000) {
    std::uniform_real_distribution<double> mant(-10, 10);
    std::uniform_int_distribution<int> ex(-40, 40), f(0, 7);
    const double v = mant(rng) * std::pow(10., ex(rng));
    char b[64];
    std::snprintf(b, sizeof b, fmts[f(rng)], v);
    toks.push_back(b);
  }
  const int nr = 40, nt = 25;
  std::string text;
  for (int k = 0; k < kSesameHeaderLines; ++k) text += "# header\n";
  text += "20220714\n" + std::to_string(nr) + " " + std::to_string(nt) + "\n";
  for (int i = 0; i < nr; ++i) text += std::to_string(i + 1) + " ";
  text += "\n";
  for (int j = 0; j < nt; ++j) text += std::to_string(10 * j + 1) + " ";
  text += "\n";
  for (size_t k = 0; k < toks.size(); ++k) text += toks[k] + (k % 4 == 3 ? "\n" : " ");
  const SesameTable t = read_sesame_table(write("numbers.txt", text), 20220714);
  const std::vector<double> *cols[4] = {&t.u, &t.P, &t.c, &t.s};
  int checked = 0;
  for (size_t k = 0; k < toks.size(); ++k) {
    const size_t row = k / 4, i_T = row / nr, i_rho = row % nr;
    double want = 0;
    const auto r = std::from_chars(toks[k].data(), toks[k].data() + toks[k].size(), want);
    ASSERT_TRUE(r.ec == std::errc() && r.ptr == toks[k].data() + toks[k].size()) << toks[k];
    const double got = (*cols[k % 4])[i_rho * nt + i_T];
    EXPECT_EQ(std::memcmp(&got, &want, sizeof got), 0)
        << "'" << toks[k] << "': got " << got << ", from_chars " << want;
    ++checked;
  }
  EXPECT_EQ(checked, 4000);
}

TEST_F(TableReaderTest, SesameVersionZeroAcceptsAnyVersion) {
  Lines l = sesame_lines();
  l[12] = "19991231";
  const std::string path = write("v.txt", join(l));
  EXPECT_EQ(read_sesame_table(path, 0).version_date, 19991231);
}

TEST_F(TableReaderTest, SesameLayoutIsFreeFormLikeSwiftsFscanf) {
  /* Reflowed lines, CRLF, tabs, blank lines and '+' signs are all only
   * whitespace and number spelling: the values must not change. */
  Lines l = sesame_lines(4, 3);
  Lines m(l.begin(), l.begin() + 12);
  m.push_back("\t+20220714\t");
  m.push_back("");
  m.push_back("4");
  m.push_back("3");
  /* Every token of the axes and data, 7 to a line, alternating separators
   * and every third one with an explicit '+'. */
  std::string line;
  int count = 0;
  for (size_t k = 14; k < l.size(); ++k) {
    size_t p = 0;
    const std::string &s = l[k];
    while (p < s.size()) {
      while (p < s.size() && s[p] == ' ') ++p;
      size_t e = s.find(' ', p);
      if (e == std::string::npos) e = s.size();
      if (e > p) {
        std::string tok = s.substr(p, e - p);
        if (count % 3 == 0 && tok[0] != '-') tok = "+" + tok;
        line += tok + ((count % 2) ? "\t" : "  ");
        if (++count % 7 == 0) {
          m.push_back(line);
          line.clear();
        }
      }
      p = e;
    }
  }
  m.push_back(line);
  const std::string path = write("free.txt", join(m, "\r\n"));
  const SesameTable t = read_sesame_table(path, 20220714);
  ASSERT_EQ(t.u.size(), 12u);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(t.u[i * 3 + j], sesame_value(0, i, j));
      EXPECT_EQ(t.s[i * 3 + j], sesame_value(3, i, j));
    }
}

TEST_F(TableReaderTest, SesameKeepsNonFiniteDataAndInspectCountsIt) {
  Lines l = sesame_lines(4, 3);
  set_token(l, 17 + 2 * 4 + 1, 0, "inf");    /* u at i_rho=1, i_T=2 */
  set_token(l, 17 + 0 * 4 + 2, 1, "nan");    /* P at i_rho=2, i_T=0 */
  set_token(l, 17 + 1 * 4 + 3, 2, "1e400");  /* c at i_rho=3, i_T=1 */
  set_token(l, 17 + 1 * 4 + 0, 3, "1e-400"); /* s at i_rho=0, i_T=1 */
  const std::string path = write("nonfinite.txt", join(l));
  const SesameTable t = read_sesame_table(path, 20220714);
  EXPECT_TRUE(std::isinf(t.u[1 * 3 + 2]) && t.u[1 * 3 + 2] > 0);
  EXPECT_TRUE(std::isnan(t.P[2 * 3 + 0]));
  EXPECT_TRUE(std::isinf(t.c[3 * 3 + 1]) && t.c[3 * 3 + 1] > 0);
  EXPECT_EQ(t.s[0 * 3 + 1], 0.0);
  const TableDefects d = inspect_sesame_table(t);
  EXPECT_EQ(d.non_finite.count, 3);
  EXPECT_EQ(d.non_finite.i_rho, 1);
  EXPECT_EQ(d.non_finite.i_T, 2);
  EXPECT_EQ(d.s_non_positive.count, 1);
  EXPECT_FALSE(d.clean());
  EXPECT_NE(d.summary().find("non-finite"), std::string::npos);
}

/* ---------------------------------------------------------------------- */
/* SESAME-style: every error path. */

TEST_F(TableReaderTest, MissingFileIsEFILE) {
  const std::string path = (dir_ / "does_not_exist.txt").string();
  expect_error([&] { read_sesame_table(path, 0); }, EOS_EFILE,
               {path, "cannot open"});
  expect_error([&] { read_hm80_table(path, 0); }, EOS_EFILE,
               {path, "cannot open"});
}

TEST_F(TableReaderTest, DirectoryIsEFILE) {
  const std::string path = dir_.string();
  expect_error([&] { read_sesame_table(path, 0); }, EOS_EFILE, {path, "cannot read"});
  expect_error([&] { read_hm80_table(path, 0); }, EOS_EFILE, {path, "cannot read"});
}

/* A pipe has no size: the reader takes it in growing steps.  The content
 * (padded with blank space past the first 64 KiB step) must read exactly as
 * the same bytes from a regular file, and an error must still name its
 * line. */
TEST_F(TableReaderTest, PipeReadsLikeAFile) {
  Lines l = sesame_lines(4, 3);
  l[15] += std::string(150000, ' ');
  const std::string content = join(l);
  const std::string path = write("ok.txt", content);
  const SesameTable want = read_sesame_table(path, 20220714);
  auto through_fifo = [&](const std::string &text) {
    const std::string fifo = (dir_ / ("fifo" + std::to_string(++n_))).string();
    EXPECT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    std::thread writer([&] { std::ofstream(fifo, std::ios::binary) << text; });
    struct Join {
      std::thread &t;
      ~Join() { t.join(); }
    } join_writer{writer};
    return read_sesame_table(fifo, 20220714);
  };
  const SesameTable got = through_fifo(content);
  EXPECT_EQ(got.rho, want.rho);
  EXPECT_EQ(got.T, want.T);
  EXPECT_EQ(got.u, want.u);
  EXPECT_EQ(got.P, want.P);
  EXPECT_EQ(got.c, want.c);
  EXPECT_EQ(got.s, want.s);
  Lines bad = l;
  set_token(bad, 18, 2, "x1.0");
  expect_error([&] { through_fifo(join(bad)); }, EOS_EPARSE,
               {"line 18", "'x1.0'", "a sound speed c"});
}

TEST_F(TableReaderTest, BadExpectedVersionArgumentIsEINVAL) {
  const std::string path = write("ok.txt", join(sesame_lines()));
  expect_error([&] { read_sesame_table(path, -5); }, EOS_EINVAL,
               {path, "expected_version_date"});
  expect_error([&] { read_hm80_table(path, 123); }, EOS_EINVAL, {path});
}

TEST_F(TableReaderTest, EmptyFileHasTooFewHeaderLines) {
  expect_sesame_error("", EOS_EPARSE, 1, {"too few header lines", "0 line"});
}

TEST_F(TableReaderTest, TooFewHeaderLines) {
  Lines l = sesame_lines();
  l.resize(5);
  expect_sesame_error(join(l), EOS_EPARSE, 5,
                      {"too few header lines", "5 line(s)", "expected 12"});
  l.resize(3);
  expect_sesame_error(join(l) + "# unterminated", EOS_EPARSE, 4,
                      {"too few header lines", "4 line(s)"});
}

TEST_F(TableReaderTest, HeaderLineWithoutHash) {
  Lines l = sesame_lines();
  l[6] = "not a comment";
  expect_sesame_error(join(l), EOS_EPARSE, 7,
                      {"header line 7 of 12", "'#'", "'not a comment'"});
  l[6] = "";
  expect_sesame_error(join(l), EOS_EPARSE, 7, {"an empty line"});
}

TEST_F(TableReaderTest, ExtraHeaderLine) {
  Lines l = sesame_lines();
  l.insert(l.begin() + 3, "# one header line too many");
  expect_sesame_error(join(l), EOS_EPARSE, 13,
                      {"version_date", "'#' header line", "exactly 12"});
}

TEST_F(TableReaderTest, MissingVersionDate) {
  Lines l = sesame_lines();
  l.resize(12);
  expect_sesame_error(join(l), EOS_EPARSE, 12,
                      {"end of file", "version_date"});
}

TEST_F(TableReaderTest, NonNumericVersionDate) {
  Lines l = sesame_lines();
  l[12] = "2022-07-14";
  expect_sesame_error(join(l), EOS_EPARSE, 13,
                      {"version_date", "'2022-07-14'"});
  l[12] = "nan";
  expect_sesame_error(join(l), EOS_EPARSE, 13, {"version_date", "'nan'"});
}

TEST_F(TableReaderTest, MalformedVersionDate) {
  Lines l = sesame_lines();
  for (const char *bad : {"2022071", "202207145", "20221314", "20220700"}) {
    SCOPED_TRACE(bad);
    l[12] = bad;
    expect_sesame_error(join(l), EOS_EPARSE, 13,
                        {"YYYYMMDD", std::string("'") + bad + "'"});
  }
}

TEST_F(TableReaderTest, VersionMismatchIsEVERSION) {
  expect_sesame_error(join(sesame_lines()), EOS_EVERSION, 13,
                      {"20220714", "20230101", "get_eos_tables.sh",
                       "examples/EoSTables/get_eos_tables.sh"},
                      20230101);
}

TEST_F(TableReaderTest, BadCounts) {
  struct Case {
    const char *counts;
    const char *needle;
  };
  const Case cases[] = {
      {"0 3", "num_rho = 0"},
      {"-4 3", "num_rho = -4"},
      {"1 3", "num_rho = 1"},
      {"4 -1", "num_T = -1"},
      {"100001 3", "num_rho = 100001"},
      {"4 1000000000", "num_T = 1000000000"},
      {"4.0 3", "'4.0'"},
      {"4 3e0", "'3e0'"},
      {"four 3", "'four'"},
      {"99999999999999999999 3", "out of range"},
  };
  for (const Case &c : cases) {
    SCOPED_TRACE(c.counts);
    Lines l = sesame_lines();
    l[13] = c.counts;
    expect_sesame_error(join(l), EOS_EPARSE, 14, {c.needle, "num_"});
  }
}

TEST_F(TableReaderTest, NonNumericTokenIsQuoted) {
  Lines l = sesame_lines();
  set_token(l, 17 + 5, 1, "1.0e+0x");
  expect_sesame_error(join(l), EOS_EPARSE, 22,
                      {"'1.0e+0x'", "non-numeric", "pressure"});
  l = sesame_lines();
  set_token(l, 15, 2, "10kg");
  expect_sesame_error(join(l), EOS_EPARSE, 15, {"'10kg'", "rho"});
  l = sesame_lines();
  set_token(l, 26, 3, "1,5");
  expect_sesame_error(join(l), EOS_EPARSE, 26, {"'1,5'", "entropy"});
}

TEST_F(TableReaderTest, BinaryGarbageIsQuotedSafely) {
  Lines l = sesame_lines();
  set_token(l, 20, 0, std::string("\x01\x02", 2) + std::string(1, '\0') +
                          std::string(60, 'z'));
  const std::string content = join(l);
  const std::string path = write("garbage.txt", content);
  try {
    read_sesame_table(path, 0);
    ADD_FAILURE() << "no error";
  } catch (const Error &e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.status(), EOS_EPARSE);
    EXPECT_NE(msg.find("\\x01\\x02\\x00"), std::string::npos) << msg;
    EXPECT_NE(msg.find("line 20"), std::string::npos) << msg;
    EXPECT_NE(msg.find("...'"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\0'), std::string::npos);
  }
}

TEST_F(TableReaderTest, NonFiniteAxisIsAnError) {
  Lines l = sesame_lines();
  set_token(l, 15, 1, "nan");
  expect_sesame_error(join(l), EOS_EPARSE, 15, {"rho[1]", "finite"});
  l = sesame_lines();
  set_token(l, 16, 2, "inf");
  expect_sesame_error(join(l), EOS_EPARSE, 16, {"T[2]", "finite"});
  l = sesame_lines();
  set_token(l, 16, 2, "1e999");
  expect_sesame_error(join(l), EOS_EPARSE, 16, {"T[2]", "finite"});
}

TEST_F(TableReaderTest, NegativeAxisIsAnError) {
  Lines l = sesame_lines();
  set_token(l, 15, 0, "-1.0");
  expect_sesame_error(join(l), EOS_EPARSE, 15, {"rho[0]", "non-negative"});
}

TEST_F(TableReaderTest, NonMonotonicAxisNamesTheIndex) {
  Lines l = sesame_lines();
  set_token(l, 15, 2, "1.0");
  expect_sesame_error(join(l), EOS_EPARSE, 15,
                      {"rho axis is not strictly increasing at index 2",
                       "rho[2] = 1", "rho[1] = 1.5"});
  l = sesame_lines();
  set_token(l, 16, 2, "100");
  expect_sesame_error(join(l), EOS_EPARSE, 16,
                      {"T axis is not strictly increasing at index 2"});
}

TEST_F(TableReaderTest, TruncatedDataSaysExpectedAndRead) {
  Lines l = sesame_lines(4, 3);
  l.pop_back();
  expect_sesame_error(join(l), EOS_EPARSE, 27,
                      {"end of file", "after 44 of the 48 data values",
                       "num_rho*num_T = 12"});
  l = sesame_lines(4, 3);
  l[27] = num(sesame_value(0, 3, 2)) + " " + num(sesame_value(1, 3, 2));
  expect_sesame_error(join(l), EOS_EPARSE, 28,
                      {"after 46 of the 48", "i_rho = 3, i_T = 2"});
}

TEST_F(TableReaderTest, TruncatedAxis) {
  Lines l = sesame_lines(4, 3);
  l.resize(15);
  l[14] = num(kRho[0]) + " " + num(kRho[1]);
  expect_sesame_error(join(l), EOS_EPARSE, 15,
                      {"after 2 of the 4 values of the rho axis"});
}

TEST_F(TableReaderTest, HugeCountsWithShortFileFailWithoutAllocating) {
  /* 1000 x 1000 axes are present, but only 10 data rows: the reader must
   * report truncation, not try to allocate for four million values. */
  const Lines base = sesame_lines();
  Lines l(base.begin(), base.begin() + 13);
  l.push_back("1000 1000");
  std::string axis;
  for (int i = 0; i < 1000; ++i) axis += num(1.0 + i) + " ";
  l.push_back(axis);
  l.push_back(axis);
  for (int r = 0; r < 10; ++r) l.push_back("1 2 3 4");
  expect_sesame_error(join(l), EOS_EPARSE, 26,
                      {"after 40 of the 4000000 data values"});
}

TEST_F(TableReaderTest, TrailingNumericDataIsAnError) {
  Lines l = sesame_lines(4, 3);
  l.push_back("");
  l.push_back("1.0");
  expect_sesame_error(join(l), EOS_EPARSE, 30,
                      {"trailing extra numeric data", "'1.0'", "48"});
}

TEST_F(TableReaderTest, TrailingTextIsAnError) {
  Lines l = sesame_lines(4, 3);
  l.push_back("# end");
  expect_sesame_error(join(l), EOS_EPARSE, 29,
                      {"unexpected trailing text", "'#'"});
}

TEST_F(TableReaderTest, SesameFileReadAsHm80FailsOnItsTwelfthHeaderLine) {
  expect_hm80_error(join(sesame_lines()), EOS_EPARSE, 12,
                    {"'#' header line", "exactly 11"}, 0);
}

/* ---------------------------------------------------------------------- */
/* HM80. */

TEST_F(TableReaderTest, Hm80RoundTripAndGridStepAsSwift) {
  const std::string path = write("hm80.txt", join(hm80_lines(4, 3)));
  const Hm80Table t = read_hm80_table(path, 20230710);
  EXPECT_EQ(t.path, path);
  EXPECT_EQ(t.version_date, 20230710);
  ASSERT_EQ(t.num_rho, 4);
  ASSERT_EQ(t.num_u, 3);
  EXPECT_EQ(t.log_rho_min, -1.0);
  EXPECT_EQ(t.log_rho_max, 2.0);
  EXPECT_EQ(t.log_u_min, 5.0);
  EXPECT_EQ(t.log_u_max, 7.0);
  /* Endpoints included: (max - min) / (num - 1). */
  EXPECT_EQ(t.log_rho_step, 1.0);
  EXPECT_EQ(t.log_u_step, 1.0);
  ASSERT_EQ(t.P.size(), 12u);
  ASSERT_EQ(t.T.size(), 12u);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(t.P[i * 3 + j], hm80_value(0, i, j));
      EXPECT_EQ(t.T[i * 3 + j], hm80_value(1, i, j));
    }
  EXPECT_TRUE(inspect_hm80_table(t).clean());
}

TEST_F(TableReaderTest, Hm80HeaderErrors) {
  Lines l = hm80_lines();
  l.resize(8);
  expect_hm80_error(join(l), EOS_EPARSE, 8,
                    {"too few header lines", "expected 11"});
  l = hm80_lines();
  l[11] = "2023O710";
  expect_hm80_error(join(l), EOS_EPARSE, 12, {"'2023O710'", "version_date"});
  expect_hm80_error(join(hm80_lines()), EOS_EVERSION, 12,
                    {"20230710", "20201003", "get_eos_tables.sh"}, 20201003);
}

TEST_F(TableReaderTest, Hm80GridLineErrors) {
  struct Case {
    const char *grid;
    const char *needle;
  };
  const Case cases[] = {
      {"2.0 -1.0 4 5.0 7.0 3", "expected log_rho_min < log_rho_max"},
      {"2.0 2.0 4 5.0 7.0 3", "expected log_rho_min < log_rho_max"},
      {"-1.0 2.0 4 7.0 5.0 3", "expected log_u_min < log_u_max"},
      {"nan 2.0 4 5.0 7.0 3", "log_rho_min is 'nan'"},
      {"-1.0 2.0 4 5.0 inf 3", "log_u_max is 'inf'"},
      {"-1.0 2.0 4 5.0 7.0 1", "num_u = 1"},
      {"-1.0 2.0 0 5.0 7.0 3", "num_rho = 0"},
      {"-1.0 2.0 4.5 5.0 7.0 3", "'4.5'"},
      {"-1.0 two 4 5.0 7.0 3", "'two'"},
  };
  for (const Case &c : cases) {
    SCOPED_TRACE(c.grid);
    Lines l = hm80_lines();
    l[12] = c.grid;
    expect_hm80_error(join(l), EOS_EPARSE, 13, {c.needle});
  }
}

TEST_F(TableReaderTest, Hm80DataErrors) {
  Lines l = hm80_lines(4, 3);
  l.pop_back();
  expect_hm80_error(join(l), EOS_EPARSE, 20,
                    {"end of file", "after 21 of the 24 data values",
                     "num_rho*num_u = 12"});
  l = hm80_lines(4, 3);
  l.resize(15);
  expect_hm80_error(join(l), EOS_EPARSE, 15, {"after 6 of the 24"});
  l = hm80_lines(4, 3);
  set_token(l, 16, 1, "12..5");
  expect_hm80_error(join(l), EOS_EPARSE, 16, {"'12..5'", "pressure"});
  l = hm80_lines(4, 3);
  set_token(l, 19, 2, "hot");
  expect_hm80_error(join(l), EOS_EPARSE, 19, {"'hot'", "temperature"});
  l = hm80_lines(4, 3);
  l.push_back("3.0 4.0");
  expect_hm80_error(join(l), EOS_EPARSE, 22,
                    {"trailing extra numeric data", "'3.0'", "24"});
}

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
