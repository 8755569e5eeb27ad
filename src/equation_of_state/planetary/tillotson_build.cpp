/* eoskit: building a Tillotson material (MaterialIDs 100-104, 190-199).
 *
 * Sets SWIFT's parameters (by ID, or from a custom parameter file in SWIFT's
 * format), validates them, converts them to internal units and tabulates
 * what the kernels of tillotson.h read, outward from rho_0 in double: the
 * cold curve with GSL's adaptive rk8pd (Prince-Dormand 8(9)), and the
 * isentropes all together as one vector ODE with fixed 5th-order
 * Dormand-Prince steps, cells with a kink or a large error estimate redone
 * with step-size control.  See doc/tillotson.md. */
#include <algorithm>
#include <mutex>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_version.h>

#include "builders.hpp"
#include "eos/error.hpp"
#include "eos/parameters.hpp"
#include "eos/units.hpp"
#include "registry.hpp"
#include "swift_soundspeed.hpp"
#include "tables/cache_schema.hpp"
#include "tables/table_cache.hpp"
#include "tillotson.h"

namespace eoskit::planetary {

namespace {

/* SWIFT's parameters, SI, in SWIFT's order (that of the custom file). */
constexpr int n_par = 18;
enum {
  p_rho_0, p_a, p_b, p_A, p_B, p_u_0, p_u_iv, p_u_cv, p_alpha, p_beta,
  p_eta_min, p_eta_zero, p_P_min, p_C_V, p_rho_cold_min, p_rho_cold_max, p_rho_min, p_rho_max
};
const char *const par_name[n_par] = {
    "rho_0", "a", "b", "A", "B", "u_0", "u_iv", "u_cv", "alpha", "beta",
    "eta_min", "eta_zero", "P_min", "C_V", "rho_cold_min", "rho_cold_max", "rho_min", "rho_max"};
const char *const par_unit[n_par] = {
    "kg/m^3", "-", "-", "Pa", "Pa", "J/kg", "J/kg", "J/kg", "-", "-",
    "-", "-", "Pa", "J/K/kg", "kg/m^3", "kg/m^3", "kg/m^3", "kg/m^3"};

using TilSI = std::array<double, n_par>;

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

/* Where each parameter came from, for messages. */
struct Origin {
  std::string file;            /* empty for the built-in presets */
  std::array<int, n_par> line{};
  std::array<std::string, n_par> text{};
};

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

struct TilStorage : MaterialStorage {
  std::vector<double> cold_u, cold_ux, cold_uxx_r, cold_uxx_l;
  tables::cache::big_vector<double> isen;
};

/* du/dx = P(rho, u) / rho with x = ln rho (the cold curve). */
int cold_rhs(double x, const double y[], double f[], void *params) {
  const auto *m = static_cast<const Til_params *>(params);
  const double rho = std::exp(x);
  f[0] = til_P_d(m, rho, y[0], nullptr, nullptr) / rho;
  return GSL_SUCCESS;
}

/* Keeps GSL's abort-on-error handler off while we integrate.  The handler
 * is process-wide and eos_init builds materials concurrently, so the first
 * integration to start turns it off and the last to end restores it. */
struct GslHandlerOff {
  static std::mutex &mutex() {
    static std::mutex m;
    return m;
  }
  static int &depth() {
    static int d = 0;
    return d;
  }
  static gsl_error_handler_t *&saved() {
    static gsl_error_handler_t *h = nullptr;
    return h;
  }
  GslHandlerOff() {
    const std::lock_guard<std::mutex> lock(mutex());
    if (depth()++ == 0) saved() = gsl_set_error_handler_off();
  }
  ~GslHandlerOff() {
    const std::lock_guard<std::mutex> lock(mutex());
    if (--depth() == 0) gsl_set_error_handler(saved());
  }
  GslHandlerOff(const GslHandlerOff &) = delete;
  GslHandlerOff &operator=(const GslHandlerOff &) = delete;
};

struct Driver {
  gsl_odeiv2_driver *d;
  Driver(gsl_odeiv2_system *sys, double h, double eps_abs, double eps_rel)
      : d(gsl_odeiv2_driver_alloc_y_new(sys, gsl_odeiv2_step_rk8pd, h, eps_abs, eps_rel)) {
    if (!d) throw Error(EOS_ENOMEM, "Tillotson: cannot allocate the ODE integrator");
  }
  ~Driver() { gsl_odeiv2_driver_free(d); }
  Driver(const Driver &) = delete;
  Driver &operator=(const Driver &) = delete;
};

void integration_failed(const RegistryEntry &e, const char *what, double x, int status) {
  throw Error(EOS_ENOCONV, std::string("Tillotson material ") + std::to_string(e.id) + " (" +
                               e.name + "): integrating the " + what + " failed at rho = " +
                               std::to_string(std::exp(x)) + " (internal units): " +
                               gsl_strerror(status));
}

/* Accuracy of both integrations (GSL's y-control: per step, |err| <=
 * eps_abs + eps_rel |y|). */
constexpr double ode_eps_rel = 1e-12;
constexpr double ode_eps_abs_per_u0 = 1e-22;

/* Isentropes: a fixed 5th-order step per cell is kept where its embedded
 * error estimate (that of the 4th-order solution) is <= isen_step_tol
 * relative; other cells are redone with step control at isen_redo_tol. */
constexpr double isen_step_tol = 1e-8;
constexpr double isen_redo_tol = 1e-11;

/* Grid sizes (see doc/tillotson.md for the interpolation errors). */
constexpr int cold_n = 1024;
constexpr int isen_nx_min = 512;
constexpr int isen_ny = 320;
constexpr double isen_T0_min_K = 1e-3;
constexpr double isen_T0_max_K = 1e9;
/* c_s floor as a fraction of the bulk sound speed sqrt(A / rho_0). */
constexpr double c_s_floor_fraction = 1e-4;

/* A uniform grid in x with x_0 (= ln rho_0) on node i0, so that the kink
 * of the cold curve and of the isentropes at rho_0 (the P_min floor below,
 * A mu above; eta = 1 switches branches) falls on a node: at least n_min
 * nodes covering [x_lo, x_hi]. */
struct Grid {
  double x_lo, dx;
  int n, i0;
};
Grid aligned_grid(double x_lo, double x_hi, double x_0, int n_min) {
  Grid g;
  g.dx = (x_hi - x_lo) / (n_min - 1);
  g.i0 = (int)std::ceil((x_0 - x_lo) / g.dx - 1e-9);
  g.x_lo = x_0 - g.i0 * g.dx;
  g.n = (int)std::ceil((x_hi - g.x_lo) / g.dx - 1e-9) + 1;
  if (g.n < g.i0 + 1) g.n = g.i0 + 1;
  return g;
}

/* u'' = d(P / rho)/dx = dP/drho|_u + dP/du|_rho P / rho^2 - P / rho along
 * the cold curve (x = ln rho), evaluated a step dx (+ or -) off the node so
 * that it is the one-sided limit where P has a kink at the node. */
double cold_uxx(const Til_params &m, double x, double u, double dx) {
  const double rho = std::exp(x + dx);
  const double u_off = u + dx * til_P_d(&m, std::exp(x), u, nullptr, nullptr) / std::exp(x);
  double P_rho = 0., P_u = 0.;
  const double P = til_P_d(&m, rho, u_off, &P_rho, &P_u);
  return P_rho + P_u * P / (rho * rho) - P / rho;
}

/* The cold curve on cold_n nodes in ln rho over [min(rho_cold_min,
 * rho_min), max(rho_cold_max, rho_max)]: one pass up from rho_0, one down. */
void build_cold_curve(const RegistryEntry &e, Til_params &m, TilStorage &st) {
  const Grid g = aligned_grid(std::log(std::fmin(m.rho_cold_min, m.rho_min)),
                              std::log(std::fmax(m.rho_cold_max, m.rho_max)),
                              std::log((double)m.rho_0), cold_n);
  const double x_lo = g.x_lo, x_0 = std::log((double)m.rho_0);
  const int n = g.n, i0 = g.i0;
  m.cold_n = n;
  m.cold_x0 = x_lo;
  m.cold_dx = g.dx;
  m.cold_inv_dx = 1. / g.dx;
  st.cold_u.assign(n, 0.);
  st.cold_ux.assign(n, 0.);
  st.cold_uxx_r.assign(n, 0.);
  st.cold_uxx_l.assign(n, 0.);
  gsl_odeiv2_system sys = {cold_rhs, nullptr, 1, &m};
  const double eps_abs = ode_eps_abs_per_u0 * m.u_0;
  for (int dir = 1; dir >= -1; dir -= 2) {
    Driver drv(&sys, dir * 1e-3, eps_abs, ode_eps_rel);
    double x = x_0, y[1] = {0.};
    for (int i = dir > 0 ? i0 : i0 - 1; i >= 0 && i < n; i += dir) {
      const double xi = i == i0 ? x_0 : x_lo + i * g.dx;
      if (xi != x) {
        const int s = gsl_odeiv2_driver_apply(drv.d, &x, xi, y);
        if (s != GSL_SUCCESS) integration_failed(e, "cold curve", x, s);
      }
      const double rho = std::exp(xi);
      const double P = til_P_d(&m, rho, y[0], nullptr, nullptr);
      st.cold_u[i] = y[0];
      st.cold_ux[i] = P / rho;
      st.cold_uxx_r[i] = cold_uxx(m, xi, y[0], +1e-9 * g.dx);
      st.cold_uxx_l[i] = cold_uxx(m, xi, y[0], -1e-9 * g.dx);
    }
  }
  m.cold_u = st.cold_u.data();
  m.cold_ux = st.cold_ux.data();
  m.cold_uxx_r = st.cold_uxx_r.data();
  m.cold_uxx_l = st.cold_uxx_l.data();
}

/* The right-hand side of the isentropes at one x = ln rho for many u:
 * SWIFT's P and dP/du (the expressions of til_P_d), with everything that
 * depends on rho alone (the two exp of the expanded branch, the taper
 * factor) computed once per x instead of once per isentrope. */
struct IsenRhs {
  double a, b, A, B, rho_0, u_0, u_iv, u_cv, alpha, beta, inv_D, P_min, eta_zero, eta_min;
  /* The rho-only factors at the current x. */
  double rho, inv_rho, k_w, Amu_Bmu2, f, AmuEb, Ea;
  bool compressed, expanded;

