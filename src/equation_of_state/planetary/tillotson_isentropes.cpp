/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the Tillotson isentropes, du = (P / rho^2) drho at constant s, all
 * together as one vector ODE with fixed 5th-order Dormand-Prince steps, the
 * cells with a kink or a large error estimate redone with step-size
 * control.  See doc/tillotson.md. */
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "tillotson_build.hpp"

namespace eoskit::planetary::til {

namespace {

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

}  // namespace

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

}  // namespace eoskit::planetary::til
