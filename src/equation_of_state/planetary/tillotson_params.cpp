/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: a Tillotson material's parameters: SWIFT's presets (MaterialIDs
 * 100-104), SWIFT's custom parameter file (190-199) and their validation. */
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "tillotson_build.hpp"

namespace eoskit::planetary::til {

/* SWIFT's materials (Melosh 2007; Benz & Asphaug 1999 for basalt/ice). */
bool preset(int id, TilSI &p) {
  switch (id) {
    case 100:  // iron
      p = {7800., 0.5, 1.5, 1.28e11, 1.05e11, 9.5e6, 2.4e6, 8.67e6, 5., 5.,
           0., 0., 0.01, 449., 100., 1e5, 1., 1e5};
      return true;
    case 101:  // granite
      p = {2680., 0.5, 1.3, 1.8e10, 1.8e10, 1.6e7, 3.5e6, 1.8e7, 5., 5.,
           0., 0., 0.01, 790., 100., 1e5, 1., 1e5};
      return true;
    case 102:  // water
      p = {998., 0.7, 0.15, 2.18e9, 1.325e10, 7.0e6, 4.19e5, 2.69e6, 10., 5.,
           0.925, 0.875, 0.01, 4186., 100., 1e5, 1., 1e5};
      return true;
    case 103:  // basalt
      p = {2700., 0.5, 1.5, 2.67e10, 2.67e10, 4.87e8, 4.72e6, 1.82e7, 5., 5.,
           0., 0., 0.01, 790., 100., 1e5, 1., 1e5};
      return true;
    case 104:  // ice
      p = {1293., 0.3, 0.1, 1.07e10, 6.5e10, 1.0e7, 7.73e5, 3.04e6, 10., 5.,
           0.925, 0.875, 0., 2093., 100., 1e5, 1., 1e5};
      return true;
    default:
      return false;
  }
}

namespace {

[[noreturn]] void bad_value(const Origin &o, int k, const std::string &problem,
                            const std::string &expected) {
  std::ostringstream msg;
  if (!o.file.empty())
    msg << o.file << ":" << o.line[k] << ": Tillotson parameter " << par_name[k] << " ("
        << par_unit[k] << ", parameter " << k + 1 << " of " << n_par << ") = '" << o.text[k]
        << "': ";
  else
    msg << "Tillotson parameter " << par_name[k] << ": ";
  msg << problem << " (expected " << expected << ")";
  throw Error(EOS_EINVAL, msg.str());
}

}  // namespace

/* Every parameter finite and representable in float, signs and order. */
void validate(const TilSI &p, const Origin &o) {
  const double fmax = std::numeric_limits<float>::max();
  for (int k = 0; k < n_par; ++k)
    if (!std::isfinite(p[k]) || std::fabs(p[k]) > fmax)
      bad_value(o, k, "not a finite number in float range", "a finite number, |x| < 3.4e38");
  auto positive = [&](int k) {
    if (!(p[k] > 0.)) bad_value(o, k, "not positive", "a number > 0");
  };
  auto non_negative = [&](int k) {
    if (!(p[k] >= 0.)) bad_value(o, k, "negative", "a number >= 0");
  };
  positive(p_rho_0);
  non_negative(p_a);
  non_negative(p_b);
  positive(p_A);
  non_negative(p_B);
  positive(p_u_0);
  non_negative(p_u_iv);
  if (!(p[p_u_cv] > p[p_u_iv])) bad_value(o, p_u_cv, "not above u_iv", "u_cv > u_iv");
  non_negative(p_alpha);
  non_negative(p_beta);
  if (!(p[p_eta_min] >= 0. && p[p_eta_min] <= 1.))
    bad_value(o, p_eta_min, "outside [0, 1]", "0 <= eta_min <= 1");
  if (!(p[p_eta_zero] >= 0. && p[p_eta_zero] <= p[p_eta_min]))
    bad_value(o, p_eta_zero, "outside [0, eta_min]", "0 <= eta_zero <= eta_min");
  non_negative(p_P_min);
  positive(p_C_V);
  positive(p_rho_cold_min);
  if (!(p[p_rho_cold_max] > p[p_rho_cold_min]))
    bad_value(o, p_rho_cold_max, "not above rho_cold_min", "rho_cold_max > rho_cold_min");
  positive(p_rho_min);
  if (!(p[p_rho_max] > p[p_rho_min]))
    bad_value(o, p_rho_max, "not above rho_min", "rho_max > rho_min");
  if (!(p[p_rho_min] < p[p_rho_0]))
    bad_value(o, p_rho_min, "not below rho_0", "rho_min < rho_0 < rho_max");
  if (!(p[p_rho_0] < p[p_rho_max]))
    bad_value(o, p_rho_max, "not above rho_0", "rho_min < rho_0 < rho_max");
}

/* SWIFT's custom Tillotson file: a 5-line header, then the 18 numbers
 * (whitespace-separated, SWIFT writes them on 4 lines):
 *   rho_0 a b A B / u_0 u_iv u_cv alpha beta / eta_min eta_zero P_min C_V /
 *   rho_cold_min rho_cold_max rho_min rho_max.
 * After the header, '#' starts a comment to the end of the line. */
TilSI read_custom(const std::string &path, const std::string &key, Origin &o) {
  std::ifstream in(path);
  if (!in)
    throw Error(EOS_EFILE, "cannot open the Tillotson parameter file '" + path + "' (named by " +
                               key + "): " + std::strerror(errno));
  o.file = path;
  std::string line;
  int lineno = 0;
  while (lineno < 5 && std::getline(in, line)) ++lineno;
  if (lineno < 5)
    throw Error(EOS_EPARSE, path + ":" + std::to_string(lineno) + ": the file ends inside the " +
                                "5-line header (expected 5 header lines, then the 18 Tillotson "
                                "parameters rho_0 a b A B, u_0 u_iv u_cv alpha beta, eta_min "
                                "eta_zero P_min C_V, rho_cold_min rho_cold_max rho_min rho_max)");
  TilSI p{};
  int k = 0;
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream words(line);
    std::string w;
    while (words >> w) {
      if (w[0] == '#') break;
      if (k == n_par)
        throw Error(EOS_EPARSE, path + ":" + std::to_string(lineno) + ": unexpected value '" + w +
                                    "' after the " + std::to_string(n_par) +
                                    " Tillotson parameters (expected nothing more)");
      o.line[k] = lineno;
      o.text[k] = w;
      const char *s = w.c_str();
      char *end = nullptr;
      errno = 0;
      const double v = std::strtod(s, &end);
      if (end == s || *end != '\0')
        throw Error(EOS_EPARSE, path + ":" + std::to_string(lineno) + ": Tillotson parameter " +
                                    par_name[k] + " (" + par_unit[k] + ", parameter " +
                                    std::to_string(k + 1) + " of " + std::to_string(n_par) +
                                    ") = '" + w + "': not a number (expected a number)");
      p[k++] = v;
    }
  }
  if (k < n_par) {
    std::ostringstream msg;
    msg << path << ":" << lineno << ": the file ends after " << k << " of the " << n_par
        << " Tillotson parameters: " << par_name[k] << " (" << par_unit[k]
        << ") is missing (expected rho_0 a b A B, u_0 u_iv u_cv alpha beta, eta_min eta_zero "
           "P_min C_V, rho_cold_min rho_cold_max rho_min rho_max after the 5-line header)";
    throw Error(EOS_EPARSE, msg.str());
  }
  return p;
}

}  // namespace eoskit::planetary::til