  explicit IsenRhs(const Til_params &m)
      : a(m.a), b(m.b), A(m.A), B(m.B), rho_0(m.rho_0), u_0(m.u_0), u_iv(m.u_iv),
        u_cv(m.u_cv), alpha(m.alpha), beta(m.beta),
        inv_D(1. / ((double)m.u_cv - (double)m.u_iv)), P_min(m.P_min), eta_zero(m.eta_zero),
        eta_min(m.eta_min) {}

  void at(double x) {
    rho = std::exp(x);
    inv_rho = 1. / rho;
    const double eta = rho / rho_0, mu = eta - 1., nu = 1. / eta - 1.;
    k_w = 1. / (u_0 * eta * eta);
    Amu_Bmu2 = A * mu + B * mu * mu;
    f = eta < eta_zero ? 0. : eta < eta_min ? (eta - eta_zero) / (eta_min - eta_zero) : 1.;
    compressed = 1. < eta;
    expanded = eta < 1.;
    /* P_e is used only below rho_0; exp of less than -745 is 0 (and slow). */
    const double eb = beta * nu, ea = alpha * nu * nu;
    AmuEb = compressed || eb > 745. ? 0. : A * mu * std::exp(-eb);
    Ea = compressed || ea > 745. ? 0. : std::exp(-ea);
  }

