/* eoskit: the Hubbard & MacFarlane (1980) table family of the planetary EoS
 * (HM80_HHe, HM80_ice, HM80_rock).
 *
 * Tables are prepared once by build_hm80() (table_build.cpp); the kernels
 * only read the prepared arrays.  Internal units throughout.
 *
 *  - P(rho, u): SWIFT's hm80.h method, bilinear in (log rho, log u) on the
 *    uniform log grid, log P interpolated, edge cells extrapolated.
 *  - T(rho, u): log T on the same cell, from the table's T block (repaired
 *    where T <= 0, see doc/table_families.md).
 *  - c_s(rho, u): thermodynamic, c^2 = dP/drho|_u + P/rho^2 dP/du|_rho of the
 *    interpolant, floored at sqrt(P/rho) and at c_min > 0.
 *  - s(rho, u): isentropes du = P/rho^2 drho integrated by the builder from
 *    the lowest-density row, labelled there by ds = du/T (s = 0 at
 *    (rho_min, u_min)); s(rho, u) and u(rho, s) use the same piecewise-linear
 *    map, so u(rho, s(rho, u)) = u.
 *  - every other function inverts these by bracketed bisection.
 * Every kernel returns a finite number for any input; sound speeds are > 0. */
#ifndef EOSKIT_PLANETARY_HM80_H
#define EOSKIT_PLANETARY_HM80_H

#include <float.h>
#include <math.h>

#include "../../inline.h"

struct HM80_params {
  int num_rho, num_u;
  /* SWIFT's grid description (internal units, natural logs). */
  float log_rho_min, log_rho_step, inv_log_rho_step;
  float log_u_min, log_u_step, inv_log_u_step;
  const float *log_P; /* [i_rho * num_u + i_u] */
  const float *log_T; /* [i_rho * num_u + i_u], repaired, non-decreasing in u */
  /* Isentropes: log u of isentrope j at density row i, [j * num_rho + i],
   * strictly increasing in j; their entropies s[j], strictly increasing. */
  int num_s;
  const float *isen_log_u;
  const float *isen_s;
  float c_min; /* sound-speed floor (> 0) */
  /* Search ranges of the inverse functions (natural logs). */
  float log_u_lo, log_u_hi, log_rho_lo, log_rho_hi;
};

#define HM80_LOG_MAX 88.7f
#define HM80_LOG_MIN -87.3f
#define HM80_MAX_BISECT 64

EOS_INLINE float hm80_exp(float x) {
  if (!(x > HM80_LOG_MIN)) return 0.f;
  return expf(eos_minf(x, HM80_LOG_MAX));
}

/* exp of a solver result, in double so that u or rho keeps float precision. */
EOS_INLINE float hm80_exp_d(double x) {
  if (!(x > HM80_LOG_MIN)) return 0.f;
  return (float)exp(eos_min(x, (double)HM80_LOG_MAX));
}

EOS_INLINE float hm80_log_input(float x) { return logf(eos_minf(x, FLT_MAX)); }

/* SWIFT's cell: floor of the scaled offset, -1 -> 0, >= n-1 -> n-2. */
struct hm80_cell {
  int i, j;
  float fr, fu;
};

EOS_INLINE void hm80_locate(const struct HM80_params *m, float log_rho, float log_u,
                            struct hm80_cell *c) {
  int i = eos_ifloorf((log_rho - m->log_rho_min) * m->inv_log_rho_step);
  int j = eos_ifloorf((log_u - m->log_u_min) * m->inv_log_u_step);
  if (i <= -1)
    i = 0;
  else if (i >= m->num_rho - 1)
    i = m->num_rho - 2;
  if (j <= -1)
    j = 0;
  else if (j >= m->num_u - 1)
    j = m->num_u - 2;
  c->i = i;
  c->j = j;
  c->fr = (log_rho - m->log_rho_min - i * m->log_rho_step) * m->inv_log_rho_step;
  c->fu = (log_u - m->log_u_min - j * m->log_u_step) * m->inv_log_u_step;
}

