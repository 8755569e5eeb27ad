/* eoskit's tests, fake SWIFT tree: SWIFT's adiabatic_index.h names (the
 * constants and powers eoskit's kernels use), for the configured gamma. */
#ifndef SWIFT_ADIABATIC_INDEX_H
#define SWIFT_ADIABATIC_INDEX_H
#include <math.h>
#include "config.h"
#if defined(HYDRO_GAMMA_5_3)
#define hydro_gamma 1.66666666666666667f
#define hydro_gamma_minus_one 0.66666666666666667f
#define hydro_one_over_gamma_minus_one 1.5f
#elif defined(HYDRO_GAMMA_7_5)
#define hydro_gamma 1.4f
#define hydro_gamma_minus_one 0.4f
#define hydro_one_over_gamma_minus_one 2.5f
#elif defined(HYDRO_GAMMA_4_3)
#define hydro_gamma 1.33333333333333333f
#define hydro_gamma_minus_one 0.33333333333333333f
#define hydro_one_over_gamma_minus_one 3.f
#elif defined(HYDRO_GAMMA_2_1)
#define hydro_gamma 2.f
#define hydro_gamma_minus_one 1.f
#define hydro_one_over_gamma_minus_one 1.f
#endif
static inline float pow_gamma_minus_one(float x) { return powf(x, hydro_gamma_minus_one); }
static inline float pow_gamma(float x) { return powf(x, hydro_gamma); }
static inline float pow_minus_gamma(float x) { return powf(x, -hydro_gamma); }
static inline float pow_minus_gamma_minus_one(float x) {
  return powf(x, -hydro_gamma_minus_one);
}
#endif
