/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit accuracy benchmark: evaluation counts of the inverse functions.
 *
 * This translation unit includes eoskit's own kernel headers with the double
 * exp() and log() of <math.h> replaced by counting wrappers, so the counts
 * come from the unmodified kernel code, not from a copy of it:
 *  - Tillotson rho(P, T) and rho(P, u): the kernel's own evaluation hook
 *    TIL_COUNT_EVAL() (one per residual, in til_residual and
 *    til_residual_dx), defined here to count.
 *  - SESAME: every evaluation of the residual (sesame_F) calls exp() once,
 *    the nested u(rho, T) solve of P(rho, T) included; the result adds one
 *    (sesame_exp_d): evaluations = exp calls - 1 (or exp calls when the
 *    function returns rho_sph without a result).
 * The timings of the benchmark use the normal, uncounted kernels. */
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

#include "eos.h"
#include "eoskit_config.h"
#include "eval_counts.hpp"

namespace {
long n_exp = 0, n_log = 0, n_til = 0;
inline double counted_exp(double x) {
  ++n_exp;
  return std::exp(x);
}
inline double counted_log(double x) {
  ++n_log;
  return std::log(x);
}
}  // namespace

#define TIL_COUNT_EVAL() (++n_til)
#define exp counted_exp
#define log counted_log
#include "equation_of_state/planetary/tillotson.h"
#include "equation_of_state/planetary/sesame.h"
#undef exp
#undef log

namespace bench {

Counted count_til_rho_PT(const Til_params *m, double P, double T) {
  n_til = 0;
  const double r = til_density_from_pressure_and_temperature_d(m, P, T);
  return {r, n_til};
}

Counted count_til_rho_Pu(const Til_params *m, double P, double u, double rho_ref) {
  n_til = 0;
  const double r = til_density_from_pressure_and_internal_energy_d(m, P, u, rho_ref, -1.);
  return {r, n_til};
}

Counted count_sesame_rho_PT(const SESAME_params *m, float P, float T) {
  n_exp = n_log = 0;
  const float r = SESAME_density_from_pressure_and_temperature(P, T, m);
  return {r, n_exp > 0 ? n_exp - 1 : 0};
}

Counted count_sesame_rho_Pu(const SESAME_params *m, float P, float u, float rho_ref) {
  n_exp = n_log = 0;
  const float r = SESAME_density_from_pressure_and_internal_energy(P, u, rho_ref, -1.f, m);
  return {r, r == -1.f ? n_exp : n_exp - 1};
}

}  // namespace bench