  /* du/dx = P / rho, dv/dx = (dP/du) v / rho for n isentropes; code[j] says
   * which piece of P was used (branch, floor), so that a step in which it
   * changes (a kink of the isentrope) can be redone adaptively. */
  void eval(int n, const double *__restrict u, const double *__restrict v,
            double *__restrict fu, double *__restrict fv, double *__restrict code) const {
    /* Branch-free (both pieces, then selects) on local copies, so that the
     * loop vectorises; the code is a double for the same reason. */
    const double a = this->a, b = this->b, u_iv = this->u_iv, u_cv = this->u_cv;
    const double inv_D = this->inv_D, P_min = this->P_min, rho = this->rho;
    const double inv_rho = this->inv_rho, k_w = this->k_w, Amu_Bmu2 = this->Amu_Bmu2;
    const double f = this->f, AmuEb = this->AmuEb, Ea = this->Ea;
    const bool compressed = this->compressed, expanded = this->expanded;
    for (int j = 0; j < n; ++j) {
      const double uu = u[j] > 0. ? u[j] : 0.;
      const double wm1 = uu * k_w, wi = 1. / (wm1 + 1.);
      const double bwi = b * wi, brw = b * rho * wm1 * wi * wi;
      const double Pc0 = (a + bwi) * rho * uu + Amu_Bmu2;
      const double Pc0_u = (a + bwi) * rho - brw;
      const double Pc = Pc0 * f, Pc_u = Pc0_u * f;
      const double G = bwi * rho * uu + AmuEb;
      const double Pe = a * rho * uu + G * Ea;
      const double Pe_u = a * rho + (bwi * rho - brw) * Ea;
      const bool cold = compressed | (uu < u_iv);
      const bool hot = !cold & expanded & (u_cv < uu);
      const double Pb = ((uu - u_iv) * Pe + (u_cv - uu) * Pc) * inv_D;
      const double Pb_u = ((uu - u_iv) * Pe_u + (u_cv - uu) * Pc_u + Pe - Pc) * inv_D;
      double P = hot ? Pe : Pb;
      double P_u = hot ? Pe_u : Pb_u;
      P = cold ? Pc : P;
      P_u = cold ? Pc_u : P_u;
      const bool floor = !(P >= P_min);
      P = floor ? P_min : P;
      P_u = floor ? 0. : P_u;
      fu[j] = P * inv_rho;
      fv[j] = P_u * v[j] * inv_rho;
      code[j] = (cold ? 0. : hot ? 1. : 2.) + (floor ? 4. : 0.);
    }
  }
};

/* Dormand & Prince (1980) RK5(4)7M, used as a fixed-step 5th-order scheme:
 * its 7th stage is the derivative at the end of the step, which is both the
 * node's du/dx, dv/dx and the next step's first stage. */
namespace dp5 {
constexpr double c2 = 1. / 5, c3 = 3. / 10, c4 = 4. / 5, c5 = 8. / 9;
constexpr double a21 = 1. / 5;
constexpr double a31 = 3. / 40, a32 = 9. / 40;
constexpr double a41 = 44. / 45, a42 = -56. / 15, a43 = 32. / 9;
constexpr double a51 = 19372. / 6561, a52 = -25360. / 2187, a53 = 64448. / 6561,
                 a54 = -212. / 729;
constexpr double a61 = 9017. / 3168, a62 = -355. / 33, a63 = 46732. / 5247, a64 = 49. / 176,
                 a65 = -5103. / 18656;
constexpr double b1 = 35. / 384, b3 = 500. / 1113, b4 = 125. / 192, b5 = -2187. / 6784,
                 b6 = 11. / 84;
/* 5th- minus 4th-order weights: the local error estimate. */
constexpr double e1 = 71. / 57600, e3 = -71. / 16695, e4 = 71. / 1920, e5 = -17253. / 339200,
                 e6 = 22. / 525, e7 = -1. / 40;
}  // namespace dp5

/* All isentropes integrated together as one vector ODE, one direction
 * (dir = +1 up from rho_0, -1 down), one 5th-order step per grid cell
 * (split where the taper factor has a kink).  A cell is redone for one
 * isentrope, with step-size control, if the piece of P it is on changes
 * within the step (u crossing u_iv or u_cv, P reaching its floor: a fixed
 * step is only first-order accurate across such a kink) or if the error
 * estimate exceeds isen_step_tol (stiff stretches, e.g. the hybrid blend
 * of iron just above its floor). */
struct IsenSweep {
  const RegistryEntry &e;
  const Til_params &m;
  const Grid &g;
  double x_0;
  int n; /* isentropes */
  std::vector<double> kinks; /* x of the taper's ends */
  double *isen;

