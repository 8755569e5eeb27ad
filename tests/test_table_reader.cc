/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* Tests of the HM80 and SESAME-style table readers (src/tables): synthetic
 * tables, small and written into a temporary directory, exercise every error
 * path and the index order.  The inspection and the real tables are in
 * test_table_inspect.cc. */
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

}  // namespace
