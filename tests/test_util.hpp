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

/* A fresh folder, removed with its files when the object goes. */
class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/eoskit-test-XXXXXX";
    if (!mkdtemp(tmpl)) std::abort();
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string &name) const { return path_ + "/" + name; }
  const std::string &path() const { return path_; }

 private:
  std::string path_;
};

/* Initialises the EoS from YAML text (plus material IDs for planetary). */
inline int init_from_yaml(const std::string &yaml, const int *ids = nullptr, size_t n = 0) {
  TempFile f(yaml);
  eos_init_options o{};
  o.parameter_file = f.c_str();
  o.material_ids = ids;
  o.num_material_ids = n;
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

}  // namespace eoskit::test

#endif /* EOSKIT_TEST_UTIL_HPP */
