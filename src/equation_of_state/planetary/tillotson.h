/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the Tillotson family (MaterialIDs 100-104 and the custom 190-199),
 * in the planetary kernel signature f(a, b, params).  See doc/tillotson.md.
 *
 * P(rho, u) is SWIFT's formula, evaluated in float exactly as SWIFT does
 * (same branches, the water/ice taper for eta_zero < eta < eta_min, the
 * P_min floor).  Everything else is computed in double from the same
 * formula and its analytic derivatives, so that the family is
 * thermodynamically consistent:
 *   c_s^2 = dP/drho|_u + (P / rho^2) dP/du|_rho        (floored at c_s_min)
 *   u_cold(rho):  du/drho = P(rho, u) / rho^2,  u_cold(rho_0) = 0
 *   T = (u - u_cold(rho)) / C_V,  floored at 0 (as SWIFT)
 *   isentropes:  du = (P / rho^2) drho at constant s, labelled by the
 *   temperature T_0 they have at rho_0:  s = C_V ln(T_0 / 1 K).
 * The cold curve and the isentropes are tabulated by the library
 * (tillotson_build.cpp) and interpolated here with cubic / bicubic Hermite
 * interpolation using the exact derivatives at the nodes.
 *
 * Input policy (every kernel returns a finite value for finite input, and
 * NaN for a NaN input): rho <= 0 is read as a tiny positive density, u < 0
 * as u = 0 in P(rho, u) and its derivatives (the formula has a pole at
 * u = -u_0 eta^2), results are clamped to +-FLT_MAX.  No allocation, no
 * I/O, no abort. */
#ifndef EOSKIT_PLANETARY_TILLOTSON_H
#define EOSKIT_PLANETARY_TILLOTSON_H

#include <float.h>
#include <stddef.h>
#include <math.h>

#include "../../eos.h"
#include "../../inline.h"

/* One Tillotson material, internal units.  The arrays belong to the library
 * (kept alive until eos_clean). */
struct Til_params {
  /* SWIFT's parameters. */
  float rho_0, a, b, A, B, u_0, u_iv, u_cv, alpha, beta;
  float eta_min, eta_zero, P_min, C_V;
  float rho_cold_min, rho_cold_max, rho_min, rho_max;
  int mat_id;
  /* Sound-speed floor (see doc/tillotson.md). */
  double c_s_min;
  /* Non-zero: SWIFT's c_s instead (EoS:planetary_soundspeed: swift). */
  int soundspeed_swift;
  /* ln(1 K in internal temperature units): s = C_V (y - log_T_ref). */
  double log_T_ref;
  /* Cold curve: nodes x_i = cold_x0 + i cold_dx (x = ln rho), values u,
   * du/dx = P / rho and d2u/dx2 = dP/drho|_curve - P / rho (quintic Hermite),
   * the latter as limits from the right (uxx_r) and from the left (uxx_l)
   * of each node, since P has kinks at nodes (rho_0 is one). */
  int cold_n;
  double cold_x0, cold_dx, cold_inv_dx;
  const double *cold_u, *cold_ux, *cold_uxx_r, *cold_uxx_l;
  /* Isentropes: node (i, j) at x_i = isen_x0 + i isen_dx, y_j = isen_y0 +
   * j isen_dy with y = ln(T_0) (internal units); isen[4 (i ny + j) + k] for
   * k = 0..3: u, du/dx, du/dy, d2u/dxdy. */
  int isen_nx, isen_ny;
  double isen_x0, isen_dx, isen_inv_dx, isen_y0, isen_dy, isen_inv_dy;
  const double *isen;
  /* Diagnostics of the build (milliseconds), not read by the kernels. */
  double build_ms_cold_curve, build_ms_isentropes;
};

/* ------------------------------------------------------------------------ */
/* Small helpers (double).                                                  */

/* Clamps to the finite float range (NaN stays NaN). */
static inline float til_to_float(double x) {
  if (x > (double)FLT_MAX) return FLT_MAX;
  if (x < -(double)FLT_MAX) return -FLT_MAX;
  return (float)x;
}

/* The smallest density the double formulas use: below it (and for rho <= 0)
 * rho is read as this.  Far below any physical density, far above
 * underflow of eta^2. */
static inline double til_rho_floor(const struct Til_params *m) {
  return 1e-30 * (double)m->rho_0;
}

/* ln rho for the tables, with the same floor. */
static inline double til_log_rho(const struct Til_params *m, double rho) {
  const double r = rho > til_rho_floor(m) ? rho : til_rho_floor(m);
  return log(r);
}

/* SWIFT's P(rho, u) in double with its analytic derivatives dP/drho|_u and
 * dP/du|_rho (either pointer may be NULL).  Branches as SWIFT: cold/condensed
 * if eta > 1 or u < u_iv, hot/expanded if eta < 1 and u > u_cv, else the
 * linear blend in u (whose u-derivative includes (P_e - P_c) / (u_cv -
 * u_iv)); taper factor f(eta) on P_c; floor P_min (derivatives 0 there). */
static inline double til_P_d(const struct Til_params *m, double rho, double u,
                             double *dPdrho, double *dPdu) {
  const double rho_0 = m->rho_0, a = m->a, b = m->b, A = m->A, B = m->B;
  const double u_0 = m->u_0, u_iv = m->u_iv, u_cv = m->u_cv;
  const double alpha = m->alpha, beta = m->beta;
  const double eta_min = m->eta_min, eta_zero = m->eta_zero;
  double Pc, Pc_r, Pc_u, Pe, Pe_r, Pe_u, P, P_r, P_u;
  if (!(rho > til_rho_floor(m))) rho = til_rho_floor(m);
  if (!(u > 0.)) u = 0.;
  {
    const double eta = rho / rho_0;
    const double mu = eta - 1.;
    const double nu = 1. / eta - 1.;
    const double wm1 = u / (u_0 * eta * eta); /* w - 1 */
    const double w = wm1 + 1.;
    const double wi = 1. / w;
    const double wi2 = wi * wi;
    /* dw/drho = -2 (w - 1) / rho, dw/du = (w - 1) / u = 1 / (u_0 eta^2). */
    const double bru = b * rho * u;

    const int cold = 1. < eta || u < u_iv;
    const int hot = !cold && eta < 1. && u_cv < u;
    Pc = Pc_r = Pc_u = Pe = Pe_r = Pe_u = 0.;
    /* Only the branches that are used are evaluated (same expressions). */
    if (!hot) {
      /* Condensed or cold: P_c0 and the taper factor f. */
      const double Pc0 = (a + b * wi) * rho * u + A * mu + B * mu * mu;
      const double Pc0_r =
          (a + b * wi) * u + 2. * b * u * wm1 * wi2 + (A + 2. * B * mu) / rho_0;
      const double Pc0_u = (a + b * wi) * rho - b * rho * wm1 * wi2;
      if (eta < eta_zero) {
        Pc = Pc_r = Pc_u = 0.;
      } else if (eta < eta_min) {
        const double D = eta_min - eta_zero;
        const double f = (eta - eta_zero) / D;
        Pc = Pc0 * f;
        Pc_r = Pc0_r * f + Pc0 / (D * rho_0);
        Pc_u = Pc0_u * f;
      } else {
        Pc = Pc0;
        Pc_r = Pc0_r;
        Pc_u = Pc0_u;
      }
    }

    if (!cold) {
      /* Expanded and hot: P_e = a rho u + G E_a, G = b rho u / w + A mu E_b. */
      const double Eb = exp(-beta * nu);
      const double Ea = exp(-alpha * nu * nu);
      /* d nu / drho = -1 / (rho eta). */
      const double G = bru * wi + A * mu * Eb;
      const double G_r = b * u * wi + 2. * b * u * wm1 * wi2 + A * Eb / rho_0 +
                         A * mu * beta * Eb / (rho * eta);
      const double G_u = b * rho * wi - b * rho * wm1 * wi2;
      const double Ea_r = 2. * alpha * nu * Ea / (rho * eta);
      Pe = a * rho * u + G * Ea;
      Pe_r = a * u + G_r * Ea + G * Ea_r;
      Pe_u = a * rho + G_u * Ea;
    }

    if (cold) {
      P = Pc;
      P_r = Pc_r;
      P_u = Pc_u;
    } else if (hot) {
      P = Pe;
      P_r = Pe_r;
      P_u = Pe_u;
    } else {
      const double D = u_cv - u_iv;
      P = ((u - u_iv) * Pe + (u_cv - u) * Pc) / D;
      P_r = ((u - u_iv) * Pe_r + (u_cv - u) * Pc_r) / D;
      P_u = ((u - u_iv) * Pe_u + (u_cv - u) * Pc_u + Pe - Pc) / D;
    }
  }
  if (!(P >= (double)m->P_min)) {
    P = m->P_min;
    P_r = P_u = 0.;
  }
  if (dPdrho) *dPdrho = P_r;
  if (dPdu) *dPdu = P_u;
  return P;
}