/* Clamps log inputs so that the floor() above stays in int range. */
EOS_INLINE float hm80_clamp_log(float x) { return eos_minf(eos_maxf(x, -1e4f), 1e4f); }

EOS_INLINE float hm80_bilinear(const float *t, int n_u, const struct hm80_cell *c) {
  const float *a = t + c->i * n_u + c->j, *b = a + n_u;
  return (1.f - c->fr) * ((1.f - c->fu) * a[0] + c->fu * a[1]) +
         c->fr * ((1.f - c->fu) * b[0] + c->fu * b[1]);
}

EOS_INLINE float hm80_log_P(const struct HM80_params *m, float log_rho, float log_u) {
  struct hm80_cell c;
  hm80_locate(m, hm80_clamp_log(log_rho), hm80_clamp_log(log_u), &c);
  return hm80_bilinear(m->log_P, m->num_u, &c);
}

EOS_INLINE float hm80_log_T(const struct HM80_params *m, float log_rho, float log_u) {
  struct hm80_cell c;
  hm80_locate(m, hm80_clamp_log(log_rho), hm80_clamp_log(log_u), &c);
  return hm80_bilinear(m->log_T, m->num_u, &c);
}

/* P(rho, u): SWIFT's method; 0 for u <= 0 (as SWIFT) or rho <= 0. */
EOS_INLINE float HM80_pressure_from_internal_energy(float density, float u,
                                                    const struct HM80_params *m) {
  if (!(u > 0.f) || !(density > 0.f)) return 0.f;
  return hm80_exp(hm80_log_P(m, hm80_log_input(density), hm80_log_input(u)));
}

/* T(rho, u) from the T block; 0 for u <= 0 or rho <= 0. */
EOS_INLINE float HM80_temperature_from_internal_energy(float density, float u,
                                                       const struct HM80_params *m) {
  if (!(u > 0.f) || !(density > 0.f)) return 0.f;
  return hm80_exp(hm80_log_T(m, hm80_log_input(density), hm80_log_input(u)));
}

/* c_s(rho, u) = sqrt(dP/drho|_u + P/rho^2 dP/du|_rho) of the interpolant,
 * at least sqrt(P/rho) and c_min. */
EOS_INLINE float HM80_soundspeed_from_internal_energy(float density, float u,
                                                      const struct HM80_params *m) {
  if (!(u > 0.f) || !(density > 0.f)) return m->c_min;
  {
    const float rho = eos_minf(density, FLT_MAX), uu = eos_minf(u, FLT_MAX);
    struct hm80_cell c;
    hm80_locate(m, hm80_clamp_log(logf(rho)), hm80_clamp_log(logf(uu)), &c);
    {
      const float *a = m->log_P + c.i * m->num_u + c.j, *b = a + m->num_u;
      const double L = hm80_bilinear(m->log_P, m->num_u, &c);
      const double dLdx = ((1. - c.fu) * (b[0] - a[0]) + c.fu * (b[1] - a[1])) *
                          m->inv_log_rho_step;
      const double dLdy = ((1. - c.fr) * (a[1] - a[0]) + c.fr * (b[1] - b[0])) *
                          m->inv_log_u_step;
      const double P = exp(eos_min(L, (double)HM80_LOG_MAX));
      const double P_rho = P / rho;
      double c2 = P_rho * (dLdx + P_rho / uu * dLdy);
      if (!(c2 > P_rho)) c2 = P_rho;
      {
        const double cs = sqrt(c2);
        if (!(cs > m->c_min)) return m->c_min;
        return (float)eos_min(cs, (double)FLT_MAX);
      }
    }
  }
}

/* Isentrope map at density log_rho: the blended log u of isentrope j. */
EOS_INLINE void hm80_isen_row(const struct HM80_params *m, float log_rho, int *i, float *w) {
  struct hm80_cell c;
  hm80_locate(m, hm80_clamp_log(log_rho), m->log_u_min, &c);
  *i = c.i;
  *w = eos_minf(eos_maxf(c.fr, 0.f), 1.f);
}

