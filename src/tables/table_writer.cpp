/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: writers of SWIFT's HM80 and SESAME-style text tables (see
 * table_writer.hpp).  The text is built in memory, written to a temporary
 * file beside `path` and renamed over it, so that a failed write leaves no
 * partial table. */
#include "tables/table_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "eos/error.hpp"

namespace eoskit {
namespace tables {
namespace {

/* The shortest decimal that reads back to v (scientific form). */
void append_number(std::string &out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  out.append(buf, r.ptr);
}

std::string where(const char *format, const std::string &path) {
  return std::string(format) + " table '" + path + "'";
}

void check_material(const char *format, const std::string &path, const std::string &material) {
  if (material.find_first_of("\r\n") != std::string::npos)
    throw Error(EOS_EINVAL, where(format, path) + ": the material name '" + material +
                                "' holds a line break (expected one header line)");
}

void check_version(const char *format, const std::string &path, long v) {
  const long month = (v / 100) % 100, day = v % 100;
  if (v < 10000101L || v > 99991231L || month < 1 || month > 12 || day < 1 || day > 31)
    throw Error(EOS_EINVAL, where(format, path) + ": version_date " + std::to_string(v) +
                                " is not an 8-digit YYYYMMDD date");
}

void check_count(const char *format, const std::string &path, const char *name, long n) {
  if (n < 2 || n > kMaxAxisPoints)
    throw Error(EOS_EINVAL, where(format, path) + ": " + name + " = " + std::to_string(n) +
                                " (expected 2 to " + std::to_string(kMaxAxisPoints) + ")");
}

void check_size(const char *format, const std::string &path, const char *name, size_t size,
                size_t expected, const std::string &why) {
  if (size != expected)
    throw Error(EOS_EINVAL, where(format, path) + ": " + name + " has " + std::to_string(size) +
                                " values (expected " + std::to_string(expected) + ", " + why +
                                ")");
}

/* An axis as the SESAME reader takes it: finite, >= 0, strictly increasing. */
void check_axis(const std::string &path, const char *name, const std::vector<double> &a) {
  for (size_t i = 0; i < a.size(); ++i) {
    char v[32];
    std::snprintf(v, sizeof v, "%.9g", a[i]);
    if (!std::isfinite(a[i]) || a[i] < 0.)
      throw Error(EOS_EINVAL, where("SESAME", path) + ": " + name + "[" + std::to_string(i) +
                                  "] = " + v + " (expected a finite value >= 0)");
    if (i > 0 && !(a[i] > a[i - 1])) {
      char w[32];
      std::snprintf(w, sizeof w, "%.9g", a[i - 1]);
      throw Error(EOS_EINVAL, where("SESAME", path) + ": " + name + "[" + std::to_string(i) +
                                  "] = " + v + " is not above " + name + "[" +
                                  std::to_string(i - 1) + "] = " + w +
                                  " (expected a strictly increasing axis)");
    }
  }
}

/* Writes `text` to a temporary file beside `path`, then renames it. */
void write_atomically(const char *format, const std::string &path, const std::string &text) {
  /* O_EXCL on a name of this process: no other writer shares the file; the
   * mode is an ordinary file's (0666 less the umask). */
  static std::atomic<unsigned> serial{0};
  const std::string tmp = path + ".tmp" + std::to_string((long)::getpid()) + "." +
                          std::to_string(serial++);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0)
    throw Error(EOS_EFILE, where(format, path) + ": cannot create a file there (" +
                               std::strerror(errno) + ")");
  const char *p = text.data();
  size_t left = text.size();
  int err = 0;
  while (left > 0) {
    const ssize_t w = ::write(fd, p, left);
    if (w < 0) {
      if (errno == EINTR) continue;
      err = errno;
      break;
    }
    p += w;
    left -= (size_t)w;
  }
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) err = errno;
  if (err != 0) {
    std::remove(tmp.c_str());
    throw Error(EOS_EFILE, where(format, path) + ": cannot write it (" + std::strerror(err) +
                               ")");
  }
}

}  // namespace

