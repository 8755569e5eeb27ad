/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the SESAME-style table family of the planetary EoS (SESAME 2140,
 * 7530, 7154, SS08, AQUA, CMS19, CD21, ANEOS and the custom tables 900-909).
 *
 * The tables are prepared once by build_SESAME() (sesame_build.cpp); these
 * kernels only read the prepared arrays.  Internal units throughout.
 *
 *  - P(rho, u) and c_s(rho, u) are SWIFT's sesame.h method: bilinear in
 *    (log rho, log u) on the u(rho, T) rows, log P and log c interpolated,
 *    SWIFT's duplicate and edge handling, extrapolation from the edge cell.
 *  - T(rho, u): log T interpolated on the same cell (SWIFT's line method,
 *    written as a linear interpolation in log rho); beyond a row's u range
 *    T is continued proportional to u.
 *  - s(rho, u): the prepared s column (non-decreasing along T), linear in s
 *    on the same cell, continued beyond a row's u range by ds = du/T with
 *    T proportional to u; the density weight is clamped to [0, 1] so that s
 *    is non-decreasing in u and can be inverted.
 *  - (rho, s) and (rho, P) functions invert s(u) and P(u) at fixed rho by
 *    bracketed bisection; rho(P, T) and rho(P, u) invert over density.
 *  - P(rho, T): log P bilinear in (log rho, log T).
 *  - Optional resampled mode (off by default): P, c_s, T and s(rho, u)
 *    bilinear in (rho, u) on a grid uniform in the inputs' float bits,
 *    filled from the kernels above; no search, log or exp; the cells where
 *    the grid is not within 1e-2 of these kernels use them instead.
 * Every kernel returns a finite number for any non-NaN input (sound speeds
 * > 0) and NaN for a NaN input.  See doc/table_families.md for the
 * policies. */
#ifndef EOSKIT_PLANETARY_SESAME_H
#define EOSKIT_PLANETARY_SESAME_H

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "../../eos.h"
#include "../../inline.h"
#include "scan_bisect.h"

/* Prepared SESAME-style table.  Arrays are owned by the C++ builder;
 * index [i_rho * num_T + i_T]. */
struct SESAME_params {
  int num_rho, num_T;
  const float *log_rho; /* [num_rho], increasing */
  const float *log_T;   /* [num_T], increasing */
  const float *log_u;   /* non-decreasing along T (SWIFT's monotone fix) */
  const float *P;       /* > 0 (SWIFT's P_tiny floor) */
  const float *log_P;   /* logf(P) */
  const float *c;       /* sound speed as in the table (may be <= 0) */
  const float *s;       /* specific entropy, non-decreasing along T */
  float P_tiny, c_tiny; /* SWIFT's 1e-3 x smallest positive value */
  /* Search ranges of the inverse functions (natural logs). */
  float log_u_lo, log_u_hi, log_rho_lo, log_rho_hi;
  /* O(1) density index map, built by build_SESAME() (NULL: SWIFT's binary
   * search; both give the same index, see sesame_find_map): a uniform
   * auxiliary grid of idx_n_rho cells, k = floor((x - x0) * inv), with
   * idx_n_rho + 1 entries; entry k is the bracketing index at the lower
   * edge of cell k (the last one at the upper end). */
  int idx_n_rho;
  float idx_rho_x0, idx_rho_inv;
  const unsigned short *idx_rho;
  /* logf(c) where c > 0, -inf elsewhere (NULL: computed per call). */
  const float *log_c;
  /* Optional resampled grid (EoS:table_resample_cells_per_octave; rs_P =
   * NULL: off), see sesame_rs_cell.  Nodes are uniform in the bits of the
   * float inputs: node i of rho is the float with bits rs_rho_b0 + (i <<
   * rs_shift), so 2^(23 - rs_shift) cells per octave, and the box holds
   * bits in [b0, b0 + nb).  Values [i_rho * rs_nu + i_u]. */
  unsigned int rs_rho_b0, rs_rho_nb, rs_u_b0, rs_u_nb;
  int rs_shift, rs_nu;
  float rs_inv; /* 2^-rs_shift */
  const float *rs_P, *rs_c, *rs_T, *rs_s;
  /* Per cell (index of its first node): SESAME_RS_EXACT_* bits of the
   * functions that take the exact path there (the grid is not accurate
   * enough in that cell, see resample_sesame). */
  const unsigned char *rs_exact;
};

enum {
  SESAME_RS_EXACT_P = 1,
  SESAME_RS_EXACT_C = 2,
  SESAME_RS_EXACT_T = 4,
  SESAME_RS_EXACT_S = 8
};

/* Largest argument of expf() with a finite result, and the smallest one
 * that still gives a normal float. */
#define SESAME_LOG_MAX 88.7f
#define SESAME_LOG_MIN -87.3f

/* SWIFT's find_value_in_monot_incr_array: the index i with
 * a[i] <= x < a[i+1], -1 below a[0] and n at or above a[n-1]. */
EOS_INLINE int sesame_find(float x, const float *a, int n) {
  int lo = 0, hi = n;
  while (hi - lo > 1) {
    const int mid = (hi + lo) / 2;
    if (a[mid] <= x)
      lo = mid;
    else
      hi = mid;
  }
  if (x < a[0]) return -1;
  if (a[n - 1] <= x) return n;
  return lo;
}

/* The same index as sesame_find (the last i with a[i] <= x, -1 below a[0],
 * n at or above a[n-1], 0 for NaN) in O(1).  map[k] and map[k + 1] are the
 * bracketing indices at the edges of the auxiliary cell of x, so the answer
 * lies in [map[k], map[k + 1]]: one branch-free step when at most one knot
 * lies inside the cell (most cells), else a binary search over the knots
 * of that cell only (where the table crowds its knots).  The two closing
 * loops move the index to the exact bracketing one, so rounding of the map
 * can never change the result (they do not run in practice). */
