/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the Hubbard & MacFarlane (1980) table family of the planetary EoS
 * (HM80_HHe, HM80_ice, HM80_rock).
 *
 * Tables are prepared once by build_HM80() (hm80_build.cpp); the kernels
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
 * Every kernel returns a finite number for any non-NaN input (sound speeds
 * > 0) and NaN for a NaN input. */
#ifndef EOSKIT_PLANETARY_HM80_H
#define EOSKIT_PLANETARY_HM80_H

#include <float.h>
#include <math.h>

#include "../../eos.h"
#include "../../inline.h"
#include "scan_bisect.h"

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
  /* Non-zero: SWIFT's c_s instead (EoS:planetary_soundspeed: swift), from
   * SWIFT's bulk modulus K (0 for H-He), gamma and pressure floor. */
  int soundspeed_swift;
  float swift_bulk_modulus, swift_gamma, swift_P_min_for_c;
  /* Search ranges of the inverse functions (natural logs). */
  float log_u_lo, log_u_hi, log_rho_lo, log_rho_hi;
};

#define HM80_LOG_MAX 88.7f
#define HM80_LOG_MIN -87.3f

/* exp(x) for a log P or log T: 0 below HM80_LOG_MIN (and for NaN), capped
 * at exp(HM80_LOG_MAX); the tests are branches, off the dependent chain. */
