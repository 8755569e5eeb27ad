/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the adiabatic index gamma and its powers, chosen at configure time
 * (--with-adiabatic-index).  Each power has an exact, fast form for each
 * allowed gamma: cube and square roots for 5/3, 4/3 and 2.  Where no closed
 * form exists (the fifth and seventh roots of 7/5, x^(3/5) for 5/3) the power
 * is taken in double and rounded once: powf with a rounded float exponent
 * would be off by up to |ln x| * 1.5e-8 (1e-6 at x = 1e30). */
#ifndef EOSKIT_ADIABATIC_INDEX_H
#define EOSKIT_ADIABATIC_INDEX_H

#include <math.h>

#include "eoskit_config.h"
#include "inline.h"

/* A host with SWIFT's own adiabatic_index.h (hydro_gamma, hydro_gamma_minus_one,
 * hydro_one_over_gamma_minus_one, pow_gamma(), pow_gamma_minus_one(),
 * pow_minus_gamma(), pow_minus_gamma_minus_one(): the names the kernels use,
 * with the same meaning) defines EOSKIT_HOST_ADIABATIC_INDEX and includes it
 * first; eoskit's definitions would clash with SWIFT's (the SWIFT adapter). */
#if !defined(EOSKIT_HOST_ADIABATIC_INDEX)

#if defined(HYDRO_GAMMA_5_3)
#define hydro_gamma 1.66666666666666667f
#define hydro_gamma_minus_one 0.66666666666666667f
#define hydro_one_over_gamma_minus_one 1.5f
#define hydro_one_over_gamma 0.6f
#define hydro_gamma_d (5. / 3.)
#elif defined(HYDRO_GAMMA_7_5)
#define hydro_gamma 1.4f
#define hydro_gamma_minus_one 0.4f
#define hydro_one_over_gamma_minus_one 2.5f
#define hydro_one_over_gamma 0.714285714285714286f
#define hydro_gamma_d (7. / 5.)
#elif defined(HYDRO_GAMMA_4_3)
#define hydro_gamma 1.33333333333333333f
#define hydro_gamma_minus_one 0.33333333333333333f
#define hydro_one_over_gamma_minus_one 3.f
#define hydro_one_over_gamma 0.75f
#define hydro_gamma_d (4. / 3.)
#elif defined(HYDRO_GAMMA_2_1)
#define hydro_gamma 2.f
#define hydro_gamma_minus_one 1.f
#define hydro_one_over_gamma_minus_one 1.f
#define hydro_one_over_gamma 0.5f
#define hydro_gamma_d 2.
#else
#error "Invalid choice of adiabatic index: configure with --with-adiabatic-index=5/3|7/5|4/3|2"
#endif

/* x^(gamma - 1). */
EOS_INLINE float pow_gamma_minus_one(float x) {
#if defined(HYDRO_GAMMA_5_3)
  const float c = cbrtf(x); /* x^(2/3) */
  return c * c;
#elif defined(HYDRO_GAMMA_7_5)
  return (float)pow((double)x, 0.4); /* x^(2/5) */
#elif defined(HYDRO_GAMMA_4_3)
  return cbrtf(x); /* x^(1/3) */
#else
  return x; /* x^1 */
#endif
}

/* x^gamma = x * x^(gamma - 1). */
EOS_INLINE float pow_gamma(float x) { return x * pow_gamma_minus_one(x); }

/* x^(1 - gamma). */
EOS_INLINE float pow_minus_gamma_minus_one(float x) {
  return 1.f / pow_gamma_minus_one(x);
}

/* x^(-gamma). */
EOS_INLINE float pow_minus_gamma(float x) { return 1.f / pow_gamma(x); }

/* x^(1 / gamma). */
EOS_INLINE float pow_one_over_gamma(float x) {
#if defined(HYDRO_GAMMA_5_3)
  return (float)pow((double)x, 0.6); /* x^(3/5) */
#elif defined(HYDRO_GAMMA_7_5)
  return (float)pow((double)x, 5. / 7.); /* x^(5/7) */
#elif defined(HYDRO_GAMMA_4_3)
  const float r = sqrtf(x); /* x^(3/4) = x^(1/2) x^(1/4), no overflow */
  return r * sqrtf(r);
#else
  return sqrtf(x); /* x^(1/2) */
#endif
}

/* x^(1 / (gamma - 1)). */
EOS_INLINE float pow_one_over_gamma_minus_one(float x) {
#if defined(HYDRO_GAMMA_5_3)
  return x * sqrtf(x); /* x^(3/2) */
#elif defined(HYDRO_GAMMA_7_5)
  const float x2 = x * x; /* x^(5/2) = x^2 sqrt(x) */
  return x2 * sqrtf(x);
#elif defined(HYDRO_GAMMA_4_3)
  return x * x * x; /* x^3 */
#else
  return x; /* x^1 */
#endif
}

#endif /* !EOSKIT_HOST_ADIABATIC_INDEX */

#endif /* EOSKIT_ADIABATIC_INDEX_H */