EOS_INLINE float hm80_isen_v(const struct HM80_params *m, int j, int i, float w) {
  const float *p = m->isen_log_u + j * m->num_rho + i;
  return p[0] + w * (p[1] - p[0]);
}

/* s(rho, u): fractional isentrope index at (rho, u), linear beyond the ends. */
EOS_INLINE float hm80_s_log(const struct HM80_params *m, float log_rho, float log_u) {
  int i, lo = 0, hi = m->num_s - 1;
  float w;
  hm80_isen_row(m, log_rho, &i, &w);
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    if (hm80_isen_v(m, mid, i, w) <= log_u)
      lo = mid;
    else
      hi = mid;
  }
  {
    const float v0 = hm80_isen_v(m, lo, i, w), v1 = hm80_isen_v(m, lo + 1, i, w);
    const float f = (v1 != v0) ? (log_u - v0) / (v1 - v0) : 0.f;
    return m->isen_s[lo] + f * (m->isen_s[lo + 1] - m->isen_s[lo]);
  }
}

EOS_INLINE float HM80_entropy_from_internal_energy(float density, float u,
                                                   const struct HM80_params *m) {
  const float log_rho = hm80_log_input(density > 0.f ? density : FLT_MIN);
  const float log_u = (u > 0.f) ? eos_maxf(hm80_log_input(u), m->log_u_lo) : m->log_u_lo;
  return hm80_s_log(m, log_rho, eos_minf(log_u, m->log_u_hi));
}

/* u(rho, s): the inverse of the same map. */
EOS_INLINE float HM80_internal_energy_from_entropy(float density, float entropy,
                                                   const struct HM80_params *m) {
  const float log_rho = hm80_log_input(density > 0.f ? density : FLT_MIN);
  const float s = (entropy == entropy) ? eos_minf(eos_maxf(entropy, -FLT_MAX), FLT_MAX) : 0.f;
  int i, lo = 0, hi = m->num_s - 1;
  float w;
  hm80_isen_row(m, log_rho, &i, &w);
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    if (m->isen_s[mid] <= s)
      lo = mid;
    else
      hi = mid;
  }
  {
    const float s0 = m->isen_s[lo], s1 = m->isen_s[lo + 1];
    const double f = ((double)s - s0) / ((double)s1 - s0);
    const double v0 = hm80_isen_v(m, lo, i, w), v1 = hm80_isen_v(m, lo + 1, i, w);
    const double lu = v0 + f * (v1 - v0);
    return hm80_exp_d(eos_min(eos_max(lu, (double)m->log_u_lo), (double)m->log_u_hi));
  }
}

/* Root finding.  kind selects g(x), F = g - target:
 *   0: log P(rho = e^a, u = e^x)    1: log T(rho = e^a, u = e^x)
 *   2: log P(rho = e^x, T = e^a)    3: log P(rho = e^x, u = e^a) */
static inline float hm80_log_u_from_log_T(const struct HM80_params *m, float log_rho,
                                       float log_T);

static inline double hm80_F(int kind, float a, double x, float target,
                         const struct HM80_params *m) {
  /* The float argument a public kernel would see for e^x. */
  const float xf = logf((float)exp(x));
  switch (kind) {
    case 0: return (double)hm80_log_P(m, a, xf) - target;
    case 1: return (double)hm80_log_T(m, a, xf) - target;
    case 2: return (double)hm80_log_P(m, xf, hm80_log_u_from_log_T(m, xf, a)) - target;
    default: return (double)hm80_log_P(m, xf, a) - target;
  }
}