EOS_INLINE int sesame_find_map(float x, const float *a, int n, const unsigned short *map,
                               int n_map, float x0, float inv) {
  if (!(x >= a[0])) return (x < a[0]) ? -1 : 0;
  if (a[n - 1] <= x) return n;
  {
    const float q = (x - x0) * inv;
    const int k = q > 0.f ? (q < (float)(n_map - 1) ? (int)q : n_map - 1) : 0;
    int i = map[k], h = map[k + 1] + 1;
    if (h - i > 2) {
      while (h - i > 1) {
        const int mid = (i + h) >> 1;
        if (a[mid] <= x)
          i = mid;
        else
          h = mid;
      }
    } else {
      i = (a[h - 1] <= x) ? h - 1 : i;
    }
    while (a[i] > x) --i;       /* a[0] <= x ends it */
    while (a[i + 1] <= x) ++i;  /* a[n - 1] > x ends it */
    return i;
  }
}

/* The same index as sesame_find without a data-dependent branch: a binary
 * search of fixed length (it depends on n only) whose steps are
 * conditional moves, then the two end rules as conditional moves.  The rows
 * crowd their knots at low T, so no auxiliary grid settles them in one
 * step; mispredicted branches there cost more than the search (measured:
 * 24-44 ns per cell against 34-64 ns with per-row maps). */
EOS_INLINE int sesame_find_branchless(float x, const float *a, int n) {
  int base = 0, len = n;
  while (len > 1) {
    const int half = len >> 1;
    base = (a[base + half] <= x) ? base + half : base;
    len -= half;
  }
  base = (x < a[0]) ? -1 : base;
  return (a[n - 1] <= x) ? n : base;
}

/* SWIFT's edge rule: -1 -> 0, n -> n - 2 (extrapolate from the edge cell). */
EOS_INLINE int sesame_clamp_index(int i, int n) {
  if (i <= -1) return 0;
  if (i >= n) return n - 2;
  return i;
}

EOS_INLINE float sesame_exp(float x) {
  if (!(x > SESAME_LOG_MIN)) return 0.f; /* also NaN -> 0 */
  return expf(eos_minf(x, SESAME_LOG_MAX));
}

/* The interpolation cell of (log rho, log u), exactly as SWIFT computes it. */
struct sesame_cell {
  int i_rho, j1, j2; /* density index; T index in rows i_rho and i_rho+1 */
  int o1, o2;        /* -1 / +1: log u below / above that row, else 0 */
  float w, f1, f2;   /* fractions (may lie outside [0, 1]) */
};

EOS_INLINE float sesame_frac(float x, float a, float b) {
  return (b != a) ? (x - a) / (b - a) : 1.f; /* SWIFT's duplicate rule */
}

/* The rest of the cell once its indices are known: density index i
 * (clamped), raw T indices j1, j2 of log u in rows i and i + 1. */
EOS_INLINE void sesame_cell_at(const struct SESAME_params *m, int i, int j1, int j2,
                               float log_rho, float log_u, struct sesame_cell *c) {
  const int nT = m->num_T;
  const float *row1 = m->log_u + i * nT;
  const float *row2 = row1 + nT;
  c->i_rho = i;
  c->o1 = j1 < 0 ? -1 : (j1 >= nT ? 1 : 0);
  c->o2 = j2 < 0 ? -1 : (j2 >= nT ? 1 : 0);
  c->j1 = sesame_clamp_index(j1, nT);
  c->j2 = sesame_clamp_index(j2, nT);
  c->w = sesame_frac(log_rho, m->log_rho[i], m->log_rho[i + 1]);
  c->f1 = sesame_frac(log_u, row1[c->j1], row1[c->j1 + 1]);
  c->f2 = sesame_frac(log_u, row2[c->j2], row2[c->j2 + 1]);
}

/* The cell, located with SWIFT's three binary searches (the direct
 * method; kept as the reference of the O(1) maps). */
EOS_INLINE void sesame_locate_direct(const struct SESAME_params *m, float log_rho, float log_u,
                                     struct sesame_cell *c) {
  const int nT = m->num_T;
  const int i = sesame_clamp_index(sesame_find(log_rho, m->log_rho, m->num_rho), m->num_rho);
  const float *row1 = m->log_u + i * nT;
  sesame_cell_at(m, i, sesame_find(log_u, row1, nT), sesame_find(log_u, row1 + nT, nT), log_rho,
                 log_u, c);
}

/* The same cell through the O(1) density map (when the builder made it)
 * and the branch-free row searches. */
EOS_INLINE void sesame_locate(const struct SESAME_params *m, float log_rho, float log_u,
                              struct sesame_cell *c) {
  const int nT = m->num_T;
  if (!m->idx_rho) {
    sesame_locate_direct(m, log_rho, log_u, c);
    return;
  }
  {
    const int i = sesame_clamp_index(sesame_find_map(log_rho, m->log_rho, m->num_rho,
                                                     m->idx_rho, m->idx_n_rho, m->idx_rho_x0,
                                                     m->idx_rho_inv),
                                     m->num_rho);
    const float *row1 = m->log_u + i * nT;
    sesame_cell_at(m, i, sesame_find_branchless(log_u, row1, nT),
                   sesame_find_branchless(log_u, row1 + nT, nT), log_rho, log_u, c);
  }
}

/* The resampled cell of (rho, u): 1 and the first node's index k and the
 * fractions if the grid exists and holds the state, else 0 (then the exact
 * path runs).  Within an octave a float's bits are linear in its value, so
 * the fractions are linear in rho and u and no log or exp is needed; the
 * unsigned box test also rejects rho, u <= 0, subnormals, inf and NaN. */
EOS_INLINE int sesame_rs_cell(const struct SESAME_params *m, float rho, float u, int *k,
                              float *t_rho, float *t_u) {
  uint32_t br, bu;
  if (!m->rs_P) return 0;
  memcpy(&br, &rho, sizeof br);
  memcpy(&bu, &u, sizeof bu);
  br -= m->rs_rho_b0;
  bu -= m->rs_u_b0;
  if (br >= m->rs_rho_nb || bu >= m->rs_u_nb) return 0;
  {
    const uint32_t mask = ((uint32_t)1 << m->rs_shift) - 1;
    *k = (int)(br >> m->rs_shift) * m->rs_nu + (int)(bu >> m->rs_shift);
    *t_rho = (float)(br & mask) * m->rs_inv;
    *t_u = (float)(bu & mask) * m->rs_inv;
  }
  return 1;
}

/* Bilinear in (rho, u) on one resampled array. */
EOS_INLINE float sesame_rs_value(const struct SESAME_params *m, const float *v, int k,
                                 float t_rho, float t_u) {
  const float *a = v + k, *b = a + m->rs_nu;
  return (1.f - t_rho) * ((1.f - t_u) * a[0] + t_u * a[1]) +
         t_rho * ((1.f - t_u) * b[0] + t_u * b[1]);
}

