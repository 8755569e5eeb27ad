/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the scan-and-bisect root finder of the table families (hm80.h,
 * sesame.h).  A family describes its problem by a residual
 *   F(kind, a, x, target, m) = g_kind(a, x) - target
 * (kind: which function g of the family, a: the fixed input, x: the unknown,
 * a natural log; m: the family's parameters) and these functions find a
 * root of F in x.  They are always inlined, so that F, a constant at every
 * call, is inlined too.  C99 and C++17; no allocation, no I/O. */
#ifndef EOSKIT_PLANETARY_SCAN_BISECT_H
#define EOSKIT_PLANETARY_SCAN_BISECT_H

#include <math.h>

#include "../../inline.h"

/* Bound on bisection steps of every inverse function. */
#define EOS_SCAN_BISECT_MAX 64

typedef double (*eos_residual_fn)(int kind, float a, double x, float target, const void *m);

/* One root problem: F(kind, a, x, target, m) = 0 in x. */
struct eos_root_problem {
  eos_residual_fn F;
  int kind;
  float a, target;
  const void *m;
};

EOS_INLINE struct eos_root_problem eos_root_problem_make(eos_residual_fn F, int kind, float a,
                                                        float target, const void *m) {
  struct eos_root_problem p;
  p.F = F;
  p.kind = kind;
  p.a = a;
  p.target = target;
  p.m = m;
  return p;
}

EOS_INLINE double eos_root_F(const struct eos_root_problem *p, double x) {
  return p->F(p->kind, p->a, x, p->target, p->m);
}

/* Bisection of F on [lo, hi] where F(lo) = F_lo and F(hi) differ in sign:
 * at most EOS_SCAN_BISECT_MAX steps, to hi - lo <= 1e-9 (1 + |lo|). */
EOS_INLINE double eos_root_bisect(const struct eos_root_problem *p, double lo, double hi,
                                  double F_lo) {
  int it;
  for (it = 0; it < EOS_SCAN_BISECT_MAX && hi - lo > 1e-9 * (1. + fabs(lo)); ++it) {
    const double mid = 0.5 * (lo + hi);
    const double F_mid = eos_root_F(p, mid);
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

/* Root of F on [lo, hi]: scans n intervals (from the low end, or from the
 * high end if from_top) for the first sign change and bisects it.  With no
 * sign change, returns the end where |F| is smaller (a clamp). */
EOS_INLINE double eos_root_scan(const struct eos_root_problem *p, double lo, double hi, int n,
                                int from_top) {
  const double h = (hi - lo) / n;
  double x0 = from_top ? hi : lo;
  double F0 = eos_root_F(p, x0);
  const double F_first = F0;
  int k;
  if (F0 == 0.) return x0;
  for (k = 1; k <= n; ++k) {
    const double x1 = from_top ? hi - k * h : lo + k * h;
    const double F1 = eos_root_F(p, x1);
    if (F1 == 0.) return x1;
    if ((F1 < 0.) != (F0 < 0.))
      return from_top ? eos_root_bisect(p, x1, x0, F1) : eos_root_bisect(p, x0, x1, F0);
    x0 = x1;
    F0 = F1;
  }
  return (fabs(F_first) <= fabs(F0)) ? (from_top ? hi : lo) : (from_top ? lo : hi);
}

/* Root of a non-decreasing F on [lo, hi] by bisection; lo if F(lo) >= 0,
 * hi if F(hi) <= 0 (a clamp). */
EOS_INLINE double eos_root_monotone(const struct eos_root_problem *p, double lo, double hi) {
  const double F_lo = eos_root_F(p, lo);
  if (F_lo >= 0.) return lo;
  if (eos_root_F(p, hi) <= 0.) return hi;
  return eos_root_bisect(p, lo, hi, F_lo);
}

/* The root of F nearest to x_ref within +-range: steps of h outward on both
 * sides at once (the last one to exactly +-range), the first sign change
 * (upward side first) bisected.  Returns 2 if F(x_ref) = 0 (*root = x_ref),
 * 1 and *root if a root was found, 0 if none. */
EOS_INLINE int eos_root_nearest(const struct eos_root_problem *p, double x_ref, double range,
                                double h, double *root) {
  const int steps = (int)ceil(range / h);
  const double F_ref = eos_root_F(p, x_ref);
  double up_x0 = x_ref, up_F0 = F_ref, dn_x0 = x_ref, dn_F0 = F_ref;
  int k;
  if (F_ref == 0.) {
    *root = x_ref;
    return 2;
  }
  for (k = 1; k <= steps; ++k) {
    const double d = (k < steps) ? k * h : range;
    const double xu = x_ref + d, xd = x_ref - d;
    const double Fu = eos_root_F(p, xu);
    const double Fd = eos_root_F(p, xd);
    if ((Fu < 0.) != (up_F0 < 0.) || Fu == 0.) {
      *root = Fu == 0. ? xu : eos_root_bisect(p, up_x0, xu, up_F0);
      return 1;
    }
    if ((Fd < 0.) != (dn_F0 < 0.) || Fd == 0.) {
      *root = Fd == 0. ? xd : eos_root_bisect(p, xd, dn_x0, Fd);
      return 1;
    }
    up_x0 = xu;
    up_F0 = Fu;
    dn_x0 = xd;
    dn_F0 = Fd;
  }
  return 0;
}

#endif /* EOSKIT_PLANETARY_SCAN_BISECT_H */
