/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: planetary tables that cannot be used are refused, with a
 * message naming the file and what is wrong, and nothing replaces them:
 *  - an explicit EoS:planetary_*_table_file that is missing, a directory,
 *    a device, a FIFO or a symlink loop (no fallback to the standard table
 *    of --tables, no read that could block);
 *  - tables that parse but could not answer (no finite or no positive
 *    data for a function, a grid beyond the float range);
 *  - a large file is refused by its header and size before its body is
 *    read. */
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "eos.h"
#include "equation_of_state.h"
#include "eos/error.hpp"
#include "tables/table_reader.hpp"
#include "test_util.hpp"

using eoskit::test::ideal_gas_sesame_text;
using eoskit::test::init_from_yaml;
using eoskit::test::smooth_hm80_text;
using eoskit::test::TempDir;

namespace {

class TableRefusals : public eoskit::test::CleanEos {
 protected:
  void SetUp() override {
    CleanEos::SetUp();
    /* A read that blocks or streams forever fails the test instead of
     * hanging it. */
    alarm(120);
  }
  void TearDown() override {
    alarm(0);
    CleanEos::TearDown();
  }
};

void write_file(const std::string &path, const std::string &text) {
  std::ofstream(path, std::ios::binary) << text;
}

int init_one(const std::string &yaml, int id, const std::string &dir = "") {
  return init_from_yaml(yaml, &id, 1, dir.empty() ? nullptr : dir.c_str());
}

std::string contains(const std::string &msg, const std::string &part) {
  return msg.find(part) != std::string::npos ? "" : "'" + part + "' not in: " + msg;
}

/* ---------------------------------------- explicit paths (issue 11.5) -- */

/* The standard table is in the folder; an explicit key naming something
 * unusable must be refused, never replaced by it. */
TEST_F(TableRefusals, ExplicitTablePathIsUsedOrRefusedNeverReplaced) {
  TempDir d;
  write_file(d.file("SESAME_iron_2140.txt"), ideal_gas_sesame_text(20220714));
  ASSERT_EQ(init_one("EoS: {}\n", 300, d.path()), EOS_SUCCESS) << eos_last_error_message();
  eos_clean();
  ASSERT_EQ(mkfifo(d.file("fifo").c_str(), 0600), 0);
  ASSERT_EQ(symlink(d.file("loop_b").c_str(), d.file("loop_a").c_str()), 0);
  ASSERT_EQ(symlink(d.file("loop_a").c_str(), d.file("loop_b").c_str()), 0);
  struct Case {
    std::string path, why;
  };
  const Case cases[] = {{d.file("missing.txt"), "No such file or directory"},
                        {d.path(), "directory"},
                        {"/dev/zero", "character device"},
                        {d.file("fifo"), "FIFO"},
                        {d.file("loop_a"), "Too many levels of symbolic links"}};
  for (const Case &c : cases) {
    EXPECT_EQ(init_one("EoS:\n  planetary_SESAME_iron_table_file: " + c.path + "\n", 300,
                       d.path()),
              EOS_EFILE)
        << c.path;
    const std::string msg = eos_last_error_message();
    EXPECT_EQ(contains(msg, "EoS:planetary_SESAME_iron_table_file = '" + c.path + "'"), "");
    EXPECT_EQ(contains(msg, c.why), "");
    EXPECT_FALSE(eos_is_initialised());
    eos_clean();
  }
}

/* The standard file of --tables that is not a regular file says why. */
TEST_F(TableRefusals, StandardPathThatIsNotAFileSaysWhy) {
  TempDir d;
  ASSERT_EQ(mkfifo(d.file("SESAME_iron_2140.txt").c_str(), 0600), 0);
  EXPECT_EQ(init_one("EoS: {}\n", 300, d.path()), EOS_EFILE);
  const std::string msg = eos_last_error_message();
  EXPECT_EQ(contains(msg, d.file("SESAME_iron_2140.txt")), "");
  EXPECT_EQ(contains(msg, "FIFO"), "");
}

/* -------------------------- tables that load but cannot answer (11.6) -- */

struct Unanswerable {
  const char *what;
  std::string text;
  const char *expected; /* part of the message */
};

TEST_F(TableRefusals, SesameTablesWithoutUsableDataAreRefused) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using Entry = std::array<double, 4>; /* u, P, c, s */
  auto table = [](auto edit) { return ideal_gas_sesame_text(20240101, edit); };
  const Unanswerable cases[] = {
      {"all u inf", table([&](size_t, size_t, Entry &v) { v[0] = inf; }), "no finite u"},
      {"all u 0", table([](size_t, size_t, Entry &v) { v[0] = 0; }), "no positive u"},
      {"one row of u inf", table([&](size_t i, size_t, Entry &v) { v[0] = i == 3 ? inf : v[0]; }),
       "no finite u"},
      {"all P NaN", table([&](size_t, size_t, Entry &v) { v[1] = nan; }), "no finite P"},
      {"all P <= 0", table([](size_t, size_t, Entry &v) { v[1] = -v[1]; }), "no positive P"},
      {"all c 0", table([](size_t, size_t, Entry &v) { v[2] = 0; }), "no positive c"},
      {"all s NaN", table([&](size_t, size_t, Entry &v) { v[3] = nan; }), "no finite s"},
  };
  TempDir d;
  for (const Unanswerable &c : cases) {
    write_file(d.file("t.txt"), c.text);
    EXPECT_EQ(init_one("EoS:\n  planetary_custom_0_table_file: " + d.file("t.txt") + "\n", 900),
              EOS_EPARSE)
        << c.what;
    const std::string msg = eos_last_error_message();
    EXPECT_EQ(contains(msg, d.file("t.txt")), "") << c.what;
    EXPECT_EQ(contains(msg, c.expected), "") << c.what;
    eos_clean();
  }
  /* The same table with usable data loads and answers. */
  write_file(d.file("t.txt"), ideal_gas_sesame_text(20240101));
  ASSERT_EQ(init_one("EoS:\n  planetary_custom_0_table_file: " + d.file("t.txt") + "\n", 900),
            EOS_SUCCESS)
      << eos_last_error_message();
  const float s = gas_entropy_from_internal_energy(1.f, 1e6f, eos_planetary_id_custom_0);
  EXPECT_TRUE(std::isfinite(s));
  EXPECT_GT(gas_temperature_from_internal_energy(1.f, 1e6f, eos_planetary_id_custom_0), 0.f);
}

