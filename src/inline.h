/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: how the hot-path kernels are declared.  `static inline` is C99;
 * always_inline asks GCC/Clang to inline even at -O1, as SWIFT does. */
#ifndef EOSKIT_INLINE_H
#define EOSKIT_INLINE_H

#include <math.h>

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
  const int i = (int)x;
  return i - (x < (float)i);
}

#endif /* EOSKIT_INLINE_H */