/* Inputs: non-positive (or NaN) density or u are handled by the callers;
 * +inf is clamped to FLT_MAX so that every log is finite. */
/* exp of a solver result, in double so that u or rho keeps float precision. */
EOS_INLINE float sesame_exp_d(double x) {
  if (!(x > SESAME_LOG_MIN)) return 0.f;
  return (float)exp(eos_min(x, (double)SESAME_LOG_MAX));
}

EOS_INLINE float sesame_log_input(float x) { return logf(eos_minf(x, FLT_MAX)); }

/* log P on a located cell, SWIFT's method.  With the prepared log table
 * (m->log_P, fast) the four logf() calls of SWIFT's kernel are table reads
 * of the same values (log_P = logf(P) of the same floats, so the result is
 * bit-for-bit the same); use_table = 0 is SWIFT's per-call logf. */
EOS_INLINE float sesame_log_P_cell(const struct SESAME_params *m, const struct sesame_cell *c,
                                   int use_table) {
  const int k1 = c->i_rho * m->num_T + c->j1, k2 = (c->i_rho + 1) * m->num_T + c->j2;
  float P_1 = m->P[k1], P_2 = m->P[k1 + 1], P_3 = m->P[k2], P_4 = m->P[k2 + 1];
  float f1 = c->f1, f2 = c->f2;
  /* Below the minimum u at this rho: use the lowest table values. */
  if (c->i_rho > 0 && (f1 < 0.f || f2 < 0.f || P_1 > P_2 || P_3 > P_4)) {
    f1 = 0.f;
    f2 = 0.f;
  }
  {
    int num_non_pos = (P_1 <= 0.f) + (P_2 <= 0.f) + (P_3 <= 0.f) + (P_4 <= 0.f);
    if (num_non_pos > 0) {
      if (num_non_pos > 2 || m->P_tiny == 0.f || c->w < 0.f || f1 < 0.f || f2 < 0.f)
        return -FLT_MAX; /* SWIFT returns P = 0 */
      if (P_1 <= 0.f) P_1 = m->P_tiny;
      if (P_2 <= 0.f) P_2 = m->P_tiny;
      if (P_3 <= 0.f) P_3 = m->P_tiny;
      if (P_4 <= 0.f) P_4 = m->P_tiny;
      use_table = 0;
    }
  }
  if (use_table && m->log_P) {
    P_1 = m->log_P[k1];
    P_2 = m->log_P[k1 + 1];
    P_3 = m->log_P[k2];
    P_4 = m->log_P[k2 + 1];
  } else {
    P_1 = logf(P_1);
    P_2 = logf(P_2);
    P_3 = logf(P_3);
    P_4 = logf(P_4);
  }
  {
    const float P_1_2 = (1.f - f1) * P_1 + f1 * P_2;
    const float P_3_4 = (1.f - f2) * P_3 + f2 * P_4;
    return (1.f - c->w) * P_1_2 + c->w * P_3_4;
  }
}

/* log P(rho, u) of SWIFT's method, for u > 0 and rho > 0 (O(1) cell). */
EOS_INLINE float sesame_log_P_rho_u(const struct SESAME_params *m, float log_rho,
                                    float log_u) {
  struct sesame_cell c;
  sesame_locate(m, log_rho, log_u, &c);
  return sesame_log_P_cell(m, &c, 1);
}

/* P(rho, u): SWIFT's method; 0 for u <= 0 (as SWIFT) or rho <= 0. */
EOS_INLINE float SESAME_pressure_from_internal_energy(float density, float u,
                                                      const struct SESAME_params *m) {
  int k;
  float tr, tu;
  if (sesame_rs_cell(m, density, u, &k, &tr, &tu) && !(m->rs_exact[k] & SESAME_RS_EXACT_P))
    return sesame_rs_value(m, m->rs_P, k, tr, tu);
  if (!(u > 0.f) || !(density > 0.f)) return eos_nan_or(density, u, 0.f);
  return sesame_exp(sesame_log_P_rho_u(m, sesame_log_input(density), sesame_log_input(u)));
}

/* c_s on a located cell, SWIFT's method; with the prepared table log_c
 * (logf(c) for c > 0, -inf for c <= 0) the logf() calls are table reads of
 * the same values; any c <= 0 takes SWIFT's c_tiny path. */
EOS_INLINE float sesame_c_cell(const struct SESAME_params *m, const struct sesame_cell *c,
                               int use_table) {
  const int k1 = c->i_rho * m->num_T + c->j1, k2 = (c->i_rho + 1) * m->num_T + c->j2;
  float c_1, c_2, c_3, c_4;
  float f1 = c->f1, f2 = c->f2, r;
  if (use_table && m->log_c && m->log_c[k1] > -FLT_MAX && m->log_c[k1 + 1] > -FLT_MAX &&
      m->log_c[k2] > -FLT_MAX && m->log_c[k2 + 1] > -FLT_MAX) {
    c_1 = m->log_c[k1];
    c_2 = m->log_c[k1 + 1];
    c_3 = m->log_c[k2];
    c_4 = m->log_c[k2 + 1];
  } else {
    c_1 = m->c[k1];
    c_2 = m->c[k1 + 1];
    c_3 = m->c[k2];
    c_4 = m->c[k2 + 1];
    {
      const int num_non_pos = (c_1 <= 0.f) + (c_2 <= 0.f) + (c_3 <= 0.f) + (c_4 <= 0.f);
      if (num_non_pos > 2) return m->c_tiny;
      if (num_non_pos > 0) {
        if (c->w < 0.f || f1 < 0.f || f2 < 0.f) return m->c_tiny;
        if (c_1 <= 0.f) c_1 = m->c_tiny;
        if (c_2 <= 0.f) c_2 = m->c_tiny;
        if (c_3 <= 0.f) c_3 = m->c_tiny;
        if (c_4 <= 0.f) c_4 = m->c_tiny;
      }
    }
    c_1 = logf(c_1);
    c_2 = logf(c_2);
    c_3 = logf(c_3);
    c_4 = logf(c_4);
  }
  if (c->i_rho > 0 && (f1 < 0.f || f2 < 0.f || c_1 > c_2 || c_3 > c_4)) {
    f1 = 0.f;
    f2 = 0.f;
  }
  r = sesame_exp((1.f - c->w) * ((1.f - f1) * c_1 + f1 * c_2) +
                 c->w * ((1.f - f2) * c_3 + f2 * c_4));
  return (r > m->c_tiny) ? r : m->c_tiny;
}