TEST_F(TableRefusals, Hm80GridBeyondTheFloatRangeIsRefused) {
  TempDir d;
  const std::string yaml = "EoS:\n  planetary_HM80_rock_table_file: " + d.file("h.txt") + "\n";
  const std::string cases[] = {smooth_hm80_text(20230710, -800, 800, 9, 20),
                               smooth_hm80_text(20230710, -5, 5, 9, 800),
                               smooth_hm80_text(20230710, -800, -700, 9, 20)};
  for (const std::string &text : cases) {
    write_file(d.file("h.txt"), text);
    EXPECT_EQ(init_one(yaml, 202), EOS_EPARSE);
    const std::string msg = eos_last_error_message();
    EXPECT_EQ(contains(msg, d.file("h.txt")), "");
    EXPECT_EQ(contains(msg, "float range"), "");
    eos_clean();
  }
  write_file(d.file("h.txt"), smooth_hm80_text(20230710, -5, 5, 9, 20));
  ASSERT_EQ(init_one(yaml, 202), EOS_SUCCESS) << eos_last_error_message();
  EXPECT_TRUE(std::isfinite(gas_entropy_from_internal_energy(1.f, 1e6f, eos_planetary_id_HM80_rock)));
}

/* --------------------------------------- large files (issue 11.12) ---- */

long peak_rss_kb() {
  struct rusage r;
  getrusage(RUSAGE_SELF, &r);
  return r.ru_maxrss;
}

/* A valid header for a 12 x 10 table followed by 300 MB (sparse, so the
 * test writes nothing): refused by its size before the body is read, so
 * the process does not grow by the file's size. */
TEST_F(TableRefusals, LargeFileIsRefusedBeforeItsBodyIsRead) {
  TempDir d;
  const std::string path = d.file("big.txt");
  write_file(path, ideal_gas_sesame_text(20240101));
  ASSERT_EQ(truncate(path.c_str(), 300L << 20), 0);
  const long rss0 = peak_rss_kb();
  try {
    eoskit::tables::read_sesame_table(path, 0);
    ADD_FAILURE() << "a 300 MB file was accepted";
  } catch (const eoskit::Error &e) {
    EXPECT_EQ(e.status(), EOS_EPARSE);
    EXPECT_EQ(contains(e.what(), path), "");
    EXPECT_EQ(contains(e.what(), "314572800 bytes"), "");
    EXPECT_EQ(contains(e.what(), "num_rho = 12 and num_T = 10"), "");
  }
  EXPECT_LT(peak_rss_kb() - rss0, 64 * 1024) << "kB of peak RSS added";
  /* No header at all: refused from the first bytes (here a 300 MB file of
   * NUL bytes, and /dev/zero, which never ends). */
  write_file(path, "");
  ASSERT_EQ(truncate(path.c_str(), 300L << 20), 0);
  for (const std::string &p : {path, std::string("/dev/zero")}) {
    try {
      eoskit::tables::read_hm80_table(p, 0);
      ADD_FAILURE() << p << " was accepted";
    } catch (const eoskit::Error &e) {
      EXPECT_EQ(e.status(), EOS_EPARSE) << e.what();
      EXPECT_EQ(contains(e.what(), "'#'"), "") << p;
    }
  }
  EXPECT_LT(peak_rss_kb() - rss0, 64 * 1024) << "kB of peak RSS added";
}

/* A header whose grid needs more than the first MiB is refused as such. */
TEST_F(TableRefusals, HeaderBeyondTheFirstMegabyteIsRefused) {
  TempDir d;
  const std::string path = d.file("long.txt");
  write_file(path, "# " + std::string(3 << 20, 'x') + "\n" + ideal_gas_sesame_text(20240101));
  try {
    eoskit::tables::read_sesame_table(path, 0);
    ADD_FAILURE() << "accepted";
  } catch (const eoskit::Error &e) {
    EXPECT_EQ(e.status(), EOS_EPARSE);
    EXPECT_EQ(contains(e.what(), "no complete header in the first 1048576 bytes"), "");
  }
}

}  // namespace