/* ------------------------------------------------------------------------ */
/* Bracketed root finding (Brent's method), double.                         */

enum til_root_kind {
  til_root_u_from_P = 0,   /* x = u:       P(rho, x) - target */
  til_root_rho_from_PT,    /* x = ln rho:  P(rho, u_cold(rho) + C_V T) - target */
  til_root_rho_from_Pu,    /* x = ln rho:  P(rho, u) - target */
  til_root_isen_cell       /* x in [0, 1]: cubic Hermite in a cell - target */
};

struct til_root_ctx {
  const struct Til_params *mat;
  int kind;
  double rho, u, T, target;
  double F0, G0, F1, G1, h; /* the cubic of til_root_isen_cell */
};

/* The context of one inverse (u from P, rho from (P, T) or (P, u)); the
 * cubic of til_root_isen_cell unused. */
static inline struct til_root_ctx til_root_ctx_make(const struct Til_params *m, int kind,
                                                   double rho, double u, double T,
                                                   double target) {
  struct til_root_ctx c;
  c.mat = m;
  c.kind = kind;
  c.rho = rho;
  c.u = u;
  c.T = T;
  c.target = target;
  c.F0 = c.G0 = c.F1 = c.G1 = c.h = 0.;
  return c;
}

/* Counts the residual evaluations of the root finders where a benchmark
 * defines it (bench/accuracy/eval_counts.cpp); nothing by default. */
#ifndef TIL_COUNT_EVAL
#define TIL_COUNT_EVAL() ((void)0)
#endif

/* Iteration bound of til_brent (each iteration is one evaluation). */
#define TIL_BRENT_MAX_ITER 100

static inline double til_u_cold_d(const struct Til_params *m, double rho);

/* Cubic Hermite on [0, 1]: values F0, F1, slopes h G0, h G1. */
static inline double til_hermite(double F0, double G0, double F1, double G1, double h,
                                 double t) {
  const double t2 = t * t, omt = 1. - t;
  return (1. + 2. * t) * omt * omt * F0 + t * omt * omt * h * G0 + t2 * (3. - 2. * t) * F1 +
         t2 * (t - 1.) * h * G1;
}

static inline double til_residual(const struct til_root_ctx *c, double x) {
  const struct Til_params *m = c->mat;
  TIL_COUNT_EVAL();
  switch (c->kind) {
    case til_root_u_from_P:
      return til_P_d(m, c->rho, x, NULL, NULL) - c->target;
    case til_root_rho_from_PT: {
      const double r = exp(x);
      return til_P_d(m, r, til_u_cold_d(m, r) + (double)m->C_V * c->T, NULL, NULL) - c->target;
    }
    case til_root_rho_from_Pu:
      return til_P_d(m, exp(x), c->u, NULL, NULL) - c->target;
    default:
      return til_hermite(c->F0, c->G0, c->F1, c->G1, c->h, x) - c->target;
  }
}

/* A root of the residual in [a, b], where fa = f(a) and fb = f(b) have
 * opposite signs (or one is 0), to |dx| <= 2 DBL_EPSILON |x| + xtol, in at
 * most TIL_BRENT_MAX_ITER evaluations (Brent 1973: inverse quadratic /
 * secant steps safeguarded by bisection). */