/* c_s(rho, u): SWIFT's method; c_tiny where SWIFT returns 0 or c_tiny. */
EOS_INLINE float SESAME_soundspeed_from_internal_energy(float density, float u,
                                                        const struct SESAME_params *m) {
  int k;
  float tr, tu;
  if (sesame_rs_cell(m, density, u, &k, &tr, &tu) && !(m->rs_exact[k] & SESAME_RS_EXACT_C))
    return sesame_rs_value(m, m->rs_c, k, tr, tu);
  if (!(u > 0.f) || !(density > 0.f)) return eos_nan_or(density, u, m->c_tiny);
  {
    struct sesame_cell c;
    sesame_locate(m, sesame_log_input(density), sesame_log_input(u), &c);
    return sesame_c_cell(m, &c, 1);
  }
}

/* The direct method (SWIFT's sesame.h as it is: three binary searches and
 * four logf per call), the reference of the O(1) path in the tests and the
 * speed benchmark.  Same results. */
EOS_INLINE float SESAME_pressure_from_internal_energy_direct(float density, float u,
                                                             const struct SESAME_params *m) {
  if (!(u > 0.f) || !(density > 0.f)) return eos_nan_or(density, u, 0.f);
  {
    struct sesame_cell c;
    sesame_locate_direct(m, sesame_log_input(density), sesame_log_input(u), &c);
    return sesame_exp(sesame_log_P_cell(m, &c, 0));
  }
}

EOS_INLINE float SESAME_soundspeed_from_internal_energy_direct(float density, float u,
                                                               const struct SESAME_params *m) {
  if (!(u > 0.f) || !(density > 0.f)) return eos_nan_or(density, u, m->c_tiny);
  {
    struct sesame_cell c;
    sesame_locate_direct(m, sesame_log_input(density), sesame_log_input(u), &c);
    return sesame_c_cell(m, &c, 0);
  }
}

/* log T on row i at log u: interpolated in the row; beyond the row's u
 * range T is continued proportional to u (constant c_v from the end
 * point), instead of extrapolating a possibly flat end cell. */
EOS_INLINE float sesame_row_log_T(const struct SESAME_params *m, int i, int j, int o, float f,
                                  float log_u) {
  const float *lT = m->log_T, *lu = m->log_u + i * m->num_T;
  if (o < 0) return lT[0] + (log_u - lu[0]);
  if (o > 0) return lT[m->num_T - 1] + (log_u - lu[m->num_T - 1]);
  return lT[j] + f * (lT[j + 1] - lT[j]);
}

/* s on row i at log u: interpolated in the row; beyond the row's u range
 * ds = du/T with T proportional to u: s_end + (u_end / T_end) ln(u / u_end). */
EOS_INLINE float sesame_row_s(const struct SESAME_params *m, int i, int j, int o, float f,
                              float log_u) {
  const float *lT = m->log_T, *lu = m->log_u + i * m->num_T, *s = m->s + i * m->num_T;
  const int n = m->num_T - 1;
  if (o < 0) return s[0] + sesame_exp(lu[0] - lT[0]) * (log_u - lu[0]);
  if (o > 0) return s[n] + sesame_exp(lu[n] - lT[n]) * (log_u - lu[n]);
  return s[j] + f * (s[j + 1] - s[j]);
}

/* log T(rho, u): log T interpolated along the rows, then linearly in log
 * rho (SWIFT's construction). */
EOS_INLINE float sesame_log_T_rho_u(const struct SESAME_params *m, float log_rho, float log_u) {
  struct sesame_cell c;
  sesame_locate(m, log_rho, log_u, &c);
  {
    const float T1 = sesame_row_log_T(m, c.i_rho, c.j1, c.o1, c.f1, log_u);
    const float T2 = sesame_row_log_T(m, c.i_rho + 1, c.j2, c.o2, c.f2, log_u);
    return T1 + c.w * (T2 - T1);
  }
}

/* T(rho, u); 0 for u <= 0 or rho <= 0. */
EOS_INLINE float SESAME_temperature_from_internal_energy(float density, float u,
                                                         const struct SESAME_params *m) {
  int k;
  float tr, tu;
  if (sesame_rs_cell(m, density, u, &k, &tr, &tu) && !(m->rs_exact[k] & SESAME_RS_EXACT_T))
    return sesame_rs_value(m, m->rs_T, k, tr, tu);
  if (!(u > 0.f) || !(density > 0.f)) return eos_nan_or(density, u, 0.f);
  return sesame_exp(sesame_log_T_rho_u(m, sesame_log_input(density), sesame_log_input(u)));
}

/* s(rho, u) for log u: the s column on the same cell, density weight
 * clamped to [0, 1]. */
EOS_INLINE float sesame_s_log(const struct SESAME_params *m, float log_rho, float log_u) {
  struct sesame_cell c;
  sesame_locate(m, log_rho, log_u, &c);
  {
    const float w = eos_minf(eos_maxf(c.w, 0.f), 1.f);
    const float a = sesame_row_s(m, c.i_rho, c.j1, c.o1, c.f1, log_u);
    const float b = sesame_row_s(m, c.i_rho + 1, c.j2, c.o2, c.f2, log_u);
    return a + w * (b - a);
  }
}

/* Root finding (scan_bisect.h): the residuals F = g - target, x a log. */
enum sesame_root_kind {
  sesame_root_u_from_s = 0, /* x = log u:   s(rho = e^a, u = e^x) (monotone) */
  sesame_root_u_from_P,     /* x = log u:   log P(rho = e^a, u = e^x) */
  sesame_root_rho_from_PT,  /* x = log rho: log P(rho = e^x, T = e^a) */
  sesame_root_rho_from_Pu,  /* x = log rho: log P(rho = e^x, u = e^a) */
  sesame_root_u_from_T      /* x = log u:   log T(rho = e^a, u = e^x) */
};

EOS_INLINE float sesame_log_P_rho_T(const struct SESAME_params *m, float log_rho,
                                    float log_T);

