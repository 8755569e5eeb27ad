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

/* The EoS table mirror: $EOSKIT_TABLE_MIRROR, else ../shared/eos_tables
 * beside the source tree. */
inline std::string mirror_dir() {
  const char *e = std::getenv("EOSKIT_TABLE_MIRROR");
  if (e && *e) return e;
#ifdef EOSKIT_SOURCE_DIR
  return std::string(EOSKIT_SOURCE_DIR) + "/../shared/eos_tables";
#else
  return "../shared/eos_tables";
#endif
}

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

/* A temporary folder, removed with its contents when the object goes. */
class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/eoskit-test-dir-XXXXXX";
    if (!mkdtemp(tmpl)) std::abort();
    path_ = tmpl;
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::string &path() const { return path_; }
  std::string file(const std::string &n) const { return path_ + "/" + n; }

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
