/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit accuracy benchmark: evaluation counts of the inverse functions.
 *
 * This translation unit includes eoskit's own kernel headers with the double
 * exp() and log() of <math.h> replaced by counting wrappers, so the counts
 * come from the unmodified kernel code, not from a copy of it:
 *  - Tillotson rho(P, T): every evaluation of the isotherm calls
 *    til_u_cold_d -> til_log_rho -> log() once; the function itself calls
 *    log() twice (the search range): evaluations = log calls - 2.
 *  - Tillotson rho(P, u): every evaluation calls exp() three times (exp(x)
 *    and the two exponentials of til_P_d); the result adds at most one:
 *    evaluations = floor(exp calls / 3).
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
long n_exp = 0, n_log = 0;
inline double counted_exp(double x) {
  ++n_exp;
  return std::exp(x);
}
inline double counted_log(double x) {
  ++n_log;
  return std::log(x);
}
}  // namespace

#define exp counted_exp
#define log counted_log
#include "equation_of_state/planetary/tillotson.h"
#include "equation_of_state/planetary/sesame.h"
#undef exp
#undef log

namespace bench {

Counted count_til_rho_PT(const Til_params *m, double P, double T) {
  n_exp = n_log = 0;
  const double r = til_density_from_pressure_and_temperature_d(m, P, T);
  return {r, n_log - 2};
}

Counted count_til_rho_Pu(const Til_params *m, double P, double u, double rho_ref) {
  n_exp = n_log = 0;
  const double r = til_density_from_pressure_and_internal_energy_d(m, P, u, rho_ref, -1.);
  return {r, n_exp / 3};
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