static inline double sesame_F(int kind, float a, double x, float target, const void *params) {
  const struct SESAME_params *m = (const struct SESAME_params *)params;
  /* The float argument a public kernel would see for e^x. */
  const float xf = logf((float)exp(x));
  switch (kind) {
    case sesame_root_u_from_s: return (double)sesame_s_log(m, a, xf) - target;
    case sesame_root_u_from_P: return (double)sesame_log_P_rho_u(m, a, xf) - target;
    case sesame_root_rho_from_PT: return (double)sesame_log_P_rho_T(m, xf, a) - target;
    case sesame_root_u_from_T: return (double)sesame_log_T_rho_u(m, a, xf) - target;
    default: return (double)sesame_log_P_rho_u(m, xf, a) - target;
  }
}

EOS_INLINE struct eos_root_problem sesame_problem(const struct SESAME_params *m,
                                                  enum sesame_root_kind kind, float a,
                                                  float target) {
  return eos_root_problem_make(sesame_F, kind, a, target, m);
}

/* u(rho, s): inverts s(rho, u) (non-decreasing in u) by bisection in log u. */
EOS_INLINE float SESAME_internal_energy_from_entropy(float density, float entropy,
                                                     const struct SESAME_params *m) {
  if (isunordered(density, entropy)) return density + entropy;
  {
    const float log_rho = sesame_log_input(density > 0.f ? density : FLT_MIN);
    const float s = eos_minf(eos_maxf(entropy, -FLT_MAX), FLT_MAX);
    const struct eos_root_problem p = sesame_problem(m, sesame_root_u_from_s, log_rho, s);
    return sesame_exp_d(eos_root_monotone(&p, m->log_u_lo, m->log_u_hi));
  }
}

/* s(rho, u); for u <= 0 the entropy at the lowest searched u. */
EOS_INLINE float SESAME_entropy_from_internal_energy(float density, float u,
                                                     const struct SESAME_params *m) {
  int k;
  float tr, tu;
  if (sesame_rs_cell(m, density, u, &k, &tr, &tu) && !(m->rs_exact[k] & SESAME_RS_EXACT_S))
    return sesame_rs_value(m, m->rs_s, k, tr, tu);
  if (isunordered(density, u)) return density + u;
  {
    const float log_rho = sesame_log_input(density > 0.f ? density : FLT_MIN);
    const float log_u = (u > 0.f) ? eos_maxf(sesame_log_input(u), m->log_u_lo) : m->log_u_lo;
    return sesame_s_log(m, log_rho, eos_minf(log_u, m->log_u_hi));
  }
}

/* The batch form of the four (rho, u) functions that have a resampled
 * array v (bit: its SESAME_RS_EXACT_* flag), the same bits as the scalar
 * kernel f: per block of 1024 states, the grid's cell and bilinear value
 * for every state (sesame_rs_cell and sesame_rs_value without branches: a
 * state outside the grid reads cell 0 and is marked), vectorised with
 * gathers, then f for the marked states and those of exact cells.  Without
 * a grid, the loop of f. */
EOS_INLINE void sesame_rs_batch(size_t n, const float *rho, const float *u,
                                const struct SESAME_params *m, const float *v, int bit,
                                float (*f)(float, float, const struct SESAME_params *),
                                float *out) {
  size_t c0, i;
  int kb[1024];
  if (!m->rs_P) {
    for (i = 0; i < n; ++i) out[i] = f(rho[i], u[i], m);
    return;
  }
  for (c0 = 0; c0 < n; c0 += 1024) {
    const size_t len = n - c0 < 1024 ? n - c0 : 1024;
    const float *r = rho + c0, *e = u + c0;
    float *o = out + c0;
    /* The parameters in locals: the stores to o could alias *m. */
    const int shift = m->rs_shift, nu = m->rs_nu;
    const uint32_t mask = ((uint32_t)1 << shift) - 1, b0r = m->rs_rho_b0, b0u = m->rs_u_b0;
    const uint32_t nbr = m->rs_rho_nb, nbu = m->rs_u_nb;
    const float inv = m->rs_inv;
    EOS_SIMD_LOOP
    for (i = 0; i < len; ++i) {
      uint32_t br, bu, in, k;
      memcpy(&br, &r[i], sizeof br);
      memcpy(&bu, &e[i], sizeof bu);
      br -= b0r;
      bu -= b0u;
      in = (uint32_t)((br < nbr) & (bu < nbu));
      k = ((br >> shift) * (uint32_t)nu + (bu >> shift)) & (0u - in);
      {
        /* sesame_rs_value, the same expression. */
        const float t_rho = (float)(br & mask) * inv, t_u = (float)(bu & mask) * inv;
        const int ka = (int)k, kb1 = (int)k + nu;
        o[i] = (1.f - t_rho) * ((1.f - t_u) * v[ka] + t_u * v[ka + 1]) +
               t_rho * ((1.f - t_u) * v[kb1] + t_u * v[kb1 + 1]);
      }
      kb[i] = (int)(k | ~(0u - in)); /* -1 outside the grid */
    }
    for (i = 0; i < len; ++i)
      if (kb[i] < 0 || (m->rs_exact[kb[i]] & bit)) o[i] = f(r[i], e[i], m);
  }
}

