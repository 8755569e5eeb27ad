/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: how the hot-path kernels are declared.  `static inline` is C99;
 * always_inline asks GCC/Clang to inline even at -O1, as SWIFT does. */
#ifndef EOSKIT_INLINE_H
#define EOSKIT_INLINE_H

#include <math.h>
#include <string.h>

#if defined(__GNUC__) || defined(__clang__)
#define EOS_INLINE __attribute__((always_inline)) static inline
#else
#define EOS_INLINE static inline
#endif

/* min / max against a bound that is never NaN, as fminf / fmaxf (a NaN x
 * gives the bound) but one minss / maxss: without -ffast-math GCC calls
 * libm's fminf, which costs more than the rest of a table lookup. */
#if defined(__SSE2__)
/* GCC at -O2 turns the ternaries below into branches, which mispredict
 * on mixed inputs (and a mispredict also discards the overlapped work of
 * the next calls); minss / maxss have exactly these semantics. */
#include <emmintrin.h>
EOS_INLINE float eos_minf(float x, float bound) {
  return _mm_cvtss_f32(_mm_min_ss(_mm_set_ss(x), _mm_set_ss(bound)));
}
EOS_INLINE float eos_maxf(float x, float bound) {
  return _mm_cvtss_f32(_mm_max_ss(_mm_set_ss(x), _mm_set_ss(bound)));
}
EOS_INLINE double eos_min(double x, double bound) {
  return _mm_cvtsd_f64(_mm_min_sd(_mm_set_sd(x), _mm_set_sd(bound)));
}
EOS_INLINE double eos_max(double x, double bound) {
  return _mm_cvtsd_f64(_mm_max_sd(_mm_set_sd(x), _mm_set_sd(bound)));
}
#else
EOS_INLINE float eos_minf(float x, float bound) { return x < bound ? x : bound; }
EOS_INLINE float eos_maxf(float x, float bound) { return x > bound ? x : bound; }
EOS_INLINE double eos_min(double x, double bound) { return x < bound ? x : bound; }
EOS_INLINE double eos_max(double x, double bound) { return x > bound ? x : bound; }
#endif

/* NaN inputs: every kernel returns NaN for a NaN input (doc/stress.md,
 * "NaN inputs").  eos_nan_or(a, b, v) is v, or NaN if a or b is NaN: the
 * value of a guard branch that NaN takes anyway (!(x > 0) holds for NaN),
 * so that valid inputs pay nothing.  eos_nan_pass(x, v) is v, or x if x is
 * NaN: for an input a formula does not use. */
EOS_INLINE float eos_nan_or(float a, float b, float v) { return isunordered(a, b) ? a + b : v; }
EOS_INLINE float eos_nan_pass(float x, float v) { return x == x ? v : x; }

/* d as a float clamped to [-FLT_MAX, FLT_MAX], NaN kept: a derivative
 * that overflows float stays finite. */
EOS_INLINE float eos_finite_float(double d) {
  return d == d ? (float)eos_max(eos_min(d, 3.40282346638528859812e+38),
                                 -3.40282346638528859812e+38)
                : (float)d;
}

/* floor of a float known to lie well inside the int range, as an int:
 * (int)floor(x) without a libm call where SSE4.1 is not enabled. */
EOS_INLINE int eos_ifloorf(float x) {
#if defined(__SSE4_1__)
  return (int)floorf(x); /* roundss: two instructions on the chain */
#else
  const int i = (int)x;
  return i - (x < (float)i);
#endif
}

/* A loop the compiler should vectorise (its body branch-free and inlined):
 * `omp simd` where OpenMP is on (GCC then vectorises at -O2 too), GCC's
 * ivdep otherwise. */
#if defined(_OPENMP)
#define EOS_SIMD_LOOP _Pragma("omp simd")
#elif defined(__GNUC__) && !defined(__clang__)
#define EOS_SIMD_LOOP _Pragma("GCC ivdep")
#elif defined(__clang__)
#define EOS_SIMD_LOOP _Pragma("clang loop vectorize(enable)")
#else
#define EOS_SIMD_LOOP
#endif

/* c ? a : b as a bit mask (c is 0 or 1): both values are computed, so the
 * compiler cannot move their work into a branch (where GCC does not
 * vectorise a division or a conversion that might trap). */
EOS_INLINE float eos_selectf(int c, float a, float b) {
  unsigned int ia, ib, m = 0u - (unsigned int)c;
  float r;
  memcpy(&ia, &a, sizeof ia);
  memcpy(&ib, &b, sizeof ib);
  ia = (ia & m) | (ib & ~m);
  memcpy(&r, &ia, sizeof r);
  return r;
}

/* exp(x) rounded to float, evaluated in double without a branch or a libm
 * call, so that a loop of it vectorises and every compiler gives the same
 * bits: x = k ln2 + r with k = round(x / ln2) (by adding 1.5 * 2^52) and
 * ln2 split in two (Cody-Waite: k ln2_hi is exact for |k| < 2^20), exp(r)
 * by its Taylor series to r^10 (|r| <= 0.347: truncation < 2.3e-13
 * relative), times 2^k written into the exponent bits.  The error is
 * 0.5 ulp of float plus 2.3e-13 relative; x is clamped to [-104, 89], the
 * range where exp rounds to a float other than 0 and +inf; NaN stays NaN. */
EOS_INLINE float eos_expf(float x) {
  const double shifter = 6755399441055744.0; /* 1.5 * 2^52 */
  double xd, t, k, r, q, scale;
  long long bits;
  /* Selected by masks: as branches, GCC folds exp of each bound and
   * branches to it, which stops the loops of this from vectorising. */
  x = eos_selectf(x > 89.f, 89.f, x);
  x = eos_selectf(x < -104.f, -104.f, x);
  xd = (double)x;
  t = xd * 1.4426950408889634 + shifter;
  k = t - shifter;
  r = (xd - k * 6.93147180369123816490e-01) - k * 1.90821492927058770002e-10;
  q = 2.755731922398589e-07;         /* 1/10! */
  q = q * r + 2.7557319223985893e-06; /* 1/9! */
  q = q * r + 2.48015873015873e-05;   /* 1/8! */
  q = q * r + 1.984126984126984e-04;  /* 1/7! */
  q = q * r + 1.388888888888889e-03;  /* 1/6! */
  q = q * r + 8.333333333333333e-03;  /* 1/5! */
  q = q * r + 4.1666666666666664e-02; /* 1/4! */
  q = q * r + 0.16666666666666666;    /* 1/3! */
  q = q * r + 0.5;
  q = q * r + 1.;
  q = q * r + 1.;
  memcpy(&bits, &t, sizeof bits);
  bits = (bits - 0x4338000000000000LL + 1023) << 52; /* 2^k, k in [-150, 128] */
  memcpy(&scale, &bits, sizeof scale);
  return (float)(q * scale);
}

#endif /* EOSKIT_INLINE_H */