EOS_INLINE float hm80_exp(float x) {
  if (!(x > HM80_LOG_MIN)) return 0.f;
  if (x > HM80_LOG_MAX) x = HM80_LOG_MAX;
  return expf(x);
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

/* exp of the bilinear value of table t (log P or log T) at (rho, u) > 0:
 * SWIFT's method.  +inf is read as FLT_MAX by branches off the dependent
 * chain (logf of a positive finite float lies in [-103.3, 88.8], so the
 * cell needs no clamp of the logs: hm80_log_P's clamps would add four
 * min/max to the chain of every call). */
EOS_INLINE float hm80_forward(const struct HM80_params *m, const float *t, float density,
                              float u) {
  struct hm80_cell c;
  if (density > FLT_MAX) density = FLT_MAX;
  if (u > FLT_MAX) u = FLT_MAX;
  hm80_locate(m, logf(density), logf(u), &c);
  return hm80_exp(hm80_bilinear(t, m->num_u, &c));
}

/* P(rho, u): SWIFT's method; 0 for u <= 0 (as SWIFT) or rho <= 0. */
EOS_INLINE float HM80_pressure_from_internal_energy(float density, float u,
                                                    const struct HM80_params *m) {
  if (!(u > 0.f) || !(density > 0.f)) return eos_nan_or(density, u, 0.f);
  return hm80_forward(m, m->log_P, density, u);
}

/* T(rho, u) from the T block; 0 for u <= 0 or rho <= 0. */
EOS_INLINE float HM80_temperature_from_internal_energy(float density, float u,
                                                       const struct HM80_params *m) {
  if (!(u > 0.f) || !(density > 0.f)) return eos_nan_or(density, u, 0.f);
  return hm80_forward(m, m->log_T, density, u);
}

/* SWIFT's c_s (EoS:planetary_soundspeed: swift): sqrt(K/rho) where the
 * material has a bulk modulus K (ice, rock), else sqrt(gamma P/rho) (H-He),
 * with P -> swift_P_min_for_c where that gives c <= 0.  c_min for rho <= 0;
 * NaN for a NaN input. */
EOS_INLINE float HM80_soundspeed_swift(float density, float u, const struct HM80_params *m) {
  float c;
  if (!(density > 0.f)) return eos_nan_or(density, u, m->c_min);
  if (m->swift_bulk_modulus != 0.f)
    return eos_minf(sqrtf(m->swift_bulk_modulus / density), FLT_MAX);
  c = sqrtf(m->swift_gamma * HM80_pressure_from_internal_energy(density, u, m) / density);
  if (c <= 0.f) c = sqrtf(m->swift_gamma * m->swift_P_min_for_c / density);
  return eos_minf(c, FLT_MAX);
}

/* c_s(rho, u) = sqrt(dP/drho|_u + P/rho^2 dP/du|_rho) of the interpolant,
 * at least sqrt(P/rho) and c_min. */
EOS_INLINE float HM80_soundspeed_from_internal_energy(float density, float u,
                                                      const struct HM80_params *m) {
  if (m->soundspeed_swift) return HM80_soundspeed_swift(density, u, m);
  if (!(u > 0.f) || !(density > 0.f)) return eos_nan_or(density, u, m->c_min);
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
  if (isunordered(density, u)) return density + u;
  {
    const float log_rho = hm80_log_input(density > 0.f ? density : FLT_MIN);
    const float log_u = (u > 0.f) ? eos_maxf(hm80_log_input(u), m->log_u_lo) : m->log_u_lo;
    return hm80_s_log(m, log_rho, eos_minf(log_u, m->log_u_hi));
  }
}

/* u(rho, s): the inverse of the same map. */
EOS_INLINE float HM80_internal_energy_from_entropy(float density, float entropy,
                                                   const struct HM80_params *m) {
  if (isunordered(density, entropy)) return density + entropy;
  {
    const float log_rho = hm80_log_input(density > 0.f ? density : FLT_MIN);
    const float s = eos_minf(eos_maxf(entropy, -FLT_MAX), FLT_MAX);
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
}

/* Root finding (scan_bisect.h): the residuals F = g - target, x a log. */
enum hm80_root_kind {
  hm80_root_u_from_P = 0,  /* x = log u:   log P(rho = e^a, u = e^x) */
  hm80_root_u_from_T,      /* x = log u:   log T(rho = e^a, u = e^x) */
  hm80_root_rho_from_PT,   /* x = log rho: log P(rho = e^x, T = e^a) */
  hm80_root_rho_from_Pu    /* x = log rho: log P(rho = e^x, u = e^a) */
};

static inline float hm80_log_u_from_log_T(const struct HM80_params *m, float log_rho,
                                          float log_T);

static inline double hm80_F(int kind, float a, double x, float target, const void *params) {
  const struct HM80_params *m = (const struct HM80_params *)params;
  /* The float argument a public kernel would see for e^x. */
  const float xf = logf((float)exp(x));
  switch (kind) {
    case hm80_root_u_from_P: return (double)hm80_log_P(m, a, xf) - target;
    case hm80_root_u_from_T: return (double)hm80_log_T(m, a, xf) - target;
    case hm80_root_rho_from_PT:
      return (double)hm80_log_P(m, xf, hm80_log_u_from_log_T(m, xf, a)) - target;
    default: return (double)hm80_log_P(m, xf, a) - target;
  }
}

EOS_INLINE struct eos_root_problem hm80_problem(const struct HM80_params *m,
                                                enum hm80_root_kind kind, float a,
                                                float target) {
  return eos_root_problem_make(hm80_F, kind, a, target, m);
}

/* log u(rho, T): T is non-decreasing in u on every row, so plain bisection
 * over the search range (clamped to it when T is not reached). */
static inline float hm80_log_u_from_log_T(const struct HM80_params *m, float log_rho,
                                          float log_T) {
  const struct eos_root_problem p = hm80_problem(m, hm80_root_u_from_T, log_rho, log_T);
  return (float)eos_root_monotone(&p, m->log_u_lo, m->log_u_hi);
}

/* u(rho, P): the lowest u with P(rho, u) = P. */
EOS_INLINE float HM80_internal_energy_from_pressure(float density, float pressure,
                                                    const struct HM80_params *m) {
  if (isunordered(density, pressure)) return density + pressure;
  {
    const float log_rho = hm80_log_input(density > 0.f ? density : FLT_MIN);
    const float log_P = (pressure > 0.f) ? hm80_log_input(pressure) : HM80_LOG_MIN;
    const struct eos_root_problem p = hm80_problem(m, hm80_root_u_from_P, log_rho, log_P);
    return hm80_exp_d(eos_root_scan(&p, m->log_u_lo, m->log_u_hi, 4 * m->num_u, 0));
  }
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
  if (!(density > 0.f) || !(T > 0.f)) return eos_nan_or(density, T, 0.f);
  {
    const float log_rho = hm80_log_input(density);
    return hm80_exp(hm80_log_P(m, log_rho, hm80_log_u_from_log_T(m, log_rho,
                                                                  hm80_log_input(T))));
  }
}

/* rho(P, T): the highest density in the table range with P(rho, T) = P;
 * clamped to the range if P is not reached; the low end of the range for
 * P <= 0 or T <= 0; NaN for a NaN input. */
EOS_INLINE float HM80_density_from_pressure_and_temperature(float P, float T,
                                                            const struct HM80_params *m) {
  /* No density gives P <= 0: the low end of the clamp range. */
  if (!(P > 0.f) || !(T > 0.f)) return eos_nan_or(P, T, hm80_exp_d(m->log_rho_lo));
  {
    const struct eos_root_problem p =
        hm80_problem(m, hm80_root_rho_from_PT, hm80_log_input(T), hm80_log_input(P));
    return hm80_exp_d(eos_root_scan(&p, m->log_rho_lo, m->log_rho_hi, 2 * m->num_rho, 1));
  }
}

/* rho(P, u): SWIFT's semantics -- the root of P(rho, u) = P closest (in
 * log rho) to rho_ref within a factor 10 either side; rho_sph if none, or if
 * u <= 0, P <= 0 or rho_ref <= 0; NaN if any input is NaN. */
EOS_INLINE float HM80_density_from_pressure_and_internal_energy(float P, float u,
                                                                float rho_ref, float rho_sph,
                                                                const struct HM80_params *m) {
  if (!(u > 0.f) || !(P > 0.f) || !(rho_ref > 0.f) || rho_sph != rho_sph)
    return eos_nan_or(P, u, eos_nan_or(rho_ref, rho_sph, rho_sph));
  {
    const struct eos_root_problem p =
        hm80_problem(m, hm80_root_rho_from_Pu, hm80_log_input(u), hm80_log_input(P));
    double x;
    const int found = eos_root_nearest(&p, hm80_log_input(rho_ref), 2.302585092994046 /* ln 10 */,
                                       0.5 * m->log_rho_step, &x);
    return found == 2 ? rho_ref : found ? hm80_exp_d(x) : rho_sph;
  }
}

/* Out-of-table flags (eos_table_flag): ln rho and ln u against the grid's
 * ends (where P, c_s and T extrapolate from the edge cells); 0 for NaN. */
EOS_INLINE int HM80_out_of_table_from_internal_energy(float density, float u,
                                                      const struct HM80_params *m) {
  if (isunordered(density, u)) return 0;
  {
    const float lr = density > 0.f ? hm80_log_input(density) : -HUGE_VALF;
    const float lu = u > 0.f ? hm80_log_input(u) : -HUGE_VALF;
    const float lr_hi = m->log_rho_min + (float)(m->num_rho - 1) * m->log_rho_step;
    const float lu_hi = m->log_u_min + (float)(m->num_u - 1) * m->log_u_step;
    return (lr < m->log_rho_min ? eos_table_density_low : 0) |
           (lr > lr_hi ? eos_table_density_high : 0) |
           (lu < m->log_u_min ? eos_table_energy_low : 0) |
           (lu > lu_hi ? eos_table_energy_high : 0);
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
  return eos_finite_float(r * c * c);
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