#define SESAME_RS_BATCH_(function, array, bit)                                            \
  EOS_INLINE void SESAME_batch_##function(size_t n, const float *rho, const float *u,     \
                                          const struct SESAME_params *m, float *out) {    \
    sesame_rs_batch(n, rho, u, m, m->array, bit, SESAME_##function, out);                 \
  }
SESAME_RS_BATCH_(pressure_from_internal_energy, rs_P, SESAME_RS_EXACT_P)
SESAME_RS_BATCH_(soundspeed_from_internal_energy, rs_c, SESAME_RS_EXACT_C)
SESAME_RS_BATCH_(temperature_from_internal_energy, rs_T, SESAME_RS_EXACT_T)
SESAME_RS_BATCH_(entropy_from_internal_energy, rs_s, SESAME_RS_EXACT_S)
#undef SESAME_RS_BATCH_

/* One step of the scan of sesame_u_from_P: F at x; on a sign change
 * against the previous point, *root is set and 1 returned. */
static inline int sesame_scan_step(const struct eos_root_problem *p, double x, double *x0,
                                   double *F0, double *root) {
  const double F1 = eos_root_F(p, x);
  if (F1 == 0.) {
    *root = x;
    return 1;
  }
  if ((F1 < 0.) != (*F0 < 0.)) {
    *root = eos_root_bisect(p, *x0, x, *F0);
    return 1;
  }
  *x0 = x;
  *F0 = F1;
  return 0;
}

/* u(rho, P): the lowest u with P(rho, u) = P.  P(rho, u) at fixed rho is
 * piecewise linear in log u between the knots of the two rows it uses (and
 * may jump at them, by SWIFT's below-minimum rule), so the scan visits every
 * knot of both rows and the midpoints between them (at most 4 num_T + 2
 * evaluations), then bisects the first sign change (<= 64 steps).  If P is
 * never reached, the end of the search range where |F| is smaller. */
static inline float sesame_u_from_log_P(const struct SESAME_params *m, float log_rho,
                                        float log_P) {
  const int nT = m->num_T;
  const int i = sesame_clamp_index(sesame_find(log_rho, m->log_rho, m->num_rho), m->num_rho);
  const float *r1 = m->log_u + i * nT, *r2 = r1 + nT;
  const double lo = m->log_u_lo, hi = m->log_u_hi;
  const struct eos_root_problem p = sesame_problem(m, sesame_root_u_from_P, log_rho, log_P);
  double x0 = lo, F0 = eos_root_F(&p, lo), root = lo;
  const double F_lo = F0;
  int a = 0, b = 0;
  if (F0 == 0.) return sesame_exp_d(lo);
  while (a < nT || b < nT) {
    double k;
    if (b >= nT || (a < nT && r1[a] <= r2[b]))
      k = r1[a++];
    else
      k = r2[b++];
    if (!(k > x0) || !(k < hi)) continue;
    if (sesame_scan_step(&p, 0.5 * (x0 + k), &x0, &F0, &root) ||
        sesame_scan_step(&p, k, &x0, &F0, &root))
      return sesame_exp_d(root);
  }
  if (sesame_scan_step(&p, 0.5 * (x0 + hi), &x0, &F0, &root) ||
      sesame_scan_step(&p, hi, &x0, &F0, &root))
    return sesame_exp_d(root);
  return sesame_exp_d(fabs(F_lo) <= fabs(F0) ? lo : hi);
}

EOS_INLINE float SESAME_internal_energy_from_pressure(float density, float pressure,
                                                      const struct SESAME_params *m) {
  if (isunordered(density, pressure)) return density + pressure;
  return sesame_u_from_log_P(m, sesame_log_input(density > 0.f ? density : FLT_MIN),
                             (pressure > 0.f) ? sesame_log_input(pressure) : SESAME_LOG_MIN);
}

EOS_INLINE float SESAME_pressure_from_entropy(float density, float entropy,
                                              const struct SESAME_params *m) {
  return SESAME_pressure_from_internal_energy(
      density, SESAME_internal_energy_from_entropy(density, entropy, m), m);
}

EOS_INLINE float SESAME_soundspeed_from_entropy(float density, float entropy,
                                                const struct SESAME_params *m) {
  return SESAME_soundspeed_from_internal_energy(
      density, SESAME_internal_energy_from_entropy(density, entropy, m), m);
}

EOS_INLINE float SESAME_entropy_from_pressure(float density, float pressure,
                                              const struct SESAME_params *m) {
  return SESAME_entropy_from_internal_energy(
      density, SESAME_internal_energy_from_pressure(density, pressure, m), m);
}

EOS_INLINE float SESAME_soundspeed_from_pressure(float density, float pressure,
                                                 const struct SESAME_params *m) {
  return SESAME_soundspeed_from_internal_energy(
      density, SESAME_internal_energy_from_pressure(density, pressure, m), m);
}

/* log P(rho, T) = log P(rho, u(rho, T)), with u(rho, T) the inverse of
 * T(rho, u) (non-decreasing in u) by bisection in log u.  Interpolating P
 * on the (rho, T) grid directly would be a second surface, off the first by
 * the interpolation error (and by more where u was made monotone), so that
 * P(rho, T(rho, u)) != P(rho, u); this way the table is one surface. */
EOS_INLINE float sesame_log_P_rho_T(const struct SESAME_params *m, float log_rho,
                                    float log_T) {
  const struct eos_root_problem p = sesame_problem(m, sesame_root_u_from_T, log_rho, log_T);
  const double log_u = eos_root_scan(&p, m->log_u_lo, m->log_u_hi, 1, 0);
  return sesame_log_P_rho_u(m, log_rho, (float)log_u);
}

/* P(rho, T); 0 for rho <= 0 or T <= 0. */
EOS_INLINE float SESAME_pressure_from_density_and_temperature(float density, float T,
                                                              const struct SESAME_params *m) {
  if (!(density > 0.f) || !(T > 0.f)) return eos_nan_or(density, T, 0.f);
  return sesame_exp(sesame_log_P_rho_T(m, sesame_log_input(density), sesame_log_input(T)));
}

/* The density node interval [i, i + 1] of the first sign change from the
 * top of log P(rho_i, T) - log_P, with log P read from the prepared table
 * and interpolated linearly in log T between the two T columns around T
 * (clamped to them): a cheap guess at the bracket of rho(P, T); -1 if none. */
EOS_INLINE int sesame_rho_T_bracket(const struct SESAME_params *m, float log_T, float log_P) {
  const int nT = m->num_T, nr = m->num_rho;
  const int j = sesame_clamp_index(sesame_find(log_T, m->log_T, nT), nT);
  const float f = eos_minf(eos_maxf(sesame_frac(log_T, m->log_T[j], m->log_T[j + 1]), 0.f), 1.f);
  const float *c = m->log_P + j;
  float prev = (1.f - f) * c[(nr - 1) * nT] + f * c[(nr - 1) * nT + 1] - log_P;
  int i;
  for (i = nr - 2; i >= 0; --i) {
    const float cur = (1.f - f) * c[i * nT] + f * c[i * nT + 1] - log_P;
    if ((cur < 0.f) != (prev < 0.f)) return i;
    prev = cur;
  }
  return -1;
}

/* rho(P, T): the highest density in the table range with P(rho, T) = P,
 * clamped to the table's density range if P is not reached, and the low end
 * of that range for P <= 0 or T <= 0 (no density gives such a pressure);
 * NaN for a NaN input.  The bracket is first guessed on the table's density nodes
 * (sesame_rho_T_bracket); if the exact P(rho, T) has a root there (a sign
 * change and a residual below 1e-5 in ln P after bisection: about 40
 * evaluations), that root, else the full scan from the top at 2 num_rho
 * points and bisection (up to 20x more; doc/benchmarks-speed.md). */
EOS_INLINE float SESAME_density_from_pressure_and_temperature(float P, float T,
                                                              const struct SESAME_params *m) {
  if (!(P > 0.f) || !(T > 0.f)) return eos_nan_or(P, T, sesame_exp_d(m->log_rho_lo));
  {
    const float log_T = sesame_log_input(T), log_P = sesame_log_input(P);
    const struct eos_root_problem p = sesame_problem(m, sesame_root_rho_from_PT, log_T, log_P);
    const int i = m->log_P ? sesame_rho_T_bracket(m, log_T, log_P) : -1;
    if (i >= 0) {
      const double x0 = m->log_rho[i], x1 = m->log_rho[i + 1];
      const double F1 = eos_root_F(&p, x1);
      if (F1 == 0.) return sesame_exp_d(x1);
      {
        const double F0 = eos_root_F(&p, x0);
        if (F0 == 0.) return sesame_exp_d(x0);
        if ((F0 < 0.) != (F1 < 0.)) {
          /* A sign change across a jump of P (not a root) goes to the scan. */
          const double x = eos_root_bisect(&p, x0, x1, F0);
          if (fabs(eos_root_F(&p, x)) < 1e-5) return sesame_exp_d(x);
        }
      }
    }
    return sesame_exp_d(eos_root_scan(&p, m->log_rho_lo, m->log_rho_hi, 2 * m->num_rho, 1));
  }
}

/* rho(P, u): SWIFT's semantics -- the root of P(rho, u) = P closest (in
 * log rho) to rho_ref within a factor 10 either side; rho_sph if there is
 * none, or if u <= 0, P <= 0 or rho_ref <= 0; NaN if any input is NaN. */
EOS_INLINE float SESAME_density_from_pressure_and_internal_energy(
    float P, float u, float rho_ref, float rho_sph, const struct SESAME_params *m) {
  if (!(u > 0.f) || !(P > 0.f) || !(rho_ref > 0.f) || rho_sph != rho_sph)
    return eos_nan_or(P, u, eos_nan_or(rho_ref, rho_sph, rho_sph));
  {
    const struct eos_root_problem p =
        sesame_problem(m, sesame_root_rho_from_Pu, sesame_log_input(u), sesame_log_input(P));
    double x;
    const int found =
        eos_root_nearest(&p, sesame_log_input(rho_ref), 2.302585092994046 /* ln 10 */,
                         (m->log_rho_hi - m->log_rho_lo) / (2 * m->num_rho), &x);
    return found == 2 ? rho_ref : found ? sesame_exp_d(x) : rho_sph;
  }
}

/* Out-of-table flags (eos_table_flag): rho outside the density axis, u
 * below or above the u range of either row of the cell (where the kernels
 * extrapolate; rows often start at SWIFT's u_tiny floor); 0 for NaN. */
EOS_INLINE int SESAME_out_of_table_from_internal_energy(float density, float u,
                                                        const struct SESAME_params *m) {
  if (isunordered(density, u)) return 0;
  {
    const float lr = density > 0.f ? sesame_log_input(density) : -HUGE_VALF;
    const int flags = (lr < m->log_rho[0] ? eos_table_density_low : 0) |
                      (lr > m->log_rho[m->num_rho - 1] ? eos_table_density_high : 0);
    if (!(u > 0.f)) return flags | eos_table_energy_low;
    {
      struct sesame_cell c;
      sesame_locate(m, eos_maxf(lr, -FLT_MAX), sesame_log_input(u), &c);
      return flags | (c.o1 < 0 || c.o2 < 0 ? eos_table_energy_low : 0) |
             (c.o1 > 0 || c.o2 > 0 ? eos_table_energy_high : 0);
    }
  }
}

/* ------------------------------------------------------------------------ */
/* u(rho, T) and the derivatives of the interpolant (exact path, or the     */
/* resampled grid where P, c_s and T come from it).  Finite for every       */
/* input, as above; where an input is out of the domain (rho <= 0, u <= 0,  */
/* T <= 0, NaN) they return what the P or T kernel returns there times 0,   */
/* so they share its NaN policy.                                            */

/* u(rho, T): the u at which P(rho, T) evaluates P (the inverse of T(rho, u),
 * non-decreasing in u, by bisection in log u; clamped to the search range).
 * The lowest u of the range for T <= 0. */
EOS_INLINE float SESAME_internal_energy_from_density_and_temperature(
    float density, float T, const struct SESAME_params *m) {
  if (!(density > 0.f) || !(T > 0.f))
    return 0.f * SESAME_pressure_from_density_and_temperature(density, T, m) +
           sesame_exp_d(m->log_u_lo);
  {
    const struct eos_root_problem p =
        sesame_problem(m, sesame_root_u_from_T, sesame_log_input(density), sesame_log_input(T));
    return sesame_exp_d(eos_root_scan(&p, m->log_u_lo, m->log_u_hi, 1, 0));
  }
}

/* d log P / d(fraction) on cell c, for the density weight (which = 0) or
 * the fraction in the first (1) or second (2) row: log P is affine in each
 * fraction, and SWIFT's rules on the cell test only their signs, so the
 * difference of log P at two values on the fraction's side of 0 is the
 * slope.  0 where SWIFT's rules give P = 0. */
EOS_INLINE double sesame_log_P_slope(const struct SESAME_params *m, const struct sesame_cell *c,
                                     int which) {
  struct sesame_cell e = *c;
  float *f = which == 0 ? &e.w : (which == 1 ? &e.f1 : &e.f2);
  const float v0 = *f < 0.f ? -2.f : 0.f;
  float lo, hi;
  *f = v0;
  lo = sesame_log_P_cell(m, &e, 1);
  *f = v0 + 1.f;
  hi = sesame_log_P_cell(m, &e, 1);
  if (!(lo > -FLT_MAX) || !(hi > -FLT_MAX)) return 0.;
  return (double)hi - (double)lo;
}

/* d(fraction)/d(x) of sesame_frac(x, a, b): 1 / (b - a), 0 for a == b. */
EOS_INLINE double sesame_frac_slope(float a, float b) { return b != a ? 1. / ((double)b - a) : 0.; }

/* The resampled cell's width in x (rho or u) at x: 2^rs_shift float steps
 * of x's own octave (nodes are uniform in the float bits). */
EOS_INLINE double sesame_rs_width(const struct SESAME_params *m, float x) {
  int e;
  (void)frexpf(x, &e);
  return ldexp(1., e - 24 + m->rs_shift);
}

/* dP/drho|_u (which = 0) or dP/du|_rho (which = 1) of the interpolant P
 * comes from: the resampled grid where it holds (rho, u) and P is
 * interpolated there (not SESAME_RS_EXACT_P), else SWIFT's
 * log P = L(ln rho, ln u), whose slopes give P/rho dL/dx, P/u dL/dy. */
EOS_INLINE float sesame_dP(const struct SESAME_params *m, float density, float u, int which) {
  int k;
  float tr, tu;
  double d;
  if (sesame_rs_cell(m, density, u, &k, &tr, &tu) && !(m->rs_exact[k] & SESAME_RS_EXACT_P)) {
    if (which)
      d = ((double)sesame_rs_value(m, m->rs_P, k, tr, 1.f) -
           sesame_rs_value(m, m->rs_P, k, tr, 0.f)) / sesame_rs_width(m, u);
    else
      d = ((double)sesame_rs_value(m, m->rs_P, k, 1.f, tu) -
           sesame_rs_value(m, m->rs_P, k, 0.f, tu)) / sesame_rs_width(m, density);
  } else {
    if (!(u > 0.f) || !(density > 0.f))
      return 0.f * SESAME_pressure_from_internal_energy(density, u, m);
    {
      const float rho = eos_minf(density, FLT_MAX), uu = eos_minf(u, FLT_MAX);
      struct sesame_cell c;
      float P;
      sesame_locate(m, sesame_log_input(rho), sesame_log_input(uu), &c);
      P = sesame_exp(sesame_log_P_cell(m, &c, 1));
      if (!(P > 0.f)) return 0.f;
      if (which) {
        const float *r1 = m->log_u + c.i_rho * m->num_T, *r2 = r1 + m->num_T;
        d = (double)P / uu *
            (sesame_log_P_slope(m, &c, 1) * sesame_frac_slope(r1[c.j1], r1[c.j1 + 1]) +
             sesame_log_P_slope(m, &c, 2) * sesame_frac_slope(r2[c.j2], r2[c.j2 + 1]));
      } else {
        d = (double)P / rho * sesame_log_P_slope(m, &c, 0) *
            sesame_frac_slope(m->log_rho[c.i_rho], m->log_rho[c.i_rho + 1]);
      }
    }
  }
  return eos_finite_float(d);
}

/* dP/drho|_u of the interpolant. */
EOS_INLINE float SESAME_dP_drho_from_internal_energy(float density, float u,
                                                     const struct SESAME_params *m) {
  return sesame_dP(m, density, u, 0);
}

/* dP/du|_rho of the interpolant. */
EOS_INLINE float SESAME_dP_du_from_internal_energy(float density, float u,
                                                   const struct SESAME_params *m) {
  return sesame_dP(m, density, u, 1);
}

/* Gamma = (1/rho) dP/du|_rho. */
EOS_INLINE float SESAME_gruneisen_parameter_from_internal_energy(float density, float u,
                                                                 const struct SESAME_params *m) {
  const double r = density > 0.f ? (double)eos_minf(density, FLT_MAX) : (double)FLT_MIN;
  return eos_finite_float((double)sesame_dP(m, density, u, 1) / r);
}

/* K_s = rho c_s^2 with the table's sound speed (SWIFT's interpolation of
 * the c column, not a derivative of P: doc/table_families.md). */
EOS_INLINE float SESAME_bulk_modulus_from_internal_energy(float density, float u,
                                                          const struct SESAME_params *m) {
  const double c = SESAME_soundspeed_from_internal_energy(density, u, m);
  const double r = density > 0.f ? (double)eos_minf(density, FLT_MAX) : 0.;
  return eos_finite_float(r * c * c);
}

/* c_v = du/dT|_rho of the T(rho, u) interpolant (resampled grid where it
 * holds (rho, u), else u / (T dlnT/dlnu) of log T on the cell; beyond a
 * row's u range dlnT/dlnu = 1); FLT_MAX where T does not rise with u, 0
 * where T is 0 (u <= 0, rho <= 0). */
EOS_INLINE float SESAME_specific_heat_from_internal_energy(float density, float u,
                                                           const struct SESAME_params *m) {
  int k;
  float tr, tu;
  double dTdu;
  if (sesame_rs_cell(m, density, u, &k, &tr, &tu)) {
    dTdu = ((double)sesame_rs_value(m, m->rs_T, k, tr, 1.f) -
            sesame_rs_value(m, m->rs_T, k, tr, 0.f)) / sesame_rs_width(m, u);
  } else {
    if (!(u > 0.f) || !(density > 0.f))
      return 0.f * SESAME_temperature_from_internal_energy(density, u, m);
    {
      const float uu = eos_minf(u, FLT_MAX);
      const float log_rho = sesame_log_input(density), log_u = sesame_log_input(uu);
      const double T = sesame_exp(sesame_log_T_rho_u(m, log_rho, log_u));
      const float *lT = m->log_T;
      const float *r1, *r2;
      struct sesame_cell c;
      double s1, s2;
      sesame_locate(m, log_rho, log_u, &c);
      r1 = m->log_u + c.i_rho * m->num_T;
      r2 = r1 + m->num_T;
      /* d log T / d log u along each row (1 beyond the row's u range). */
      s1 = c.o1 ? 1.
                : (double)(lT[c.j1 + 1] - lT[c.j1]) * sesame_frac_slope(r1[c.j1], r1[c.j1 + 1]);
      s2 = c.o2 ? 1.
                : (double)(lT[c.j2 + 1] - lT[c.j2]) * sesame_frac_slope(r2[c.j2], r2[c.j2 + 1]);
      dTdu = T / uu * ((1. - c.w) * s1 + c.w * s2);
    }
  }
  if (!(dTdu > 0.)) return FLT_MAX;
  return (float)eos_min(1. / dTdu, (double)FLT_MAX);
}

#endif /* EOSKIT_PLANETARY_SESAME_H */
