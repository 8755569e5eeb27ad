/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: small shared helpers. */
#ifndef EOSKIT_TEST_UTIL_HPP
#define EOSKIT_TEST_UTIL_HPP

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>
#include <string>
#include <dirent.h>
#include <initializer_list>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "eos.h"

namespace eoskit::test {

/* Float precision: the kernels work in float, so tolerances are counted in
 * units of FLT_EPSILON (1.19e-7), one per rounded operation. */
constexpr double flt_eps = 1.1920929e-7;

inline double rel_err(double got, double want) {
  if (got == want) return 0.;
  return std::fabs(got - want) / std::fmax(std::fabs(want), 1e-300);
}

/* The folder of the real EoS tables, by the rule of tests/tables.sh:
 * $EOSKIT_TABLE_MIRROR, else ../shared/eos_tables beside the source tree,
 * else the source tree's examples/EoSTables once get_eos_tables.sh has put a
 * table there; "" when none. */
inline std::string table_dir() {
  const char *e = std::getenv("EOSKIT_TABLE_MIRROR");
  if (e && *e) return e;
#ifdef EOSKIT_SOURCE_DIR
  const std::string top = EOSKIT_SOURCE_DIR;
#else
  /* This file is <top>/tests/test_util.hpp. */
  std::string top = __FILE__;
  for (int up = 0; up < 2; ++up) {
    const size_t slash = top.find_last_of('/');
    top.erase(slash == std::string::npos ? 0 : slash);
  }
  if (top.empty()) top = ".";
#endif
  struct stat st;
  const std::string mirror = top + "/../shared/eos_tables";
  if (::stat(mirror.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) return mirror;
  const std::string fetched = top + "/examples/EoSTables";
  if (DIR *d = ::opendir(fetched.c_str())) {
    bool any = false;
    while (const dirent *f = ::readdir(d)) {
      const std::string n = f->d_name;
      any = any || (n.size() > 4 && n.compare(n.size() - 4, 4, ".txt") == 0);
    }
    ::closedir(d);
    if (any) return fetched;
  }
  return "";
}

/* Why the real tables `files` cannot be used ("" when they all can). */
inline std::string missing_tables(std::initializer_list<const char *> files) {
  const std::string dir = table_dir();
  if (dir.empty())
    return "no EoS tables (set EOSKIT_TABLE_MIRROR=DIR, or fetch them: "
           "examples/EoSTables/get_eos_tables.sh)";
  std::string missing;
  struct stat st;
  for (const char *f : files)
    if (::stat((dir + "/" + f).c_str(), &st) != 0) missing += std::string(" ") + f;
  if (missing.empty()) return "";
  return "not in the table folder " + dir + ":" + missing +
         " (fetch them: examples/EoSTables/get_eos_tables.sh --only" + missing + ")";
}

/* EOSKIT_REQUIRE_TABLES=1 (set by CI, where the mirror is): a missing table
 * fails the test instead of skipping it. */
inline bool tables_required() {
  const char *e = std::getenv("EOSKIT_REQUIRE_TABLES");
  return e && std::string(e) == "1";
}

}  // namespace eoskit::test

/* First statement of a real-table test (or of its fixture's SetUp): skips
 * it, naming what is missing, unless the table folder holds every file
 * given (none: just a folder); with EOSKIT_REQUIRE_TABLES=1 it fails. */
#define EOSKIT_NEED_TABLES(...)                                                     \
  do {                                                                              \
    const std::string eoskit_missing_ = eoskit::test::missing_tables({__VA_ARGS__}); \
    if (!eoskit_missing_.empty()) {                                                 \
      if (eoskit::test::tables_required())                                          \
        FAIL() << eoskit_missing_ << " (EOSKIT_REQUIRE_TABLES=1)";                  \
      GTEST_SKIP() << eoskit_missing_;                                              \
    }                                                                               \
  } while (0)

namespace eoskit::test {

/* A temporary file holding `text`, removed when the object goes. */
class TempFile {
 public:
  explicit TempFile(const std::string &text, const std::string &suffix = ".yml") {
    char tmpl[] = "/tmp/eoskit-test-XXXXXX";
    const int fd = mkstemp(tmpl);
    if (fd < 0) std::abort();
    close(fd);
    path_ = std::string(tmpl) + suffix;
    std::rename(tmpl, path_.c_str());
    std::ofstream(path_) << text;
  }
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string &path() const { return path_; }
  const char *c_str() const { return path_.c_str(); }

 private:
  std::string path_;
};

/* The fixture of tests that initialise the EoS: each starts and ends with
 * it cleaned and the error handler silent (the status codes and
 * eos_last_error_message() still work). */
class CleanEos : public ::testing::Test {
 protected:
  void SetUp() override {
    eos_set_error_handler(nullptr);
    eos_clean();
  }
  void TearDown() override {
    eos_clean();
    eos_set_default_error_handler();
  }
};

/* A fresh folder, removed with everything in it when the object goes. */
class TempDir {
 public:
  explicit TempDir(const std::string &prefix = "eoskit-test") {
    std::string tmpl = "/tmp/" + prefix + "-XXXXXX";
    if (!mkdtemp(&tmpl[0])) std::abort();
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir &) = delete;
  TempDir &operator=(const TempDir &) = delete;
  std::string file(const std::string &name) const { return path_ + "/" + name; }
  const std::string &path() const { return path_; }

