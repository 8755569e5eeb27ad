/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the ideal-gas equation of state (--with-equation-of-state=ideal-gas).
 *
 * SWIFT's functions, names and argument order, in internal units.  "Entropy"
 * is SWIFT's entropic function A = P / rho^gamma; the physical specific
 * entropy is gas_specific_entropy_from_internal_energy(). */
#ifndef EOSKIT_IDEAL_GAS_EQUATION_OF_STATE_H
#define EOSKIT_IDEAL_GAS_EQUATION_OF_STATE_H

#include "../../eos.h"
#include "ideal_gas_kernels.h"

#ifdef __cplusplus
extern "C" {
#endif

struct eos_parameters {
  struct ideal_gas_thermal_params idg;
};

/* The parameters eos_init() fills (defined in the library). */
extern struct eos_parameters eos;

#ifdef __cplusplus
}
#endif

/* u = A rho^(gamma-1) / (gamma-1). */
EOS_INLINE float gas_internal_energy_from_entropy(float density, float entropy) {
  return ideal_gas_internal_energy_from_entropy(density, entropy);
}

/* P = A rho^gamma. */
EOS_INLINE float gas_pressure_from_entropy(float density, float entropy) {
  return ideal_gas_pressure_from_entropy(density, entropy);
}

/* A = P rho^(-gamma). */
EOS_INLINE float gas_entropy_from_pressure(float density, float pressure) {
  return ideal_gas_entropy_from_pressure(density, pressure);
}

/* c_s = sqrt(gamma A rho^(gamma-1)). */
EOS_INLINE float gas_soundspeed_from_entropy(float density, float entropy) {
  return ideal_gas_soundspeed_from_entropy(density, entropy);
}

/* A = (gamma-1) u rho^(1-gamma). */
EOS_INLINE float gas_entropy_from_internal_energy(float density, float u) {
  return ideal_gas_entropy_from_internal_energy(density, u);
}

/* P = (gamma-1) u rho. */
EOS_INLINE float gas_pressure_from_internal_energy(float density, float u) {
  return ideal_gas_pressure_from_internal_energy(density, u);
}

/* u = P / ((gamma-1) rho). */
EOS_INLINE float gas_internal_energy_from_pressure(float density, float pressure) {
  return ideal_gas_internal_energy_from_pressure(density, pressure);
}

/* c_s = sqrt(gamma (gamma-1) u). */
EOS_INLINE float gas_soundspeed_from_internal_energy(float density, float u) {
  return ideal_gas_soundspeed_from_internal_energy(density, u);
}

/* c_s = sqrt(gamma P / rho). */
EOS_INLINE float gas_soundspeed_from_pressure(float density, float pressure) {
  return ideal_gas_soundspeed_from_pressure(density, pressure);
}

/* T = (gamma-1) mu m_p u / k_B. */
EOS_INLINE float gas_temperature_from_internal_energy(float density, float u) {
  return ideal_gas_temperature_from_internal_energy(density, u, &eos.idg);
}

/* P = rho k_B T / (mu m_p). */
EOS_INLINE float gas_pressure_from_density_and_temperature(float density,
                                                           float temperature) {
  return ideal_gas_pressure_from_density_and_temperature(density, temperature, &eos.idg);
}

/* rho = P mu m_p / (k_B T). */
EOS_INLINE float gas_density_from_pressure_and_temperature(float pressure,
                                                           float temperature) {
  return ideal_gas_density_from_pressure_and_temperature(pressure, temperature, &eos.idg);
}

/* s = c_v [ln(T / 1 K) - (gamma-1) ln(rho / 1 kg m^-3)]. */
EOS_INLINE float gas_specific_entropy_from_internal_energy(float density, float u) {
  return ideal_gas_specific_entropy_from_internal_energy(density, u, &eos.idg);
}

/* u = c_v T. */
EOS_INLINE float gas_internal_energy_from_density_and_temperature(float density,
                                                                  float temperature) {
  return eos_nan_pass(
      density, ideal_gas_internal_energy_from_temperature(density, temperature, &eos.idg));
}

/* dP/drho|_u = (gamma-1) u. */
EOS_INLINE float gas_dP_drho_from_internal_energy(float density, float u) {
  return ideal_gas_dP_drho_from_internal_energy(density, u);
}

/* dP/du|_rho = (gamma-1) rho. */
EOS_INLINE float gas_dP_du_from_internal_energy(float density, float u) {
  return ideal_gas_dP_du_from_internal_energy(density, u);
}

/* Gamma = (1/rho) dP/du|_rho = gamma - 1. */
EOS_INLINE float gas_gruneisen_parameter_from_internal_energy(float density, float u) {
  return ideal_gas_gruneisen_parameter_from_internal_energy(density, u);
}

/* K_s = rho c_s^2 = gamma P. */
EOS_INLINE float gas_bulk_modulus_from_internal_energy(float density, float u) {
  return ideal_gas_bulk_modulus_from_internal_energy(density, u);
}

/* c_v = du/dT|_rho. */
EOS_INLINE float gas_specific_heat_from_internal_energy(float density, float u) {
  return ideal_gas_specific_heat_from_internal_energy(density, u, &eos.idg);
}

/* No table: always 0 (eos_table_flag in eos.h). */
EOS_INLINE int gas_out_of_table_from_internal_energy(float density, float u) {
  (void)density;
  (void)u;
  return 0;
}

#endif /* EOSKIT_IDEAL_GAS_EQUATION_OF_STATE_H */