static inline double hm80_bisect(int kind, float a, float target, double lo, double hi,
                              double F_lo, const struct HM80_params *m) {
  int it;
  for (it = 0; it < HM80_MAX_BISECT && hi - lo > 1e-9 * (1. + fabs(lo)); ++it) {
    const double mid = 0.5 * (lo + hi);
    const double F_mid = hm80_F(kind, a, mid, target, m);
    if (F_mid == 0.) return mid;
    if ((F_mid < 0.) == (F_lo < 0.)) {
      lo = mid;
      F_lo = F_mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

/* First sign change scanning n intervals (from the top if from_top), then
 * bisection; with none, the end where |F| is smaller. */
static inline double hm80_solve(int kind, float a, float target, double lo, double hi, int n,
                             int from_top, const struct HM80_params *m) {
  const double h = (hi - lo) / n;
  double x0 = from_top ? hi : lo;
  double F0 = hm80_F(kind, a, x0, target, m);
  const double F_first = F0;
  int k;
  if (F0 == 0.) return x0;
  for (k = 1; k <= n; ++k) {
    const double x1 = from_top ? hi - k * h : lo + k * h;
    const double F1 = hm80_F(kind, a, x1, target, m);
    if (F1 == 0.) return x1;
    if ((F1 < 0.) != (F0 < 0.))
      return from_top ? hm80_bisect(kind, a, target, x1, x0, F1, m)
                      : hm80_bisect(kind, a, target, x0, x1, F0, m);
    x0 = x1;
    F0 = F1;
  }
  return (fabs(F_first) <= fabs(F0)) ? (from_top ? hi : lo) : (from_top ? lo : hi);
}

/* log u(rho, T): T is non-decreasing in u on every row, so plain bisection
 * over the search range (clamped to it when T is not reached). */
static inline float hm80_log_u_from_log_T(const struct HM80_params *m, float log_rho,
                                       float log_T) {
  const double lo = m->log_u_lo, hi = m->log_u_hi;
  const double F_lo = hm80_F(1, log_rho, lo, log_T, m);
  if (F_lo >= 0.) return (float)lo;
  if (hm80_F(1, log_rho, hi, log_T, m) <= 0.) return (float)hi;
  return (float)hm80_bisect(1, log_rho, log_T, lo, hi, F_lo, m);
}

/* u(rho, P): the lowest u with P(rho, u) = P. */
EOS_INLINE float HM80_internal_energy_from_pressure(float density, float pressure,
                                                    const struct HM80_params *m) {
  const float log_rho = hm80_log_input(density > 0.f ? density : FLT_MIN);
  const float log_P = (pressure > 0.f) ? hm80_log_input(pressure) : HM80_LOG_MIN;
  return hm80_exp_d(hm80_solve(0, log_rho, log_P, m->log_u_lo, m->log_u_hi,
                                    4 * m->num_u, 0, m));
}

EOS_INLINE float HM80_pressure_from_entropy(float density, float entropy,
                                            const struct HM80_params *m) {
  return HM80_pressure_from_internal_energy(
      density, HM80_internal_energy_from_entropy(density, entropy, m), m);
}

EOS_INLINE float HM80_soundspeed_from_entropy(float density, float entropy,
                                              const struct HM80_params *m) {
  return HM80_soundspeed_from_internal_energy(
      density, HM80_internal_energy_from_entropy(density, entropy, m), m);
}

EOS_INLINE float HM80_entropy_from_pressure(float density, float pressure,
                                            const struct HM80_params *m) {
  return HM80_entropy_from_internal_energy(
      density, HM80_internal_energy_from_pressure(density, pressure, m), m);
}

EOS_INLINE float HM80_soundspeed_from_pressure(float density, float pressure,
                                               const struct HM80_params *m) {
  return HM80_soundspeed_from_internal_energy(
      density, HM80_internal_energy_from_pressure(density, pressure, m), m);
}

/* P(rho, T) = P(rho, u(rho, T)); 0 for rho <= 0 or T <= 0. */
EOS_INLINE float HM80_pressure_from_density_and_temperature(float density, float T,
                                                            const struct HM80_params *m) {
  if (!(density > 0.f) || !(T > 0.f)) return 0.f;
  {
    const float log_rho = hm80_log_input(density);
    return hm80_exp(hm80_log_P(m, log_rho, hm80_log_u_from_log_T(m, log_rho,
                                                                  hm80_log_input(T))));
  }
}

/* rho(P, T): the highest density in the table range with P(rho, T) = P;
 * clamped to the range if P is not reached; 0 for P <= 0 or T <= 0. */
EOS_INLINE float HM80_density_from_pressure_and_temperature(float P, float T,
                                                            const struct HM80_params *m) {
  /* No density gives P <= 0 (or a NaN): the low end of the clamp range. */
  if (!(P > 0.f) || !(T > 0.f)) return hm80_exp_d(m->log_rho_lo);
  return hm80_exp_d(hm80_solve(2, hm80_log_input(T), hm80_log_input(P), m->log_rho_lo,
                                    m->log_rho_hi, 2 * m->num_rho, 1, m));
}

/* rho(P, u): SWIFT's semantics -- the root of P(rho, u) = P closest (in
 * log rho) to rho_ref within a factor 10 either side; rho_sph if none, or if
 * u <= 0, P <= 0 or rho_ref <= 0. */
EOS_INLINE float HM80_density_from_pressure_and_internal_energy(float P, float u,
                                                                float rho_ref, float rho_sph,
                                                                const struct HM80_params *m) {
  if (!(u > 0.f) || !(P > 0.f) || !(rho_ref > 0.f)) return rho_sph;
  {
    const float log_u = hm80_log_input(u), log_P = hm80_log_input(P);
    const double x_ref = hm80_log_input(rho_ref);
    const double range = 2.302585092994046; /* ln 10 */
    const double h = 0.5 * m->log_rho_step;
    const int steps = (int)ceil(range / h);
    const double F_ref = hm80_F(3, log_u, x_ref, log_P, m);
    double up_x0 = x_ref, up_F0 = F_ref, dn_x0 = x_ref, dn_F0 = F_ref;
    int k;
    if (F_ref == 0.) return rho_ref;
    for (k = 1; k <= steps; ++k) {
      const double d = (k < steps) ? k * h : range;
      const double xu = x_ref + d, xd = x_ref - d;
      const double Fu = hm80_F(3, log_u, xu, log_P, m);
      const double Fd = hm80_F(3, log_u, xd, log_P, m);
      if ((Fu < 0.) != (up_F0 < 0.) || Fu == 0.)
        return hm80_exp_d((Fu == 0. ? xu
                                          : hm80_bisect(3, log_u, log_P, up_x0, xu, up_F0,
                                                        m)));
      if ((Fd < 0.) != (dn_F0 < 0.) || Fd == 0.)
        return hm80_exp_d((Fd == 0. ? xd
                                          : hm80_bisect(3, log_u, log_P, xd, dn_x0, Fd, m)));
      up_x0 = xu;
      up_F0 = Fu;
      dn_x0 = xd;
      dn_F0 = Fd;
    }
    return rho_sph;
  }
}

/* ------------------------------------------------------------------------ */
/* u(rho, T) and the derivatives of the interpolant.  Finite for every      */
/* input, as above; where an input is out of the domain (rho <= 0, u <= 0,  */
/* T <= 0, NaN) they return what the P kernel returns there times 0, so     */
/* they share its NaN policy.                                               */

/* u(rho, T): the u at which P(rho, T) evaluates P (T non-decreasing in u;
 * clamped to the search range).  The lowest u of the range for T <= 0. */
EOS_INLINE float HM80_internal_energy_from_density_and_temperature(float density, float T,
                                                                   const struct HM80_params *m) {
  if (!(density > 0.f) || !(T > 0.f))
    return 0.f * HM80_pressure_from_density_and_temperature(density, T, m) +
           hm80_exp_d(m->log_u_lo);
  {
    const float log_rho = hm80_log_input(density);
    return hm80_exp(hm80_log_u_from_log_T(m, log_rho, hm80_log_input(T)));
  }
}

/* The slopes dL/dx and dL/dy (x = ln rho, y = ln u) of a table t bilinear
 * on cell c: the differences of the bilinear form at the cell's edges. */
EOS_INLINE void hm80_log_slopes(const struct HM80_params *m, const float *t,
                                const struct hm80_cell *c, double *dLdx, double *dLdy) {
  struct hm80_cell e = *c;
  double lo, hi;
  e.fr = 0.f;
  lo = hm80_bilinear(t, m->num_u, &e);
  e.fr = 1.f;
  hi = hm80_bilinear(t, m->num_u, &e);
  *dLdx = (hi - lo) * m->inv_log_rho_step;
  e = *c;
  e.fu = 0.f;
  lo = hm80_bilinear(t, m->num_u, &e);
  e.fu = 1.f;
  hi = hm80_bilinear(t, m->num_u, &e);
  *dLdy = (hi - lo) * m->inv_log_u_step;
}

/* dP/drho|_u (which = 0) or dP/du|_rho (which = 1) of P = exp(L(ln rho,
 * ln u)): P/rho dL/dx, P/u dL/dy; 0 where P is 0 (u <= 0, rho <= 0). */
EOS_INLINE float hm80_dP(const struct HM80_params *m, float density, float u, int which) {
  if (!(u > 0.f) || !(density > 0.f))
    return 0.f * HM80_pressure_from_internal_energy(density, u, m);
  {
    const float rho = eos_minf(density, FLT_MAX), uu = eos_minf(u, FLT_MAX);
    struct hm80_cell c;
    double dLdx, dLdy;
    float P;
    hm80_locate(m, hm80_clamp_log(logf(rho)), hm80_clamp_log(logf(uu)), &c);
    P = hm80_exp(hm80_bilinear(m->log_P, m->num_u, &c));
    hm80_log_slopes(m, m->log_P, &c, &dLdx, &dLdy);
    {
      const double d = which ? (double)P / uu * dLdy : (double)P / rho * dLdx;
      return eos_finite_float(d);
    }
  }
}

/* dP/drho|_u of the interpolant. */
EOS_INLINE float HM80_dP_drho_from_internal_energy(float density, float u,
                                                   const struct HM80_params *m) {
  return hm80_dP(m, density, u, 0);
}

/* dP/du|_rho of the interpolant. */
EOS_INLINE float HM80_dP_du_from_internal_energy(float density, float u,
                                                 const struct HM80_params *m) {
  return hm80_dP(m, density, u, 1);
}

/* Gamma = (1/rho) dP/du|_rho. */
EOS_INLINE float HM80_gruneisen_parameter_from_internal_energy(float density, float u,
                                                               const struct HM80_params *m) {
  const double r = density > 0.f ? (double)eos_minf(density, FLT_MAX) : (double)FLT_MIN;
  return eos_finite_float((double)hm80_dP(m, density, u, 1) / r);
}

/* K_s = rho c_s^2 with the family's sound speed. */
EOS_INLINE float HM80_bulk_modulus_from_internal_energy(float density, float u,
                                                        const struct HM80_params *m) {
  const double c = HM80_soundspeed_from_internal_energy(density, u, m);
  const double r = density > 0.f ? (double)eos_minf(density, FLT_MAX) : 0.;
  return (float)eos_min(r * c * c, (double)FLT_MAX);
}

/* c_v = du/dT|_rho = u / (T dlnT/dlnu) of T = exp(log T bilinear); FLT_MAX
 * where T does not rise with u (the repaired flat parts of the T block);
 * 0 where T is 0 (u <= 0, rho <= 0). */
EOS_INLINE float HM80_specific_heat_from_internal_energy(float density, float u,
                                                         const struct HM80_params *m) {
  if (!(u > 0.f) || !(density > 0.f))
    return 0.f * HM80_temperature_from_internal_energy(density, u, m);
  {
    const float rho = eos_minf(density, FLT_MAX), uu = eos_minf(u, FLT_MAX);
    struct hm80_cell c;
    double dLdx, dLdy, T;
    hm80_locate(m, hm80_clamp_log(logf(rho)), hm80_clamp_log(logf(uu)), &c);
    T = hm80_exp(hm80_bilinear(m->log_T, m->num_u, &c));
    hm80_log_slopes(m, m->log_T, &c, &dLdx, &dLdy);
    if (!(T * dLdy > 0.)) return FLT_MAX;
    return (float)eos_min((double)uu / (T * dLdy), (double)FLT_MAX);
  }
}

#endif /* EOSKIT_PLANETARY_HM80_H */
