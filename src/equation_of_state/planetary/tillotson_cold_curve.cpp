/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the Tillotson cold curve u_cold(rho), du/dln(rho) = P(rho, u) / rho
 * from u_cold(rho_0) = 0, with GSL's adaptive rk8pd (Prince-Dormand 8(9)),
 * and the GSL error-handler guard both integrations use. */
#include <cmath>
#include <mutex>
#include <string>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "tillotson_build.hpp"

namespace eoskit::planetary::til {

namespace {

/* du/dx = P(rho, u) / rho with x = ln rho (the cold curve). */
int cold_rhs(double x, const double y[], double f[], void *params) {
  const auto *m = static_cast<const Til_params *>(params);
  const double rho = std::exp(x);
  f[0] = til_P_d(m, rho, y[0], nullptr, nullptr) / rho;
  return GSL_SUCCESS;
}

std::mutex &handler_mutex() {
  static std::mutex m;
  return m;
}
int handler_depth = 0;                     /* guarded by handler_mutex() */
gsl_error_handler_t *handler_saved = nullptr; /* guarded by handler_mutex() */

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

}  // namespace

/* Keeps GSL's abort-on-error handler off while we integrate.  The handler
 * is process-wide and eos_init builds materials concurrently, so the first
 * integration to start turns it off and the last to end restores it. */
GslHandlerOff::GslHandlerOff() {
  const std::lock_guard<std::mutex> lock(handler_mutex());
  if (handler_depth++ == 0) handler_saved = gsl_set_error_handler_off();
}
GslHandlerOff::~GslHandlerOff() {
  const std::lock_guard<std::mutex> lock(handler_mutex());
  if (--handler_depth == 0) gsl_set_error_handler(handler_saved);
}

void integration_failed(const RegistryEntry &e, const char *what, double x, int status) {
  throw Error(EOS_ENOCONV, std::string("Tillotson material ") + std::to_string(e.id) + " (" +
                               e.name + "): integrating the " + what + " failed at rho = " +
                               std::to_string(std::exp(x)) + " (internal units): " +
                               gsl_strerror(status));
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

}  // namespace eoskit::planetary::til