  double eps_abs() const { return ode_eps_abs_per_u0 * m.u_0; }

  /* u and v of node i (the derivatives are filled in afterwards by
   * fill_node_derivatives). */
  void store(int i, const double *u, const double *v) {
    for (int k = 0; k < n; ++k) {
      double *p = isen + 4 * ((size_t)i * n + k);
      p[0] = u[k];
      p[2] = v[k];
    }
  }

  void run(int dir, const std::vector<double> &u_start) {
    const int nn = n;
    std::vector<double> buf(16 * (size_t)nn);
    double *u = &buf[0], *v = u + nn, *ku[7], *kv[7], *tu = v + nn + 12 * nn, *tv = tu + nn;
    for (int s = 1; s <= 6; ++s) {
      ku[s] = u + 2 * nn * s;
      kv[s] = ku[s] + nn;
    }
    std::vector<double> code0(nn), code(nn);
    std::vector<unsigned char> kink(nn);
    std::vector<double> errn(nn);
    std::vector<double> u_a(nn), v_a(nn);
    IsenRhs r(m);
    for (int k = 0; k < nn; ++k) u[k] = v[k] = u_start[k];
    const int i0 = g.i0;
    if (dir > 0) store(i0, u, v);
    /* The first stage starts a hair inside its own side of the kink at
     * eta = 1 (rho_0). */
    const double nudge = 1e-9 * g.dx;
    r.at(x_0 + dir * nudge);
    r.eval(nn, u, v, ku[1], kv[1], code0.data());

    double x = x_0;
    for (int i = i0 + dir; i >= 0 && i < g.n; i += dir) {
      const double x_end = g.x_lo + i * g.dx;
      std::copy(u, u + nn, u_a.begin());
      std::copy(v, v + nn, v_a.begin());
      std::fill(kink.begin(), kink.end(), 0);
      const double x_step = x;
      /* Sub-steps: split at a taper end inside the cell. */
      double cuts[3];
      int n_cuts = 0;
      for (double xk : kinks)
        if ((xk - x) * dir > nudge && (x_end - xk) * dir > nudge) cuts[n_cuts++] = xk;
      if (n_cuts == 2 && (cuts[1] - cuts[0]) * dir < 0) std::swap(cuts[0], cuts[1]);
      cuts[n_cuts++] = x_end;
      for (int c = 0; c < n_cuts; ++c) {
        const double h = cuts[c] - x;
        step(r, nn, isen_step_tol, x, h, u, v, ku, kv, tu, tv, code0.data(), code.data(),
             kink.data(), errn.data());
        x = cuts[c];
        if (c + 1 < n_cuts) {
          /* The next sub-step starts on the far side of the taper's end. */
          r.at(x + dir * nudge);
          r.eval(nn, u, v, ku[1], kv[1], code.data());
        }
      }
      x = x_end;
      /* Redo the steps that crossed a kink, adaptively. */
      for (int k = 0; k < nn; ++k) {
        if (!kink[k] && std::isfinite(u[k]) && std::isfinite(v[k])) continue;
        u[k] = u_a[k];
        v[k] = v_a[k];
        redo(dir, x_step, x_end, u[k], v[k]);
        r.eval(1, u + k, v + k, ku[1] + k, kv[1] + k, code.data() + k);
      }
      /* ku[1], kv[1]: the derivatives at the node, the next first stage. */
      store(i, u, v);
      std::copy(code.begin(), code.end(), code0.begin());
    }
  }