void write_sesame_table(const std::string &path, const SesameTable &t,
                        const std::string &material) {
  const char *F = "SESAME";
  check_material(F, path, material);
  check_version(F, path, t.version_date);
  check_count(F, path, "num_rho", t.num_rho);
  check_count(F, path, "num_T", t.num_T);
  check_size(F, path, "rho", t.rho.size(), (size_t)t.num_rho, "num_rho");
  check_size(F, path, "T", t.T.size(), (size_t)t.num_T, "num_T");
  const size_t cells = (size_t)t.num_rho * (size_t)t.num_T;
  const std::string why = "num_rho * num_T";
  check_size(F, path, "u", t.u.size(), cells, why);
  check_size(F, path, "P", t.P.size(), cells, why);
  check_size(F, path, "c", t.c.size(), cells, why);
  check_size(F, path, "s", t.s.size(), cells, why);
  check_axis(path, "rho", t.rho);
  check_axis(path, "T", t.T);

  std::string o;
  o.reserve(64 + 26 * (t.rho.size() + t.T.size() + 4 * cells));
  o += "# Material " + material + "\n";
  o += "# version_date                                                (YYYYMMDD)\n"
       "# num_rho  num_T\n"
       "# rho[0]   rho[1]  ...  rho[num_rho-1]                        (kg/m^3)\n"
       "# T[0]     T[1]    ...  T[num_T-1]                            (K)\n"
       "# u[0, 0]                 P[0, 0]     c[0, 0]     s[0, 0]     (J/kg, Pa, m/s, J/K/kg)\n"
       "# u[1, 0]                 ...         ...         ...\n"
       "# ...                     ...         ...         ...\n"
       "# u[num_rho-1, 0]         ...         ...         ...\n"
       "# u[0, 1]                 ...         ...         ...\n"
       "# ...                     ...         ...         ...\n"
       "# u[num_rho-1, num_T-1]   ...         ...         s[num_rho-1, num_T-1]\n";
  o += std::to_string(t.version_date) + "\n";
  o += std::to_string(t.num_rho) + " " + std::to_string(t.num_T) + "\n";
  for (const std::vector<double> *axis : {&t.rho, &t.T}) {
    for (size_t i = 0; i < axis->size(); ++i) {
      if (i) o += ' ';
      append_number(o, (*axis)[i]);
    }
    o += '\n';
  }
  /* File order: T outer, rho inner; memory [i_rho * num_T + i_T]. */
  for (size_t j = 0; j < (size_t)t.num_T; ++j)
    for (size_t i = 0; i < (size_t)t.num_rho; ++i) {
      const size_t at = i * (size_t)t.num_T + j;
      append_number(o, t.u[at]);
      o += ' ';
      append_number(o, t.P[at]);
      o += ' ';
      append_number(o, t.c[at]);
      o += ' ';
      append_number(o, t.s[at]);
      o += '\n';
    }
  write_atomically(F, path, o);
}

void write_hm80_table(const std::string &path, const Hm80Table &t, const std::string &material) {
  const char *F = "HM80";
  check_material(F, path, material);
  check_version(F, path, t.version_date);
  check_count(F, path, "num_rho", t.num_rho);
  check_count(F, path, "num_u", t.num_u);
  const size_t cells = (size_t)t.num_rho * (size_t)t.num_u;
  check_size(F, path, "P", t.P.size(), cells, "num_rho * num_u");
  check_size(F, path, "T", t.T.size(), cells, "num_rho * num_u");
  const std::pair<const char *, double> limits[] = {{"log_rho_min", t.log_rho_min},
                                                    {"log_rho_max", t.log_rho_max},
                                                    {"log_u_min", t.log_u_min},
                                                    {"log_u_max", t.log_u_max}};
  for (const auto &l : limits)
    if (!std::isfinite(l.second))
      throw Error(EOS_EINVAL, where(F, path) + ": " + l.first + " is not finite");
  if (!(t.log_rho_max > t.log_rho_min))
    throw Error(EOS_EINVAL, where(F, path) + ": log_rho_max is not above log_rho_min");
  if (!(t.log_u_max > t.log_u_min))
    throw Error(EOS_EINVAL, where(F, path) + ": log_u_max is not above log_u_min");

  std::string o;
  o.reserve(64 + 26 * 2 * cells);
  o += "# Material " + material + "\n";
  o += "# version_date                                            (YYYYMMDD)\n"
       "# log_rho_min  log_rho_max  num_rho  log_u_min  log_u_max  num_u\n"
       "# P[0,0]         P[0,1]   ...   P[0,num_u]                (Pressures, Pa)\n"
       "# P[1,0]         ...      ...   P[1,num_u]\n"
       "# ...            ...      ...   ...\n"
       "# P[num_rho,0]   ...      ...   P[num_rho,num_u]\n"
       "# T[0,0]         T[0,1]   ...   T[0,num_u]                (Temperatures, K)\n"
       "# T[1,0]         ...      ...   T[1,num_u]\n"
       "# ...            ...      ...   ...\n"
       "# T[num_rho,0]   ...      ...   T[num_rho,num_u]\n";
  o += std::to_string(t.version_date) + "\n";
  append_number(o, t.log_rho_min);
  o += ' ';
  append_number(o, t.log_rho_max);
  o += ' ' + std::to_string(t.num_rho) + ' ';
  append_number(o, t.log_u_min);
  o += ' ';
  append_number(o, t.log_u_max);
  o += ' ' + std::to_string(t.num_u) + '\n';
  for (const std::vector<double> *block : {&t.P, &t.T})
    for (size_t i = 0; i < (size_t)t.num_rho; ++i) {
      for (size_t j = 0; j < (size_t)t.num_u; ++j) {
        if (j) o += ' ';
        append_number(o, (*block)[i * (size_t)t.num_u + j]);
      }
      o += '\n';
    }
  write_atomically(F, path, o);
}

}  // namespace tables
}  // namespace eoskit
