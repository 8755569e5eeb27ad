/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit accuracy benchmark: evaluation counts of the inverse functions
 * (eval_counts.cpp explains how they are counted). */
#ifndef EOSKIT_BENCH_EVAL_COUNTS_HPP
#define EOSKIT_BENCH_EVAL_COUNTS_HPP

struct Til_params;
struct SESAME_params;

namespace bench {

struct Counted {
  double result;
  long evaluations; /* of the forward function inside the inverse */
};

/* til_density_from_pressure_and_temperature_d. */
Counted count_til_rho_PT(const Til_params *m, double P, double T);
/* til_density_from_pressure_and_internal_energy_d (rho_sph = -1). */
Counted count_til_rho_Pu(const Til_params *m, double P, double u, double rho_ref);
/* SESAME_density_from_pressure_and_temperature. */
Counted count_sesame_rho_PT(const SESAME_params *m, float P, float T);
/* SESAME_density_from_pressure_and_internal_energy (rho_sph = -1). */
Counted count_sesame_rho_Pu(const SESAME_params *m, float P, float u, float rho_ref);

}  // namespace bench

#endif /* EOSKIT_BENCH_EVAL_COUNTS_HPP */