  /* One step of dp5 from x by h for nn isentropes; on return u, v are at
   * x + h, ku[1], kv[1] hold the derivatives there, errn[k] is the error
   * estimate over its allowance (tol |y| + eps_abs), and kink[k] is set if
   * errn[k] > 1 or a stage of isentrope k used another piece of P than
   * code0[k]. */
  void step(IsenRhs &r, int nn, double tol, double x, double h, double *u, double *v,
            double **ku, double **kv, double *tu, double *tv, const double *code0, double *code,
            unsigned char *kink, double *errn) {
    using namespace dp5;
    auto stage = [&](double c, int s) {
      r.at(x + c * h);
      r.eval(nn, tu, tv, ku[s], kv[s], code);
      for (int k = 0; k < nn; ++k) kink[k] |= code[k] != code0[k];
    };
    for (int k = 0; k < nn; ++k) {
      tu[k] = u[k] + h * a21 * ku[1][k];
      tv[k] = v[k] + h * a21 * kv[1][k];
    }
    stage(c2, 2);
    for (int k = 0; k < nn; ++k) {
      tu[k] = u[k] + h * (a31 * ku[1][k] + a32 * ku[2][k]);
      tv[k] = v[k] + h * (a31 * kv[1][k] + a32 * kv[2][k]);
    }
    stage(c3, 3);
    for (int k = 0; k < nn; ++k) {
      tu[k] = u[k] + h * (a41 * ku[1][k] + a42 * ku[2][k] + a43 * ku[3][k]);
      tv[k] = v[k] + h * (a41 * kv[1][k] + a42 * kv[2][k] + a43 * kv[3][k]);
    }
    stage(c4, 4);
    for (int k = 0; k < nn; ++k) {
      tu[k] = u[k] + h * (a51 * ku[1][k] + a52 * ku[2][k] + a53 * ku[3][k] + a54 * ku[4][k]);
      tv[k] = v[k] + h * (a51 * kv[1][k] + a52 * kv[2][k] + a53 * kv[3][k] + a54 * kv[4][k]);
    }
    stage(c5, 5);
    for (int k = 0; k < nn; ++k) {
      tu[k] = u[k] + h * (a61 * ku[1][k] + a62 * ku[2][k] + a63 * ku[3][k] + a64 * ku[4][k] +
                          a65 * ku[5][k]);
      tv[k] = v[k] + h * (a61 * kv[1][k] + a62 * kv[2][k] + a63 * kv[3][k] + a64 * kv[4][k] +
                          a65 * kv[5][k]);
    }
    stage(1., 6);
    /* tu, tv: the error estimate's part from stages 1-6 (ku[1] is about
     * to be overwritten by the end point's derivative). */
    for (int k = 0; k < nn; ++k) {
      u[k] += h * (b1 * ku[1][k] + b3 * ku[3][k] + b4 * ku[4][k] + b5 * ku[5][k] +
                   b6 * ku[6][k]);
      v[k] += h * (b1 * kv[1][k] + b3 * kv[3][k] + b4 * kv[4][k] + b5 * kv[5][k] +
                   b6 * kv[6][k]);
      tu[k] = e1 * ku[1][k] + e3 * ku[3][k] + e4 * ku[4][k] + e5 * ku[5][k] + e6 * ku[6][k];
      tv[k] = e1 * kv[1][k] + e3 * kv[3][k] + e4 * kv[4][k] + e5 * kv[5][k] + e6 * kv[6][k];
    }
    /* The end point: the first stage of the next step. */
    r.at(x + h);
    r.eval(nn, u, v, ku[1], kv[1], code);
    const double ah = std::fabs(h);
    for (int k = 0; k < nn; ++k) {
      const double err_u =
          ah * std::fabs(tu[k] + e7 * ku[1][k]) / (tol * std::fabs(u[k]) + eps_abs());
      const double err_v =
          ah * std::fabs(tv[k] + e7 * kv[1][k]) / (tol * std::fabs(v[k]) + eps_abs());
      errn[k] = err_u > err_v ? err_u : err_v;
      kink[k] |= (code[k] != code0[k]) | !(errn[k] <= 1.);
    }
  }

