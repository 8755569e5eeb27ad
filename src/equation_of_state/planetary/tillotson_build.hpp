/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the parts of a Tillotson build shared by its files (private to
 * the library): SWIFT's 18 parameters, the storage of the tabulated cold
 * curve and isentropes, the grids and the integration tolerances.
 *   tillotson_params.cpp      presets, validation, SWIFT's custom file
 *   tillotson_cold_curve.cpp  the cold curve (GSL rk8pd)
 *   tillotson_isentropes.cpp  the isentropes (fixed-step dp5, adaptive redo)
 *   tillotson_build.cpp       build_Til() and its HDF5 cache entry
 * See doc/tillotson.md. */
#ifndef EOSKIT_PLANETARY_TILLOTSON_BUILD_HPP
#define EOSKIT_PLANETARY_TILLOTSON_BUILD_HPP

#include <array>
#include <cmath>
#include <mutex>
#include <string>
#include <vector>

#include <gsl/gsl_errno.h>

#include "builders.hpp"
#include "eos/error.hpp"
#include "registry.hpp"
#include "tables/table_cache.hpp"
#include "tillotson.h"

namespace eoskit::planetary::til {

/* SWIFT's parameters, SI, in SWIFT's order (that of the custom file). */
constexpr int n_par = 18;
enum {
  p_rho_0, p_a, p_b, p_A, p_B, p_u_0, p_u_iv, p_u_cv, p_alpha, p_beta,
  p_eta_min, p_eta_zero, p_P_min, p_C_V, p_rho_cold_min, p_rho_cold_max, p_rho_min, p_rho_max
};
inline const char *const par_name[n_par] = {
    "rho_0", "a", "b", "A", "B", "u_0", "u_iv", "u_cv", "alpha", "beta",
    "eta_min", "eta_zero", "P_min", "C_V", "rho_cold_min", "rho_cold_max", "rho_min", "rho_max"};
inline const char *const par_unit[n_par] = {
    "kg/m^3", "-", "-", "Pa", "Pa", "J/kg", "J/kg", "J/kg", "-", "-",
    "-", "-", "Pa", "J/K/kg", "kg/m^3", "kg/m^3", "kg/m^3", "kg/m^3"};

using TilSI = std::array<double, n_par>;

/* SWIFT's parameters of preset material id (100-104); false for others. */
bool preset(int id, TilSI &p);

/* Where each parameter came from, for messages. */
struct Origin {
  std::string file;            /* empty for the built-in presets */
  std::array<int, n_par> line{};
  std::array<std::string, n_par> text{};
};

/* Every parameter finite and representable in float, signs and order;
 * throws EOS_EINVAL naming the parameter (and file and line, if any). */
void validate(const TilSI &p, const Origin &o);

/* Reads SWIFT's custom Tillotson file named by key (format in
 * tillotson_params.cpp); throws EOS_EFILE / EOS_EPARSE with file and line. */
TilSI read_custom(const std::string &path, const std::string &key, Origin &o);

struct TilStorage : MaterialStorage {
  std::vector<double> cold_u, cold_ux, cold_uxx_r, cold_uxx_l;
  tables::cache::big_vector<double> isen;
};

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
inline Grid aligned_grid(double x_lo, double x_hi, double x_0, int n_min) {
  Grid g;
  g.dx = (x_hi - x_lo) / (n_min - 1);
  g.i0 = (int)std::ceil((x_0 - x_lo) / g.dx - 1e-9);
  g.x_lo = x_0 - g.i0 * g.dx;
  g.n = (int)std::ceil((x_hi - g.x_lo) / g.dx - 1e-9) + 1;
  if (g.n < g.i0 + 1) g.n = g.i0 + 1;
  return g;
}

[[noreturn]] void integration_failed(const RegistryEntry &e, const char *what, double x,
                                     int status);

/* Keeps GSL's abort-on-error handler off while we integrate.  The handler
 * is process-wide and eos_init builds materials concurrently, so the first
 * integration to start turns it off and the last to end restores it. */
class GslHandlerOff {
 public:
  GslHandlerOff();
  ~GslHandlerOff();
  GslHandlerOff(const GslHandlerOff &) = delete;
  GslHandlerOff &operator=(const GslHandlerOff &) = delete;
};

/* The cold curve on cold_n nodes in ln rho over [min(rho_cold_min,
 * rho_min), max(rho_cold_max, rho_max)]: one pass up from rho_0, one down. */
void build_cold_curve(const RegistryEntry &e, Til_params &m, TilStorage &st);

/* The isentropes y_j = ln T_0 (T_0 their temperature at rho_0, so u(rho_0)
 * = C_V T_0), integrated up and down from rho_0 over isen_nx nodes in
 * ln rho on [rho_min, rho_max], with du/dy alongside. */
void build_isentropes(const RegistryEntry &e, Til_params &m, TilStorage &st, double K_internal);

/* du/dx = P / rho and d2u/dxdy = (dP/du) v / rho at every node from its u
 * and v = du/dy: the ODE's right-hand side there.  A build and a cache load
 * (which stores only u and v) both call this, so they give the same bits. */
void fill_node_derivatives(const Til_params &m, double *isen);

}  // namespace eoskit::planetary::til

#endif /* EOSKIT_PLANETARY_TILLOTSON_BUILD_HPP */