static inline double til_brent(const struct til_root_ctx *ctx, double a, double b, double fa,
                               double fb, double xtol) {
  double c, fc, d, e;
  int it;
  if (fa == 0.) return a;
  if (fb == 0.) return b;
  c = a;
  fc = fa;
  d = e = b - a;
  for (it = 0; it < TIL_BRENT_MAX_ITER; ++it) {
    double tol, mid;
    if ((fb > 0.) == (fc > 0.)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (fabs(fc) < fabs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    tol = 2. * DBL_EPSILON * fabs(b) + 0.5 * xtol;
    mid = 0.5 * (c - b);
    if (fabs(mid) <= tol || fb == 0.) return b;
    if (fabs(e) < tol || fabs(fa) <= fabs(fb)) {
      d = e = mid;
    } else {
      double p, q, r;
      const double s = fb / fa;
      if (a == c) {
        p = 2. * mid * s;
        q = 1. - s;
      } else {
        q = fa / fc;
        r = fb / fc;
        p = s * (2. * mid * q * (q - r) - (b - a) * (r - 1.));
        q = (q - 1.) * (r - 1.) * (s - 1.);
      }
      if (p > 0.)
        q = -q;
      else
        p = -p;
      if (2. * p < fmin(3. * mid * q - fabs(tol * q), fabs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = e = mid;
      }
    }
    a = b;
    fa = fb;
    b += fabs(d) > tol ? d : (mid > 0. ? tol : -tol);
    fb = til_residual(ctx, b);
  }
  return b;
}

/* ------------------------------------------------------------------------ */
/* Cold curve.                                                              */

/* Quintic Hermite on [0, 1] (values, first and second derivatives at both
 * ends, h the cell width): error O(h^6) where the curve is smooth. */
static inline double til_hermite5(double y0, double d0, double s0, double y1, double d1,
                                  double s1, double h, double t) {
  const double t2 = t * t, t3 = t2 * t, t4 = t3 * t, t5 = t4 * t;
  const double h0 = 1. - 10. * t3 + 15. * t4 - 6. * t5;
  const double h1 = t - 6. * t3 + 8. * t4 - 3. * t5;
  const double h2 = 0.5 * (t2 - 3. * t3 + 3. * t4 - t5);
  const double h3 = 10. * t3 - 15. * t4 + 6. * t5;
  const double h4 = -4. * t3 + 7. * t4 - 3. * t5;
  const double h5 = 0.5 * (t3 - 2. * t4 + t5);
  return h0 * y0 + h1 * h * d0 + h2 * h * h * s0 + h3 * y1 + h4 * h * d1 + h5 * h * h * s1;
}

/* u_cold(rho): quintic Hermite in x = ln rho on the tabulated nodes (the
 * ODE gives u' and u'' exactly there); outside the table, linear in ln rho
 * with the end slope P / rho (C1). */
static inline double til_u_cold_x(const struct Til_params *m, double x);

static inline double til_u_cold_d(const struct Til_params *m, double rho) {
  return til_u_cold_x(m, til_log_rho(m, rho));
}

/* u_cold at x = ln rho (til_u_cold_d without the log). */
static inline double til_u_cold_x(const struct Til_params *m, double x) {
  const double q = (x - m->cold_x0) * m->cold_inv_dx;
  const int n = m->cold_n;
  if (!(q > 0.)) return m->cold_u[0] + m->cold_ux[0] * (x - m->cold_x0);
  if (!(q < (double)(n - 1)))
    return m->cold_u[n - 1] + m->cold_ux[n - 1] * (x - (m->cold_x0 + (n - 1) * m->cold_dx));
  {
    const int i = (int)q;
    const double t = q - i;
    return til_hermite5(m->cold_u[i], m->cold_ux[i], m->cold_uxx_r[i], m->cold_u[i + 1],
                        m->cold_ux[i + 1], m->cold_uxx_l[i + 1], m->cold_dx, t);
  }
}

/* u_cold at x = ln rho and du_cold/dx (*dudx): the same interpolant and
 * its derivative (the quintic Hermite basis differentiated; the end slope
 * outside the table). */
static inline double til_u_cold_x_dx(const struct Til_params *m, double x, double *dudx) {
  const double q = (x - m->cold_x0) * m->cold_inv_dx;
  const int n = m->cold_n;
  if (!(q > 0.) || !(q < (double)(n - 1))) {
    *dudx = m->cold_ux[q > 0. ? n - 1 : 0];
    return til_u_cold_x(m, x);
  }
  {
    const int i = (int)q;
    const double t = q - i, t2 = t * t, t3 = t2 * t, t4 = t3 * t, h = m->cold_dx;
    const double y0 = m->cold_u[i], d0 = m->cold_ux[i], s0 = m->cold_uxx_r[i];
    const double y1 = m->cold_u[i + 1], d1 = m->cold_ux[i + 1], s1 = m->cold_uxx_l[i + 1];
    const double g0 = -30. * t2 + 60. * t3 - 30. * t4;
    const double g1 = 1. - 18. * t2 + 32. * t3 - 15. * t4;
    const double g2 = 0.5 * (2. * t - 9. * t2 + 12. * t3 - 5. * t4);
    const double g4 = -12. * t2 + 28. * t3 - 15. * t4;
    const double g5 = 0.5 * (3. * t2 - 8. * t3 + 5. * t4);
    *dudx = (g0 * (y0 - y1)) * m->cold_inv_dx + g1 * d0 + g2 * h * s0 + g4 * d1 + g5 * h * s1;
    return til_hermite5(y0, d0, s0, y1, d1, s1, h, t);
  }
}

/* ------------------------------------------------------------------------ */
/* Isentrope table.                                                         */

/* Value F and y-derivative G of the isentrope j at x (Hermite in x inside
 * the table, linear in x outside it). */
static inline void til_isen_column(const struct Til_params *m, double x, int j, double *F,
                                   double *G) {
  const int nx = m->isen_nx, ny = m->isen_ny;
  const double q = (x - m->isen_x0) * m->isen_inv_dx;
  if (!(q > 0.) || !(q < (double)(nx - 1))) {
    const int i = q > 0. ? nx - 1 : 0;
    const double *n0 = m->isen + 4 * ((long)i * ny + j);
    const double dx = x - (m->isen_x0 + i * m->isen_dx);
    *F = n0[0] + n0[1] * dx;
    *G = n0[2] + n0[3] * dx;
    return;
  }
  {
    const int i = (int)q;
    const double t = q - i, t2 = t * t, omt = 1. - t, h = m->isen_dx;
    const double A0 = (1. + 2. * t) * omt * omt, A1 = t2 * (3. - 2. * t);
    const double C0 = t * omt * omt * h, C1 = t2 * (t - 1.) * h;
    const double *n0 = m->isen + 4 * ((long)i * ny + j);
    const double *n1 = n0 + 4 * ny;
    *F = A0 * n0[0] + C0 * n0[1] + A1 * n1[0] + C1 * n1[1];
    *G = A0 * n0[2] + C0 * n0[3] + A1 * n1[2] + C1 * n1[3];
  }
}

/* u on the isentrope y at x = ln rho (bicubic Hermite).  y below the table
 * is read as its first isentrope; above it, u grows as exp(y) with the end
 * logarithmic slope. */
static inline double til_isen_u(const struct Til_params *m, double x, double y) {
  const int ny = m->isen_ny;
  const double q = (y - m->isen_y0) * m->isen_inv_dy;
  double F0, G0, F1, G1;
  if (!(q > 0.)) {
    til_isen_column(m, x, 0, &F0, &G0);
    return F0;
  }
  if (!(q < (double)(ny - 1))) {
    const double dy = y - (m->isen_y0 + (ny - 1) * m->isen_dy);
    til_isen_column(m, x, ny - 1, &F1, &G1);
    if (F1 > 0. && G1 > 0.) {
      const double e = (G1 / F1) * dy;
      return F1 * exp(e < 700. ? e : 700.);
    }
    return F1 + G1 * dy;
  }
  {
    const int j = (int)q;
    til_isen_column(m, x, j, &F0, &G0);
    til_isen_column(m, x, j + 1, &F1, &G1);
    return til_hermite(F0, G0, F1, G1, m->isen_dy, q - j);
  }
}

/* The isentrope label y with til_isen_u(x, y) = u: binary search over the
 * isentropes (<= log2(ny) + 1 steps), then Brent on the cell's cubic. */
static inline double til_isen_y(const struct Til_params *m, double x, double u) {
  const int ny = m->isen_ny;
  double F0, G0, F1, G1;
  int lo = 0, hi = ny - 1;
  til_isen_column(m, x, 0, &F0, &G0);
  if (!(u > F0)) return m->isen_y0;
  til_isen_column(m, x, ny - 1, &F1, &G1);
  if (!(u < F1)) {
    const double y_end = m->isen_y0 + (ny - 1) * m->isen_dy;
    if (F1 > 0. && G1 > 0.) return y_end + log(u / F1) / (G1 / F1);
    return G1 > 0. ? y_end + (u - F1) / G1 : y_end;
  }
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    double Fm, Gm;
    til_isen_column(m, x, mid, &Fm, &Gm);
    if (Fm <= u)
      lo = mid;
    else
      hi = mid;
  }
  {
    struct til_root_ctx c;
    double t;
    til_isen_column(m, x, lo, &F0, &G0);
    til_isen_column(m, x, hi, &F1, &G1);
    c.mat = m;
    c.kind = til_root_isen_cell;
    c.rho = c.u = c.T = 0.;
    c.target = u;
    c.F0 = F0;
    c.G0 = G0;
    c.F1 = F1;
    c.G1 = G1;
    c.h = m->isen_dy;
    t = til_brent(&c, 0., 1., F0 - u, F1 - u, 1e-15);
    return m->isen_y0 + (lo + t) * m->isen_dy;
  }
}

/* ------------------------------------------------------------------------ */
/* The double-precision functions the float kernels round.                  */

/* c_s(rho, u) = sqrt(dP/drho|_u + P / rho^2 dP/du|_rho), >= c_s_min. */
/* SWIFT's c_s (EoS:planetary_soundspeed: swift), float, in SWIFT's order of
 * operations.  Per branch, with w = u/(u_0 eta^2) + 1, mu = eta - 1,
 * nu = 1/eta - 1, E_a = exp(-alpha nu^2), E_b = exp(-beta nu), P_c tapered
 * as in P:
 *   c_c^2 = P_c/rho (1 + a + b/w) + b (w-1)/w^2 (2u - P_c/rho) + (A + B (eta^2-1))/rho,
 *   c_e^2 = P_e/rho (1 + a + b E_a/w) + [b rho u/(w^2 eta^2) ((2u - P_e/rho)/(rho u_0)
 *           + 2 alpha nu w/rho_0) + A/rho_0 (1 + mu/eta^2 (beta + 2 alpha nu - eta)) E_b] E_a;
 * blended linearly in u over the hybrid range, like P; c^2 >= A/rho_0. */
EOS_INLINE float Til_soundspeed_swift(float rho, float u, const struct Til_params *m) {
  if (isunordered(rho, u)) return rho + u; /* NaN in, NaN out */
  const float inv_rho_0 = 1.f / m->rho_0;
  const float eta = rho * inv_rho_0;
  const float inv_rho = 1.f / rho;
  const float eta2 = eta * eta;
  const float mu = eta - 1.f;
  const float nu = 1.f / eta - 1.f;
  const float w = u / (m->u_0 * eta2) + 1.f;
  const float inv_w = 1.f / w;
  const float inv_w2 = inv_w * inv_w;
  const float E_b = expf(-m->beta * nu);
  const float E_a = expf(-m->alpha * nu * nu);
  float P_c = (m->a + m->b * inv_w) * rho * u + m->A * mu + m->B * mu * mu;
  float P_e, c2_c, c2_e, c2;
  if (eta < m->eta_zero)
    P_c = 0.f;
  else if (eta < m->eta_min)
    P_c *= (eta - m->eta_zero) / (m->eta_min - m->eta_zero);
  c2_c = P_c * inv_rho * (1.f + m->a + m->b * inv_w) +
         m->b * (w - 1.f) * inv_w2 * (2.f * u - P_c * inv_rho) +
         inv_rho * (m->A + m->B * (eta2 - 1.f));
  P_e = m->a * rho * u + (m->b * rho * u * inv_w + m->A * mu * E_b) * E_a;
  c2_e = P_e * inv_rho * (1.f + m->a + m->b * inv_w * E_a) +
         (m->b * rho * u * inv_w2 / eta2 *
              (inv_rho / m->u_0 * (2.f * u - P_e * inv_rho) + 2.f * m->alpha * nu * w * inv_rho_0) +
          m->A * inv_rho_0 * (1.f + mu / eta2 * (m->beta + 2.f * m->alpha * nu - eta)) * E_b) *
             E_a;
  if ((1.f < eta) || (u < m->u_iv))
    c2 = c2_c;
  else if ((eta < 1.f) && (m->u_cv < u))
    c2 = c2_e;
  else
    c2 = ((u - m->u_iv) * c2_e + (m->u_cv - u) * c2_c) / (m->u_cv - m->u_iv);
  /* eos_maxf is fmaxf here (the bound is never NaN): a NaN c2 gives A/rho_0. */
  return eos_minf(sqrtf(eos_maxf(c2, m->A * inv_rho_0)), FLT_MAX);
}

static inline double til_soundspeed_d(const struct Til_params *m, double rho, double u) {
  double P_r, P_u, c2;
  if (m->soundspeed_swift) return Til_soundspeed_swift((float)rho, (float)u, m);
  const double r = rho > til_rho_floor(m) ? rho : til_rho_floor(m);
  const double P = til_P_d(m, r, u, &P_r, &P_u);
  c2 = P_r + P / (r * r) * P_u;
  if (!(c2 > m->c_s_min * m->c_s_min)) return m->c_s_min;
  return sqrt(c2);
}

/* T(rho, u) = (u - u_cold(rho)) / C_V, 0 below the cold curve. */
static inline double til_temperature_d(const struct Til_params *m, double rho, double u) {
  /* eos_max, not a ternary: GCC makes the latter a branch that mispredicts
   * on states either side of the cold curve (2x slower, measured). */
  return eos_max((u - til_u_cold_d(m, rho)) / (double)m->C_V, 0.);
}

/* s(rho, u) = C_V (y - ln T_ref), y the isentrope through (rho, u); states
 * at or below the first tabulated isentrope get its label. */
static inline double til_entropy_d(const struct Til_params *m, double rho, double u) {
  return (double)m->C_V * (til_isen_y(m, til_log_rho(m, rho), u) - m->log_T_ref);
}

/* u(rho, s): inverse of til_entropy_d. */
static inline double til_internal_energy_from_entropy_d(const struct Til_params *m, double rho,
                                                        double s) {
  return til_isen_u(m, til_log_rho(m, rho), s / (double)m->C_V + m->log_T_ref);
}

/* Number of samples of the hybrid range in til_internal_energy_from_pressure_d. */
#define TIL_HYBRID_SAMPLES 16
/* Upward bracket expansions (x16 each) above max(u_cv, u_0). */
#define TIL_U_EXPANSIONS 40

/* u(rho, P): the smallest u >= 0 with P(rho, u) = P.  P(rho, u) increases
 * with u on the cold and hot branches; on the hybrid blend it may not, so
 * [u_iv, u_cv] is sampled.  P <= P(rho, 0): 0.  P above P(rho, u_max): u_max
 * (u_max = 16^40 max(u_cv, u_0)). */
static inline double til_internal_energy_from_pressure_d(const struct Til_params *m,
                                                         double rho, double P) {
  struct til_root_ctx c;
  double u_lo = 0., f_lo, u_hi, f_hi;
  int k;
  c = til_root_ctx_make(m, til_root_u_from_P, rho, 0., 0., P);
  f_lo = til_residual(&c, 0.);
  if (!(f_lo < 0.)) return 0.;
  /* Candidate bracket ends: u_iv, the hybrid samples, u_cv, then x16. */
  for (k = 0; k <= TIL_HYBRID_SAMPLES + TIL_U_EXPANSIONS; ++k) {
    if (k <= TIL_HYBRID_SAMPLES)
      u_hi = (double)m->u_iv + ((double)m->u_cv - (double)m->u_iv) * k / TIL_HYBRID_SAMPLES;
    else
      u_hi = eos_max((double)m->u_cv, (double)m->u_0) * pow(16., k - TIL_HYBRID_SAMPLES);
    if (!(u_hi > u_lo)) continue;
    f_hi = til_residual(&c, u_hi);
    if (f_hi >= 0.) return til_brent(&c, u_lo, u_hi, f_lo, f_hi, 1e-300);
    u_lo = u_hi;
    f_lo = f_hi;
  }
  return u_lo;
}

/* Samples of the isotherm in til_density_from_pressure_and_temperature_d. */
#define TIL_ISOTHERM_SAMPLES 64

/* rho(P, T) on [rho_min, rho_max], the reference (sampling) method: the
 * highest density at which the isotherm P(rho, u_cold(rho) + C_V T) rises
 * through P, sampled at 64 points from the top (the unique one where
 * the isotherm is monotonic).  P above the whole isotherm: rho_max; below:
 * rho_min. */
static inline double til_density_from_pressure_and_temperature_scan_d(const struct Til_params *m,
                                                                 double P, double T) {
  struct til_root_ctx c;
  const double x_lo = log((double)m->rho_min), x_hi = log((double)m->rho_max);
  const double dx = (x_hi - x_lo) / (TIL_ISOTHERM_SAMPLES - 1);
  double x1 = x_hi, f1;
  int k;
  c = til_root_ctx_make(m, til_root_rho_from_PT, 0., 0., T > 0. ? T : 0., P);
  f1 = til_residual(&c, x_hi);
  if (f1 <= 0.) return m->rho_max;
  for (k = TIL_ISOTHERM_SAMPLES - 2; k >= 0; --k) {
    const double x0 = k == 0 ? x_lo : x_lo + k * dx;
    const double f0 = til_residual(&c, x0);
    if (f0 <= 0.) return exp(til_brent(&c, x0, x1, f0, f1, 1e-13));
    x1 = x0;
    f1 = f0;
  }
  return m->rho_min;
}

/* Outward bracket steps on each side in
 * til_density_from_pressure_and_internal_energy_d: TIL_RHO_FINE_STEPS steps
 * of 0.005 in ln rho (+-10%), then steps doubling up to TIL_RHO_EXPANSIONS. */
#define TIL_RHO_FINE_STEPS 20
#define TIL_RHO_EXPANSIONS 36

/* rho(P, u), the reference (sampling) method, SWIFT's semantics: the
 * density nearest to rho_ref (in ln rho) with P(rho, u) = P within
 * [rho_min, rho_max]; rho_sph if P <= P_min (every density on the floor
 * would do) or if there is none. */
static inline double til_density_from_pressure_and_internal_energy_scan_d(
    const struct Til_params *m, double P, double u, double rho_ref, double rho_sph) {
  struct til_root_ctx c;
  const double x_min = log((double)m->rho_min), x_max = log((double)m->rho_max);
  double x_r, f_r, best_a = 0., best_b = 0., fa_best = 0., fb_best = 0., best_d = HUGE_VAL;
  int side;
  if (!(P > (double)m->P_min)) return rho_sph;
  c = til_root_ctx_make(m, til_root_rho_from_Pu, 0., u, 0., P);
  x_r = rho_ref > 0. ? log(rho_ref) : x_min;
  if (!(x_r > x_min)) x_r = x_min;
  if (!(x_r < x_max)) x_r = x_max;
  f_r = til_residual(&c, x_r);
  if (f_r == 0.) return exp(x_r);
  for (side = -1; side <= 1; side += 2) {
    double xa = x_r, fa = f_r, step = 0.005;
    int k;
    for (k = 0; k < TIL_RHO_EXPANSIONS; ++k, step *= k > TIL_RHO_FINE_STEPS ? 2. : 1.) {
      double xb = xa + side * step, fb;
      if (side < 0 && xb < x_min) xb = x_min;
      if (side > 0 && xb > x_max) xb = x_max;
      if (xb == xa) break;
      fb = til_residual(&c, xb);
      if ((fa > 0.) != (fb > 0.) || fb == 0.) {
        const double d = fabs(xa - x_r);
        if (d < best_d) {
          best_d = d;
          best_a = xa;
          best_b = xb;
          fa_best = fa;
          fb_best = fb;
        }
        break;
      }
      xa = xb;
      fa = fb;
    }
  }
  if (best_d == HUGE_VAL) return rho_sph;
  return exp(til_brent(&c, best_a, best_b, fa_best, fb_best, 1e-13));
}


/* ------------------------------------------------------------------------ */
/* The fast inverses: the same brackets as the sampling methods above, found */
/* with fewer evaluations; where P is known to rise with rho (one root in   */
/* the bracket) the root is found by Newton's method on the analytic        */
/* derivative, elsewhere by the same Brent call (the same root among many). */

/* Iteration bound of til_newton. */
#define TIL_NEWTON_MAX_ITER 100

/* The residual of til_root_rho_from_PT or til_root_rho_from_Pu at x = ln rho
 * and its derivative d/dx: rho dP/drho|_u (+ dP/du|_rho du_cold/dx at
 * constant T). */
static inline double til_residual_dx(const struct til_root_ctx *c, double x, double *dfdx) {
  const struct Til_params *m = c->mat;
  const double r = exp(x);
  double P, P_r, P_u;
  TIL_COUNT_EVAL();
  if (c->kind == til_root_rho_from_PT) {
    double dudx;
    const double u = til_u_cold_x_dx(m, x, &dudx) + (double)m->C_V * c->T;
    P = til_P_d(m, r, u, &P_r, &P_u);
    *dfdx = r * P_r + P_u * dudx;
  } else {
    P = til_P_d(m, r, c->u, &P_r, NULL);
    *dfdx = r * P_r;
  }
  return P - c->target;
}

static inline double til_residual_x(const struct til_root_ctx *c, double x) {
  double d;
  return til_residual_dx(c, x, &d);
}

/* A root in [a, b] (fa = f(a), fb = f(b) of opposite signs or one 0) by
 * Newton's method safeguarded by bisection (rtsafe: a step leaving the
 * bracket, or not halving the step before last, is a bisection), to
 * |dx| <= 4 DBL_EPSILON |x| + xtol, or after a Newton step |dx| <= 1e-7 (the
 * error after it is of order dx^2 f''/f'). */
static inline double til_newton(const struct til_root_ctx *c, double a, double b, double fa,
                                double fb, double xtol) {
  double lo, hi, x, dx, dx_old;
  int it;
  if (fa == 0.) return a;
  if (fb == 0.) return b;
  lo = fa < 0. ? a : b;
  hi = fa < 0. ? b : a;
  x = a - fa * (b - a) / (fb - fa); /* secant start */
  if (!(x > fmin(a, b) && x < fmax(a, b))) x = 0.5 * (a + b);
  dx = dx_old = fabs(b - a);
  for (it = 0; it < TIL_NEWTON_MAX_ITER; ++it) {
    double df;
    const double f = til_residual_dx(c, x, &df);
    double xn;
    if (f == 0.) return x;
    if (f < 0.)
      lo = x;
    else
      hi = x;
    xn = df != 0. ? x - f / df : x;
    dx_old = dx;
    if (df != 0. && (xn - lo) * (xn - hi) <= 0. && fabs(2. * (xn - x)) <= fabs(dx_old)) {
      dx = xn - x;
      x = xn;
      /* Quadratic convergence: after a step of 1e-7 the error is ~1e-14. */
      if (fabs(dx) <= 1e-7) return x;
    } else {
      dx = 0.5 * (hi - lo);
      x = lo + dx;
    }
    /* A Newton step this small (or lost in the rounding of x) is the root. */
    if (fabs(dx) <= 4. * DBL_EPSILON * fabs(x) + xtol) return x;
  }
  return x;
}

/* P(rho, u) rises with rho at fixed u wherever eta > 1, for every u >= 0:
 * there the cold branch is used, and with a, b, B >= 0 and A > 0 each term of
 * P_c rises with rho at fixed u (dP/drho|_u = (a + b/w) u + 2 b u (w-1)/w^2 +
 * (A + 2 B mu)/rho_0 > 0), P_c rises with u (dP/du = a rho + b rho / w^2),
 * the cold curve rises (du_cold/drho = P / rho^2 > 0), so the isotherms rise
 * too; the taper factor and the P_min floor keep that order. */
static inline int til_rises_above_rho_0(const struct Til_params *m) {
  return m->a >= 0.f && m->b >= 0.f && m->A > 0.f && m->B >= 0.f;
}

/* The lowest x > ln rho_0 (with eta = e^x / rho_0 > 1 in double): above it
 * til_rises_above_rho_0 holds. */
static inline double til_x_above_rho_0(const struct Til_params *m) {
  return log((double)m->rho_0) + 4. * DBL_EPSILON * (1. + fabs(log((double)m->rho_0)));
}

/* rho(P, T) on [rho_min, rho_max]: the result of the sampling method
 * (til_density_from_pressure_and_temperature_scan_d) with fewer
 * evaluations.  Where the isotherm rises (til_rises_above_rho_0: every
 * sample above rho_0) and the lowest sample above rho_0 lies below P, the
 * highest crossing is the only one above that sample: Newton in [that
 * sample, rho_max].  Otherwise the samples below it are scanned from the
 * top and the crossing solved as before. */
static inline double til_density_from_pressure_and_temperature_d(const struct Til_params *m,
                                                                 double P, double T) {
  struct til_root_ctx c;
  const double x_lo = log((double)m->rho_min), x_hi = log((double)m->rho_max);
  const double dx = (x_hi - x_lo) / (TIL_ISOTHERM_SAMPLES - 1);
  double x1 = x_hi, f1;
  int k = TIL_ISOTHERM_SAMPLES - 2;
  c = til_root_ctx_make(m, til_root_rho_from_PT, 0., 0., T > 0. ? T : 0., P);
  f1 = til_residual_x(&c, x_hi);
  if (f1 <= 0.) return m->rho_max;
  if (til_rises_above_rho_0(m)) {
    /* k0: the lowest sample index with x_k above rho_0. */
    const double x_r0 = til_x_above_rho_0(m);
    int k0 = (int)ceil((x_r0 - x_lo) / dx);
    if (k0 < 1) k0 = 1;
    while (k0 > 1 && x_lo + (k0 - 1) * dx > x_r0) --k0;
    while (k0 < TIL_ISOTHERM_SAMPLES - 1 && !(x_lo + k0 * dx > x_r0)) ++k0;
    if (k0 < TIL_ISOTHERM_SAMPLES - 1) {
      const double x0 = x_lo + k0 * dx;
      const double f0 = til_residual_x(&c, x0);
      if (f0 <= 0.) return exp(til_newton(&c, x0, x_hi, f0, f1, 1e-13));
      /* Every sample from k0 up lies above P: scan on below k0. */
      x1 = x0;
      f1 = f0;
      k = k0 - 1;
    }
  }
  for (; k >= 0; --k) {
    const double x0 = k == 0 ? x_lo : x_lo + k * dx;
    const double f0 = til_residual_x(&c, x0);
    if (f0 <= 0.) return exp(til_brent(&c, x0, x1, f0, f1, 1e-13));
    x1 = x0;
    f1 = f0;
  }
  return m->rho_min;
}

/* Position of the k-th outward sample of the sampling method of rho(P, u) on
 * one side (side = -1, +1) from x_r, clamped to [x_min, x_max], by the same
 * float accumulation (steps of 0.005, doubling after TIL_RHO_FINE_STEPS). */
struct til_rho_walk {
  double x, step;
  int k, side;
};

static inline void til_walk_start(struct til_rho_walk *w, double x_r, int side) {
  w->x = x_r;
  w->step = 0.005;
  w->k = 0;
  w->side = side;
}

/* The next sample position after w->x; 0 if there is none (the end of the
 * range reached, or TIL_RHO_EXPANSIONS steps taken). */
static inline int til_walk_next(struct til_rho_walk *w, double x_min, double x_max,
                                double *xb) {
  double x;
  if (w->k >= TIL_RHO_EXPANSIONS) return 0;
  x = w->x + w->side * w->step;
  if (w->side < 0 && x < x_min) x = x_min;
  if (w->side > 0 && x > x_max) x = x_max;
  if (x == w->x) return 0;
  *xb = x;
  return 1;
}

static inline void til_walk_advance(struct til_rho_walk *w, double xb) {
  w->x = xb;
  ++w->k;
  if (w->k > TIL_RHO_FINE_STEPS) w->step *= 2.;
}

/* rho(P, u), SWIFT's semantics: the result of the sampling method
 * (til_density_from_pressure_and_internal_energy_scan_d: the sign change
 * nearest to rho_ref among the first on each side, the lower side on a tie)
 * with fewer evaluations.  Both sides are walked in step (so the walk stops
 * at the nearest sign change); where P rises with rho (til_rises_above_rho_0,
 * rho_ref above rho_0) the samples above rho_0 are not evaluated on the side
 * where they cannot change sign, and the root there is found by Newton. */
static inline double til_density_from_pressure_and_internal_energy_d(
    const struct Til_params *m, double P, double u, double rho_ref, double rho_sph) {
  struct til_root_ctx c;
  const double x_min = log((double)m->rho_min), x_max = log((double)m->rho_max);
  double x_r, f_r;
  struct til_rho_walk dn, up;
  double dn_f, up_f;
  int dn_on = 1, up_on = 1;
  if (!(P > (double)m->P_min)) return rho_sph;
  c = til_root_ctx_make(m, til_root_rho_from_Pu, 0., u, 0., P);
  x_r = rho_ref > 0. ? log(rho_ref) : x_min;
  if (!(x_r > x_min)) x_r = x_min;
  if (!(x_r < x_max)) x_r = x_max;
  f_r = til_residual_x(&c, x_r);
  if (f_r == 0.) return exp(x_r);
  til_walk_start(&dn, x_r, -1);
  til_walk_start(&up, x_r, 1);
  dn_f = up_f = f_r;
  if (til_rises_above_rho_0(m) && x_r >= til_x_above_rho_0(m)) {
    const double x_r0 = til_x_above_rho_0(m);
    if (f_r < 0.) {
      /* Rising: no sign change below x_r down to rho_0; above, the only one
       * is the root in [x_r, x_max] (if P is reached). */
      const double f_max = til_residual_x(&c, x_max);
      if (f_max >= 0.) {
        const double x = til_newton(&c, x_r, x_max, f_r, f_max, 1e-13);
        /* d: distance of the sample before the root on the upper walk;
         * the lower walk wins with a sign change whose inner sample is no
         * farther (it comes first in the sampling method). */
        double xb, d = 0.;
        struct til_rho_walk w = up;
        while (til_walk_next(&w, x_min, x_max, &xb) && xb < x) {
          d = xb - x_r;
          til_walk_advance(&w, xb);
        }
        while (x_r - dn.x <= d && til_walk_next(&dn, x_min, x_max, &xb)) {
          if (xb >= x_r0) {
            til_walk_advance(&dn, xb); /* f < 0 there: no sign change */
            continue;
          }
          {
            const double fb = til_residual_x(&c, xb);
            if (fb >= 0.) {
              const double fa = dn.x == x_r ? f_r : til_residual_x(&c, dn.x);
              return exp(til_brent(&c, xb, dn.x, fb, fa, 1e-13));
            }
            til_walk_advance(&dn, xb);
          }
        }
        return exp(x);
      }
      up_on = 0; /* no sign change above: only the lower walk */
    } else {
      /* Rising: f > f_r > 0 above x_r (no sign change there); below, the
       * first sign change is the root above rho_0 if the lowest sample
       * above rho_0 is below P. */
      double xb, x_last = x_r;
      struct til_rho_walk w = dn;
      while (til_walk_next(&w, x_min, x_max, &xb) && xb >= x_r0) {
        x_last = xb;
        til_walk_advance(&w, xb);
      }
      if (x_last < x_r) {
        const double f_last = til_residual_x(&c, x_last);
        if (f_last <= 0.) return exp(til_newton(&c, x_last, x_r, f_last, f_r, 1e-13));
        dn = w; /* the samples down to x_last are all above P */
        dn_f = f_last;
      }
      up_on = 0;
    }
  }
  /* Both walks in step: the lower one first at each distance. */
  while (dn_on || up_on) {
    double xb;
    if (dn_on) {
      if (til_walk_next(&dn, x_min, x_max, &xb)) {
        const double fb = til_residual_x(&c, xb);
        if ((dn_f > 0.) != (fb > 0.) || fb == 0.)
          return exp(til_brent(&c, dn.x, xb, dn_f, fb, 1e-13));
        til_walk_advance(&dn, xb);
        dn_f = fb;
      } else {
        dn_on = 0;
      }
    }
    if (up_on) {
      if (til_walk_next(&up, x_min, x_max, &xb)) {
        const double fb = til_residual_x(&c, xb);
        if ((up_f > 0.) != (fb > 0.) || fb == 0.)
          return exp(til_brent(&c, up.x, xb, up_f, fb, 1e-13));
        til_walk_advance(&up, xb);
        up_f = fb;
      } else {
        up_on = 0;
      }
    }
  }
  return rho_sph;
}

/* ------------------------------------------------------------------------ */
/* The kernels (float, internal units).                                     */

/* SWIFT's P(rho, u) in float, piece by piece: the kernel and its
 * branch-free lane below build P from these, so that they give the same
 * bits.  eta = rho/rho_0, mu = eta - 1, nu = 1/eta - 1, w = u/(u_0 eta^2)
 * + 1. */
struct til_P_terms {
  float eta, mu, nu, w_inv;
};
EOS_INLINE struct til_P_terms til_P_terms_of(float density, float u,
                                             const struct Til_params *mat) {
  struct til_P_terms t;
  t.eta = density / mat->rho_0;
  t.mu = t.eta - 1.f;
  t.nu = 1.f / t.eta - 1.f;
  t.w_inv = 1.f / (u / (mat->u_0 * (t.eta * t.eta)) + 1.f);
  return t;
}
/* P_c = (a + b/w) rho u + A mu + B mu^2 (condensed or cold). */
EOS_INLINE float til_P_c0(const struct til_P_terms *t, float density, float u,
                          const struct Til_params *mat) {
  return (mat->a + mat->b * t->w_inv) * density * u + mat->A * t->mu + mat->B * t->mu * t->mu;
}
/* P_c times the taper (eta - eta_zero) / (eta_min - eta_zero). */
EOS_INLINE float til_P_c_taper(const struct til_P_terms *t, float P_c,
                               const struct Til_params *mat) {
  return P_c * ((t->eta - mat->eta_zero) / (mat->eta_min - mat->eta_zero));
}
/* P_e = a rho u + (b rho u / w + A mu exp(-beta nu)) exp(-alpha nu^2)
 * (expanded and hot). */
EOS_INLINE float til_P_e(const struct til_P_terms *t, float density, float u,
                         const struct Til_params *mat) {
  return mat->a * density * u +
         (mat->b * density * u * t->w_inv + mat->A * t->mu * eos_expf(-mat->beta * t->nu)) *
             eos_expf(-mat->alpha * t->nu * t->nu);
}
/* The hybrid region: linear in u between P_c (at u_iv) and P_e (at u_cv). */
EOS_INLINE float til_P_hybrid(float P_c, float P_e, float u, const struct Til_params *mat) {
  return ((u - mat->u_iv) * P_e + (mat->u_cv - u) * P_c) / (mat->u_cv - mat->u_iv);
}

/* P(rho, u): SWIFT's formula in float, operation for operation, with
 * eos_expf (within one float ulp of libm's expf, and the same in the batch
 * form below).  u < 0 is read as 0 and rho <= 0 as FLT_MIN; a non-finite
 * float result (overflow at extreme input) is recomputed in double and
 * clamped to FLT_MAX. */
EOS_INLINE float Til_pressure_from_internal_energy(float density, float u,
                                                   const struct Til_params *mat) {
  if (isunordered(density, u)) return density + u;
  if (!(u > 0.f)) u = 0.f;
  if (!(density > 0.f)) density = FLT_MIN;
  {
    const struct til_P_terms t = til_P_terms_of(density, u, mat);
    float P_c, P_e, P;

    /* Only the branch that is used is evaluated (the two exponentials of
     * P_e are most of the cost). */
    const int cold = (1.f < t.eta) || (u < mat->u_iv);
    const int hot = !cold && (t.eta < 1.f) && (mat->u_cv < u);
    P_c = 0.f;
    P_e = 0.f;
    if (!hot) {
      P_c = til_P_c0(&t, density, u, mat);
      if (t.eta < mat->eta_zero) {
        P_c = 0.f;
      } else if (t.eta < mat->eta_min) {
        P_c = til_P_c_taper(&t, P_c, mat);
      }
    }
    if (!cold) P_e = til_P_e(&t, density, u, mat);

    if (cold) {
      P = P_c;
    } else if (hot) {
      P = P_e;
    } else {
      P = til_P_hybrid(P_c, P_e, u, mat);
    }
    if (P < mat->P_min) P = mat->P_min;
    if (isfinite(P)) return P;
  }
  return til_to_float(til_P_d(mat, density, u, NULL, NULL));
}

/* The kernel above without branches, for the batch form: every branch is
 * computed (each with the same expressions) and the one that applies is
 * selected by masks, so that a loop of it vectorises.  Inputs are not
 * checked here and a result may be non-finite:
 * Til_batch_pressure_from_internal_energy passes those states to the
 * kernel above. */
EOS_INLINE float til_pressure_lane(float density, float u, const struct Til_params *mat) {
  u = eos_selectf(u > 0.f, u, 0.f);
  density = eos_selectf(density > 0.f, density, FLT_MIN);
  {
    const struct til_P_terms t = til_P_terms_of(density, u, mat);
    const int cold = (1.f < t.eta) | (u < mat->u_iv);
    const int hot = !cold & (t.eta < 1.f) & (mat->u_cv < u);
    const float P_c0 = til_P_c0(&t, density, u, mat);
    const float P_e = til_P_e(&t, density, u, mat);
    float P_c = P_c0, P;
    P_c = eos_selectf(t.eta < mat->eta_min, til_P_c_taper(&t, P_c0, mat), P_c);
    P_c = eos_selectf(t.eta < mat->eta_zero, 0.f, P_c);
    P = eos_selectf(hot, P_e, til_P_hybrid(P_c, P_e, u, mat));
    P = eos_selectf(cold, P_c, P);
    return eos_selectf(P < mat->P_min, mat->P_min, P);
  }
}

/* out[i] = Til_pressure_from_internal_energy(rho[i], u[i], mat), the same
 * bits: per block of 1024 states (in L1 cache for the second pass), the
 * vectorised lane, then the kernel itself for the states the lane does not
 * cover (NaN input, a non-finite result). */
EOS_INLINE void Til_batch_pressure_from_internal_energy(size_t n, const float *rho,
                                                        const float *u,
                                                        const struct Til_params *mat,
                                                        float *out) {
  size_t c0, i;
  for (c0 = 0; c0 < n; c0 += 1024) {
    const size_t c1 = n - c0 < 1024 ? n : c0 + 1024;
    EOS_SIMD_LOOP
    for (i = c0; i < c1; ++i) out[i] = til_pressure_lane(rho[i], u[i], mat);
    for (i = c0; i < c1; ++i)
      if (isunordered(rho[i], u[i]) || !isfinite(out[i]))
        out[i] = Til_pressure_from_internal_energy(rho[i], u[i], mat);
  }
}

/* c_s(rho, u): the thermodynamic sound speed, in double, >= c_s_min. */
EOS_INLINE float Til_soundspeed_from_internal_energy(float density, float u,
                                                     const struct Til_params *mat) {
  if (isunordered(density, u)) return density + u;
  return til_to_float(til_soundspeed_d(mat, density, u));
}

/* T(rho, u) = (u - u_cold(rho)) / C_V, >= 0. */
EOS_INLINE float Til_temperature_from_internal_energy(float density, float u,
                                                      const struct Til_params *mat) {
  if (isunordered(density, u)) return density + u;
  return til_to_float(til_temperature_d(mat, density, u));
}

/* P(rho, T) = P(rho, u_cold(rho) + C_V T), T < 0 read as 0. */
EOS_INLINE float Til_pressure_from_density_and_temperature(float density, float T,
                                                           const struct Til_params *mat) {
  if (isunordered(density, T)) return density + T;
  const double t = T > 0.f ? (double)T : 0.;
  return Til_pressure_from_internal_energy(
      density, til_to_float(til_u_cold_d(mat, density) + (double)mat->C_V * t), mat);
}

/* rho(P, T), see til_density_from_pressure_and_temperature_d. */
EOS_INLINE float Til_density_from_pressure_and_temperature(float P, float T,
                                                           const struct Til_params *mat) {
  if (isunordered(P, T)) return P + T;
  return til_to_float(til_density_from_pressure_and_temperature_d(mat, P, T));
}

/* s(rho, u). */
EOS_INLINE float Til_entropy_from_internal_energy(float density, float u,
                                                  const struct Til_params *mat) {
  if (isunordered(density, u)) return density + u;
  return til_to_float(til_entropy_d(mat, density, u));
}

/* u(rho, s). */
EOS_INLINE float Til_internal_energy_from_entropy(float density, float entropy,
                                                  const struct Til_params *mat) {
  if (isunordered(density, entropy)) return density + entropy;
  return til_to_float(til_internal_energy_from_entropy_d(mat, density, entropy));
}

/* P(rho, s). */
EOS_INLINE float Til_pressure_from_entropy(float density, float entropy,
                                           const struct Til_params *mat) {
  if (isunordered(density, entropy)) return density + entropy;
  return til_to_float(
      til_P_d(mat, density, til_internal_energy_from_entropy_d(mat, density, entropy), NULL,
              NULL));
}

/* c_s(rho, s). */
EOS_INLINE float Til_soundspeed_from_entropy(float density, float entropy,
                                             const struct Til_params *mat) {
  if (isunordered(density, entropy)) return density + entropy;
  return til_to_float(
      til_soundspeed_d(mat, density, til_internal_energy_from_entropy_d(mat, density, entropy)));
}

/* u(rho, P). */
EOS_INLINE float Til_internal_energy_from_pressure(float density, float P,
                                                   const struct Til_params *mat) {
  if (isunordered(density, P)) return density + P;
  return til_to_float(til_internal_energy_from_pressure_d(mat, density, P));
}

/* s(rho, P) = s(rho, u(rho, P)). */
EOS_INLINE float Til_entropy_from_pressure(float density, float P,
                                           const struct Til_params *mat) {
  if (isunordered(density, P)) return density + P;
  return til_to_float(
      til_entropy_d(mat, density, til_internal_energy_from_pressure_d(mat, density, P)));
}

/* c_s(rho, P) = c_s(rho, u(rho, P)). */
EOS_INLINE float Til_soundspeed_from_pressure(float density, float P,
                                              const struct Til_params *mat) {
  if (isunordered(density, P)) return density + P;
  return til_to_float(
      til_soundspeed_d(mat, density, til_internal_energy_from_pressure_d(mat, density, P)));
}

/* rho(P, u) near rho_ref, rho_sph when there is none (SWIFT's semantics). */
EOS_INLINE float Til_density_from_pressure_and_internal_energy(float P, float u, float rho_ref,
                                                               float rho_sph,
                                                               const struct Til_params *mat) {
  if (isunordered(P, u) || isunordered(rho_ref, rho_sph)) return P + u + rho_ref + rho_sph;
  return til_to_float(
      til_density_from_pressure_and_internal_energy_d(mat, P, u, rho_ref, rho_sph));
}

/* ------------------------------------------------------------------------ */
/* u(rho, T) and the derivatives (float, internal units).  A NaN input      */
/* gives NaN; otherwise the same input policy as above.                      */

/* u(rho, T) = u_cold(rho) + C_V T, T < 0 read as 0: the internal energy
 * P(rho, T) evaluates P(rho, u) at. */
EOS_INLINE float Til_internal_energy_from_density_and_temperature(float density, float T,
                                                                  const struct Til_params *mat) {
  if (isunordered(density, T)) return density + T;
  return til_to_float(til_u_cold_d(mat, density) + (double)mat->C_V * (T > 0.f ? (double)T : 0.));
}

/* dP/drho|_u of SWIFT's P(rho, u) (analytic, in double: til_P_d). */
EOS_INLINE float Til_dP_drho_from_internal_energy(float density, float u,
                                                  const struct Til_params *mat) {
  double P_r;
  if (isunordered(density, u)) return density + u;
  til_P_d(mat, density, u, &P_r, NULL);
  return til_to_float(P_r);
}

/* dP/du|_rho of SWIFT's P(rho, u) (analytic, in double: til_P_d). */
EOS_INLINE float Til_dP_du_from_internal_energy(float density, float u,
                                                const struct Til_params *mat) {
  double P_u;
  if (isunordered(density, u)) return density + u;
  til_P_d(mat, density, u, NULL, &P_u);
  return til_to_float(P_u);
}

/* Gamma = (1/rho) dP/du|_rho, rho floored as in til_P_d. */
EOS_INLINE float Til_gruneisen_parameter_from_internal_energy(float density, float u,
                                                              const struct Til_params *mat) {
  double P_u;
  const double r = density > til_rho_floor(mat) ? (double)density : til_rho_floor(mat);
  if (isunordered(density, u)) return density + u;
  til_P_d(mat, r, u, NULL, &P_u);
  return til_to_float(P_u / r);
}

/* K_s = rho c_s^2 with the family's sound speed (c_s >= c_s_min). */
EOS_INLINE float Til_bulk_modulus_from_internal_energy(float density, float u,
                                                       const struct Til_params *mat) {
  const double r = density > til_rho_floor(mat) ? (double)density : til_rho_floor(mat);
  double c;
  if (isunordered(density, u)) return density + u;
  c = til_soundspeed_d(mat, r, u);
  return til_to_float(r * c * c);
}

/* c_v = du/dT|_rho = C_V (T is linear in u above the cold curve; below it T
 * is floored at 0). */
EOS_INLINE float Til_specific_heat_from_internal_energy(float density, float u,
                                                        const struct Til_params *mat) {
  if (isunordered(density, u)) return density + u;
  return mat->C_V;
}

/* Out-of-table flags (eos_table_flag): rho outside [rho_min, rho_max], the
 * range of the isentrope table (P, c_s and T are analytic everywhere);
 * 0 for NaN. */
EOS_INLINE int Til_out_of_table_from_internal_energy(float density, float u,
                                                     const struct Til_params *mat) {
  (void)u;
  return (density < mat->rho_min ? eos_table_density_low : 0) |
         (density > mat->rho_max ? eos_table_density_high : 0);
}

#endif /* EOSKIT_PLANETARY_TILLOTSON_H */