  /* One isentrope over [x_a, x_b] by dp5 with step-size control (error
   * estimate per step <= isen_redo_tol |y| + eps_abs): the cells the fixed
   * step could not take.  A kink costs a few short steps. */
  void redo(int dir, double x_a, double x_b, double &u, double &v) {
    IsenRhs r(m);
    double bu[8], bv[8], *ku[7], *kv[7], tu, tv, c0 = 0, c = 0, errn = 0;
    for (int s = 1; s <= 6; ++s) {
      ku[s] = bu + s;
      kv[s] = bv + s;
    }
    unsigned char flag = 0;
    double x = x_a, h = x_b - x_a;
    r.at(x);
    r.eval(1, &u, &v, ku[1], kv[1], &c0);
    for (int it = 0; it < 100000; ++it) {
      if ((x + h - x_b) * dir > 0) h = x_b - x;
      double un = u, vn = v, k1u = *ku[1], k1v = *kv[1];
      step(r, 1, isen_redo_tol, x, h, &un, &vn, ku, kv, &tu, &tv, &c0, &c, &flag, &errn);
      if (errn <= 1. && std::isfinite(un) && std::isfinite(vn)) {
        u = un;
        v = vn;
        x = (x + h - x_b) * dir >= 0 ? x_b : x + h;
        if (x == x_b) return;
        h *= errn > 1e-5 ? std::fmin(5., 0.9 * std::pow(errn, -0.2)) : 5.;
        c0 = c;
      } else {
        *ku[1] = k1u;
        *kv[1] = k1v;
        h *= std::isfinite(errn) ? std::fmax(0.1, 0.9 * std::pow(errn, -0.2)) : 0.1;
      }
      if (!(std::fabs(h) > 1e-14 * (1. + std::fabs(x))))
        integration_failed(e, "isentropes (step size underflow)", x, GSL_EFAILED);
    }
    integration_failed(e, "isentropes (too many steps)", x, GSL_EMAXITER);
  }
};

/* du/dx = P / rho and d2u/dxdy = (dP/du) v / rho at every node from its u
 * and v = du/dy: the ODE's right-hand side there.  A build and a cache load
 * (which stores only u and v) both call this, so they give the same bits. */
void fill_node_derivatives(const Til_params &m, double *isen) {
  const int nx = m.isen_nx, ny = m.isen_ny;
  const double x_0 = std::log((double)m.rho_0);
  const long i0 = std::lround((x_0 - m.isen_x0) / m.isen_dx);
  IsenRhs r(m);
  std::vector<double> buf(5 * (size_t)ny);
  double *u = buf.data(), *v = u + ny, *fu = v + ny, *fv = fu + ny, *code = fv + ny;
  for (int i = 0; i < nx; ++i) {
    r.at(i == i0 ? x_0 : m.isen_x0 + i * m.isen_dx);
    double *row = isen + 4 * (size_t)i * ny;
    for (int j = 0; j < ny; ++j) {
      u[j] = row[4 * j];
      v[j] = row[4 * j + 2];
    }
    r.eval(ny, u, v, fu, fv, code);
    for (int j = 0; j < ny; ++j) {
      row[4 * j + 1] = fu[j];
      row[4 * j + 3] = fv[j];
    }
  }
}

/* The isentropes y_j = ln T_0 (T_0 their temperature at rho_0, so u(rho_0)
 * = C_V T_0), integrated up and down from rho_0 over isen_nx nodes in
 * ln rho on [rho_min, rho_max], with du/dy alongside. */
void build_isentropes(const RegistryEntry &e, Til_params &m, TilStorage &st,
                      double K_internal) {
  const double x_0 = std::log((double)m.rho_0);
  const Grid g = aligned_grid(std::log((double)m.rho_min), std::log((double)m.rho_max), x_0,
                              isen_nx_min);
  const int nx = g.n;
  m.isen_nx = nx;
  m.isen_ny = isen_ny;
  m.isen_x0 = g.x_lo;
  m.isen_dx = g.dx;
  m.isen_inv_dx = 1. / g.dx;
  m.isen_y0 = std::log(isen_T0_min_K * K_internal);
  m.isen_dy = (std::log(isen_T0_max_K * K_internal) - m.isen_y0) / (isen_ny - 1);
  m.isen_inv_dy = 1. / m.isen_dy;
  st.isen.resize(4 * (size_t)nx * isen_ny); /* every node is written below */
  std::vector<double> kinks;
  for (double eta : {(double)m.eta_zero, (double)m.eta_min})
    if (eta > 0.) kinks.push_back(std::log(eta * (double)m.rho_0));
  std::vector<double> u0(isen_ny);
  for (int j = 0; j < isen_ny; ++j) u0[j] = (double)m.C_V * std::exp(m.isen_y0 + j * m.isen_dy);
  /* One sweep for all isentropes.  Splitting them over 2 OpenMP threads
   * was measured slower on the shared 2-core machine (see doc/tillotson.md). */
  IsenSweep sw{e, m, g, x_0, isen_ny, kinks, st.isen.data()};
  for (int dir = 1; dir >= -1; dir -= 2) sw.run(dir, u0);
  fill_node_derivatives(m, st.isen.data());
  m.isen = st.isen.data();
}

/* The HDF5 cache (tables/table_cache.hpp) of the cold curve and of u and
 * du/dy of the isentropes, [2 k] and [2 k + 1] for node k (half the bytes
 * of the table; the two other columns are recomputed on load).  A load
 * reads them into the front of the table itself and spreads them out. */
std::vector<tables::cache::Array> cache_arrays(TilStorage &st,
                                               tables::cache::big_vector<double> &u_uy) {
  namespace N = tables::cache_schema::til;
  using tables::cache::array;
  return {array(N::cold_u, st.cold_u), array(N::cold_ux, st.cold_ux),
          array(N::cold_uxx_r, st.cold_uxx_r), array(N::cold_uxx_l, st.cold_uxx_l),
          array(N::isen_u_uy, u_uy)};
}
void pack_u_uy(const TilStorage &st, tables::cache::big_vector<double> &u_uy) {
  const size_t n = st.isen.size() / 4;
  u_uy.resize(2 * n);
  for (size_t k = 0; k < n; ++k) {
    u_uy[2 * k] = st.isen[4 * k];
    u_uy[2 * k + 1] = st.isen[4 * k + 2];
  }
}
/* In place, from the last node down: node k's entries are read before
 * anything at or above 2 k is written. */
void unpack_u_uy(const Til_params &m, TilStorage &st) {
  const size_t n = st.isen.size() / 2;
  st.isen.resize(4 * n);
  double *v = st.isen.data();
  for (size_t k = n; k-- > 0;) {
    const double u = v[2 * k], uy = v[2 * k + 1];
    v[4 * k] = u;
    v[4 * k + 2] = uy;
  }
  fill_node_derivatives(m, v);
}

void attach(Til_params &m, const TilStorage &st) {
  m.cold_u = st.cold_u.empty() ? nullptr : st.cold_u.data();
  m.cold_ux = st.cold_ux.empty() ? nullptr : st.cold_ux.data();
  m.cold_uxx_r = st.cold_uxx_r.empty() ? nullptr : st.cold_uxx_r.data();
  m.cold_uxx_l = st.cold_uxx_l.empty() ? nullptr : st.cold_uxx_l.data();
  m.isen = st.isen.empty() ? nullptr : st.isen.data();
}

/* The key's source part: every SI parameter (hex float), the grids, the
 * integration tolerances, the floors and GSL's version. */
std::string cache_key(const RegistryEntry &e, const TilSI &p, const UnitSystem &u) {
  std::string k = tables::cache::make_key("Til", e.id, sizeof(Til_params), u) + ";params=";
  char b[160];
  for (int i = 0; i < n_par; ++i) {
    std::snprintf(b, sizeof b, "%s%a", i ? "," : "", p[i]);
    k += b;
  }
  std::snprintf(b, sizeof b, ";grid=%d,%d,%d,%a,%a", cold_n, isen_nx_min, isen_ny,
                isen_T0_min_K, isen_T0_max_K);
  k += b;
  std::snprintf(b, sizeof b, ";ode=%a,%a;isen=dp5,%a,%a;floor=%a", ode_eps_rel,
                ode_eps_abs_per_u0, isen_step_tol, isen_redo_tol, c_s_floor_fraction);
  k += b;
  return k + ";gsl=" + GSL_VERSION;
}

/* What a loaded entry must satisfy besides its checksums: it is the
 * material built from these parameters (m0: scalars set before the
 * integration), with consistent grids. */
bool valid(const Til_params &m, const Til_params &m0, const TilStorage &st, size_t n_u_uy,
           std::string &why) {
  /* The 18 float parameters rho_0 ... rho_max are adjacent members. */
  const size_t par_bytes = offsetof(Til_params, mat_id) - offsetof(Til_params, rho_0);
  if (m.mat_id != m0.mat_id || std::memcmp(&m.rho_0, &m0.rho_0, par_bytes) != 0 ||
      std::memcmp(&m.c_s_min, &m0.c_s_min, sizeof m.c_s_min) != 0 ||
      std::memcmp(&m.log_T_ref, &m0.log_T_ref, sizeof m.log_T_ref) != 0)
    return why = "parameters differ from the key", false;
  if (m.cold_n < 2 || m.isen_nx < 2 || m.isen_ny != isen_ny)
    return why = "grid sizes out of range", false;
  const size_t nc = (size_t)m.cold_n;
  if (st.cold_u.size() != nc || st.cold_ux.size() != nc || st.cold_uxx_r.size() != nc ||
      st.cold_uxx_l.size() != nc || n_u_uy != 2 * (size_t)m.isen_nx * m.isen_ny)
    return why = "array sizes do not match the grids", false;
  const double g[] = {m.cold_x0, m.cold_dx, m.cold_inv_dx, m.isen_x0, m.isen_dx,
                      m.isen_inv_dx, m.isen_y0, m.isen_dy, m.isen_inv_dy};
  for (double v : g)
    if (!std::isfinite(v)) return why = "grid origin or spacing not finite", false;
  if (!(m.cold_dx > 0) || !(m.isen_dx > 0) || !(m.isen_dy > 0))
    return why = "grid spacing not positive", false;
  /* rho_0 must be a node (the kink of the isentropes there). */
  const double q0 = (std::log((double)m.rho_0) - m.isen_x0) / m.isen_dx;
  if (!(q0 > -0.5 && q0 < m.isen_nx - 0.5) || std::fabs(q0 - std::round(q0)) > 1e-6)
    return why = "rho_0 is not a node of the isentrope grid", false;
  return true;
}

std::string resolve(const std::string &file, const std::string &dir) {
  if (file.empty() || file[0] == '/' || dir.empty()) return file;
  if (std::ifstream(file)) return file;
  const std::string alt = dir + "/" + file;
  return std::ifstream(alt) ? alt : file;
}

}  // namespace

namespace {

std::unique_ptr<MaterialStorage> build_tillotson_material(const BuildContext &ctx,
                                                          Til_params &out) {
  const RegistryEntry &e = ctx.entry;
  TilSI p{};
  Origin origin;
  if (e.id >= 190 && e.id <= 199) {
    const std::string key = std::string("EoS:planetary_") + e.key + "_param_file";
    const std::string file = resolve(
        ctx.params.get_string(key, "the path of a custom Tillotson parameter file (SWIFT's format)"),
        ctx.table_directory);
    p = read_custom(file, key, origin);
  } else if (!preset(e.id, p)) {
    throw Error(EOS_EMATERIAL, "material " + std::to_string(e.id) + " (" + e.name +
                                   ") is not a Tillotson material (expected 100-104 or 190-199)");
  }
  validate(p, origin);

  const UnitSystem &u = ctx.units;
  const double rho_si = u.to_si(eos_quantity_density);
  const double P_si = u.to_si(eos_quantity_pressure);
  const double e_si = u.to_si(eos_quantity_specific_energy);
  const double s_si = u.to_si(eos_quantity_specific_entropy);
  const double K_internal = 1. / u.to_si(eos_quantity_temperature);
  Til_params m{};
  m.mat_id = e.id;
  m.rho_0 = (float)(p[p_rho_0] / rho_si);
  m.a = (float)p[p_a];
  m.b = (float)p[p_b];
  m.A = (float)(p[p_A] / P_si);
  m.B = (float)(p[p_B] / P_si);
  m.u_0 = (float)(p[p_u_0] / e_si);
  m.u_iv = (float)(p[p_u_iv] / e_si);
  m.u_cv = (float)(p[p_u_cv] / e_si);
  m.alpha = (float)p[p_alpha];
  m.beta = (float)p[p_beta];
  m.eta_min = (float)p[p_eta_min];
  m.eta_zero = (float)p[p_eta_zero];
  m.P_min = (float)(p[p_P_min] / P_si);
  m.C_V = (float)(p[p_C_V] / s_si);
  m.rho_cold_min = (float)(p[p_rho_cold_min] / rho_si);
  m.rho_cold_max = (float)(p[p_rho_cold_max] / rho_si);
  m.rho_min = (float)(p[p_rho_min] / rho_si);
  m.rho_max = (float)(p[p_rho_max] / rho_si);
  m.c_s_min = c_s_floor_fraction * std::sqrt((double)m.A / (double)m.rho_0);
  m.log_T_ref = std::log(K_internal);
  {
    /* The unit conversion must not push a parameter out of float range. */
    const float conv[] = {m.rho_0, m.A, m.u_0, m.u_cv, m.C_V, m.rho_min, m.rho_max,
                          m.rho_cold_min, m.rho_cold_max};
    for (float v : conv)
      if (!(std::isfinite(v) && v > 0.f))
        throw Error(EOS_EINVAL, std::string("Tillotson material ") + std::to_string(e.id) +
                                    ": a parameter leaves the float range in the internal "
                                    "units (" + ctx.units.describe() + ")");
  }

  std::string cache_file, key, why;
  if (!ctx.cache_directory.empty()) {
    const auto t_load = std::chrono::steady_clock::now();
    cache_file = tables::cache::cache_file(ctx.cache_directory, e.id);
    key = cache_key(e, p, u);
    auto st = std::make_unique<TilStorage>();
    Til_params c{};
    /* Room for the whole table, so that spreading u, du/dy out reallocates
     * nothing (a table of another size is rejected by valid()). */
    const Grid g = aligned_grid(std::log((double)m.rho_min), std::log((double)m.rho_max),
                                std::log((double)m.rho_0), isen_nx_min);
    st->isen.reserve(4 * (size_t)g.n * isen_ny);
    if (tables::cache::load(cache_file, key, &c, sizeof c, cache_arrays(*st, st->isen), why) &&
        valid(c, m, *st, st->isen.size(), why)) {
      unpack_u_uy(c, *st);
      attach(c, *st);
      out = c;
      if (ctx.verbose)
        std::fprintf(stderr, "eoskit: Tillotson %d (%s): loaded from cache %s in %.2f ms\n", e.id,
                     e.name, cache_file.c_str(),
                     std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() -
                                                               t_load)
                         .count());
      return st;
    }
    if (ctx.verbose)
      std::fprintf(stderr, "eoskit: Tillotson %d (%s): cache not used (%s): integrating\n", e.id,
                   e.name, why.c_str());
  }