 private:
  std::string path_;
};

/* Initialises the EoS from YAML text (plus material IDs and a table folder
 * for planetary). */
inline int init_from_yaml(const std::string &yaml, const int *ids = nullptr, size_t n = 0,
                          const char *table_directory = nullptr) {
  TempFile f(yaml);
  eos_init_options o{};
  o.parameter_file = f.c_str();
  o.material_ids = ids;
  o.num_material_ids = n;
  o.table_directory = table_directory;
  return eos_init_with_options(&o);
}

/* The text of a SESAME-style table in SWIFT's format (12 '#' header lines,
 * version_date, sizes, the rho and T axes, then "u P c s" for each (T, rho),
 * rho inner); row(i_rho, j_T) gives {u, P, c, s}. */
template <class Row>
std::string sesame_table_text(const char *title, long version, const std::vector<double> &rho,
                              const std::vector<double> &T, Row row) {
  std::ostringstream o;
  o.precision(9);
  o << std::scientific;
  for (int k = 0; k < 12; ++k) o << "# " << title << ", line " << k << "\n";
  o << version << "\n" << rho.size() << " " << T.size() << "\n";
  for (double r : rho) o << r << " ";
  o << "\n";
  for (double t : T) o << t << " ";
  o << "\n";
  for (size_t j = 0; j < T.size(); ++j)
    for (size_t i = 0; i < rho.size(); ++i) {
      const std::array<double, 4> v = row(i, j);
      o << v[0] << " " << v[1] << " " << v[2] << " " << v[3] << "\n";
    }
  return o.str();
}

/* The text of an HM80 table in SWIFT's format (11 '#' header lines,
 * version_date, "log_rho_min log_rho_max num_rho log_u_min log_u_max
 * num_u" (natural logs), then P for every (rho, u), u inner, one rho row a
 * line, then T likewise); PT(rho, u) gives {P, T} (SI). */
template <class PT>
std::string hm80_table_text(const char *title, long version, double log_rho_min,
                            double log_rho_max, int num_rho, double log_u_min, double log_u_max,
                            int num_u, PT pt) {
  std::ostringstream o;
  o.precision(9);
  o << std::scientific;
  for (int k = 0; k < 11; ++k) o << "# " << title << ", line " << k << "\n";
  o << version << "\n"
    << log_rho_min << " " << log_rho_max << " " << num_rho << " " << log_u_min << " "
    << log_u_max << " " << num_u << "\n";
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < num_rho; ++i) {
      for (int j = 0; j < num_u; ++j) {
        const double rho = std::exp(log_rho_min + (log_rho_max - log_rho_min) * i / (num_rho - 1));
        const double u = std::exp(log_u_min + (log_u_max - log_u_min) * j / (num_u - 1));
        o << pt(rho, u)[pass] << " ";
      }
      o << "\n";
    }
  return o.str();
}

/* A small SESAME-style table (12 x 10) of an ideal gas (gamma 5/3, c_v =
 * 1e4 J/K/kg): u = c_v T, P = (gamma-1) rho u, c = sqrt(gamma (gamma-1) u),
 * s = c_v ln T - (gamma-1) c_v ln rho; edit(i_rho, i_T, {u, P, c, s}) may
 * change any entry. */
template <class Edit>
std::string ideal_gas_sesame_text(long version, Edit edit) {
  std::vector<double> rho, T;
  for (int i = 0; i < 12; ++i) rho.push_back(std::pow(10., -2 + 5. * i / 11));
  for (int j = 0; j < 10; ++j) T.push_back(std::pow(10., 1 + 4. * j / 9));
  return sesame_table_text("synthetic ideal-gas table", version, rho, T,
                           [&](size_t i, size_t j) {
                             const double g = 5. / 3., cv = 1e4, u = cv * T[j];
                             std::array<double, 4> v = {
                                 u, (g - 1) * rho[i] * u, std::sqrt(g * (g - 1) * u),
                                 cv * std::log(T[j]) - (g - 1) * cv * std::log(rho[i])};
                             edit(i, j, v);
                             return v;
                           });
}
inline std::string ideal_gas_sesame_text(long version) {
  return ideal_gas_sesame_text(version, [](size_t, size_t, std::array<double, 4> &) {});
}

/* A 20 x 20 HM80 table on the given grid (natural logs) whose P and T rise
 * with u and rho and stay finite even where e^log overflows (as a real
 * table's values under an edited header would). */
inline std::string smooth_hm80_text(long version, double log_rho_min, double log_rho_max,
                                    double log_u_min, double log_u_max) {
  return hm80_table_text("synthetic HM80 table", version, log_rho_min, log_rho_max, 20,
                         log_u_min, log_u_max, 20, [](double rho, double u) {
                           const double a = 2 + std::atan(std::log(u));
                           const double b = 2 + std::atan(std::log(rho));
                           return std::array<double, 2>{1e5 * a * b, 1e3 * a};
                         });
}

}  // namespace eoskit::test

#endif /* EOSKIT_TEST_UTIL_HPP */