  auto st = std::make_unique<TilStorage>();
  GslHandlerOff gsl_off;
  const auto t_cold_start = std::chrono::steady_clock::now();
  build_cold_curve(e, m, *st);
  const auto t_cold = std::chrono::steady_clock::now();
  build_isentropes(e, m, *st, K_internal);
  const auto t_end = std::chrono::steady_clock::now();
  if (ctx.verbose)
    std::fprintf(stderr,
                 "eoskit: Tillotson %d (%s): cold curve %d nodes in %.3f ms, isentropes %dx%d "
                 "in %.1f ms\n",
                 e.id, e.name, m.cold_n,
                 std::chrono::duration<double, std::milli>(t_cold - t_cold_start).count(), m.isen_nx,
                 isen_ny, std::chrono::duration<double, std::milli>(t_end - t_cold).count());
  m.build_ms_cold_curve = std::chrono::duration<double, std::milli>(t_cold - t_cold_start).count();
  m.build_ms_isentropes = std::chrono::duration<double, std::milli>(t_end - t_cold).count();
  out = m;
  if (!cache_file.empty()) {
    Til_params bare = m;
    attach(bare, TilStorage{});
    tables::cache::big_vector<double> u_uy;
    pack_u_uy(*st, u_uy);
    const bool stored =
        tables::cache::store(cache_file, key, &bare, sizeof bare, cache_arrays(*st, u_uy), why);
    if (ctx.verbose)
      std::fprintf(stderr, "eoskit: Tillotson %d (%s): %s%s\n", e.id, e.name,
                   stored ? "cache written to " : "cache not written: ",
                   stored ? cache_file.c_str() : why.c_str());
  }
  return st;
}

}  // namespace

std::unique_ptr<MaterialStorage> build_tillotson(const BuildContext &ctx, Til_params &out) {
  auto st = build_tillotson_material(ctx, out);
  apply_soundspeed_choice(ctx, out);
  return st;
}

}  // namespace eoskit::planetary
