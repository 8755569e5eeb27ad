/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the planetary ideal-gas family (material 0), in the planetary
 * kernel signature f(a, b, params).
 *
 * P, c_s and T are the ideal-gas module's formulas.  Entropy is the physical
 * specific entropy (J/K/kg in SI), as for every planetary material, so that
 * s means one thing across materials:
 *   s = c_v [ln(T / T_ref) - (gamma-1) ln(rho / rho_ref)],  T_ref = 1 K,
 *   rho_ref = 1 kg/m^3,  and its inverse
 *   u(rho, s) = c_v T_ref exp(s / c_v) (rho / rho_ref)^(gamma-1). */
#ifndef EOSKIT_PLANETARY_IDEAL_GAS_H
#define EOSKIT_PLANETARY_IDEAL_GAS_H

#include <math.h>

#include "../ideal_gas/ideal_gas_kernels.h"

struct idg_params {
  struct ideal_gas_thermal_params thermal;
};

/* P = (gamma-1) u rho. */
EOS_INLINE float idg_pressure_from_internal_energy(float density, float u,
                                                   const struct idg_params *p) {
  (void)p;
  return ideal_gas_pressure_from_internal_energy(density, u);
}

/* c_s = sqrt(gamma (gamma-1) u). */
EOS_INLINE float idg_soundspeed_from_internal_energy(float density, float u,
                                                     const struct idg_params *p) {
  (void)p;
  return ideal_gas_soundspeed_from_internal_energy(density, u);
}

/* T = u / c_v. */
EOS_INLINE float idg_temperature_from_internal_energy(float density, float u,
                                                      const struct idg_params *p) {
  return ideal_gas_temperature_from_internal_energy(density, u, &p->thermal);
}

/* s = c_v [ln(T / T_ref) - (gamma-1) ln(rho / rho_ref)]. */
EOS_INLINE float idg_entropy_from_internal_energy(float density, float u,
                                                  const struct idg_params *p) {
  return ideal_gas_specific_entropy_from_internal_energy(density, u, &p->thermal);
}

/* u = c_v exp(s / c_v + ln T_ref + (gamma-1) ln(rho / rho_ref)). */
EOS_INLINE float idg_internal_energy_from_entropy(float density, float entropy,
                                                  const struct idg_params *p) {
  const struct ideal_gas_thermal_params *t = &p->thermal;
  return ideal_gas_finite(
      t->internal_energy_per_temperature *
      expf(entropy / t->internal_energy_per_temperature + t->log_temperature_ref +
           hydro_gamma_minus_one * (logf(ideal_gas_positive(density)) - t->log_density_ref)));
}

/* P = (gamma-1) rho u(rho, s). */
EOS_INLINE float idg_pressure_from_entropy(float density, float entropy,
                                           const struct idg_params *p) {
  return ideal_gas_pressure_from_internal_energy(
      density, idg_internal_energy_from_entropy(density, entropy, p));
}

/* c_s = sqrt(gamma (gamma-1) u(rho, s)). */
EOS_INLINE float idg_soundspeed_from_entropy(float density, float entropy,
                                             const struct idg_params *p) {
  return ideal_gas_soundspeed_from_internal_energy(
      density, idg_internal_energy_from_entropy(density, entropy, p));
}

/* u = P / ((gamma-1) rho). */
EOS_INLINE float idg_internal_energy_from_pressure(float density, float pressure,
                                                   const struct idg_params *p) {
  (void)p;
  return ideal_gas_internal_energy_from_pressure(density, pressure);
}

/* s = s(rho, u(rho, P)). */
EOS_INLINE float idg_entropy_from_pressure(float density, float pressure,
                                           const struct idg_params *p) {
  return idg_entropy_from_internal_energy(
      density, ideal_gas_internal_energy_from_pressure(density, pressure), p);
}

/* c_s = sqrt(gamma P / rho). */
EOS_INLINE float idg_soundspeed_from_pressure(float density, float pressure,
                                              const struct idg_params *p) {
  (void)p;
  return ideal_gas_soundspeed_from_pressure(density, pressure);
}

/* P = rho k_B T / (mu m_p). */
EOS_INLINE float idg_pressure_from_density_and_temperature(
    float density, float temperature, const struct idg_params *p) {
  return ideal_gas_pressure_from_density_and_temperature(density, temperature,
                                                         &p->thermal);
}

/* rho = P mu m_p / (k_B T). */
EOS_INLINE float idg_density_from_pressure_and_temperature(
    float pressure, float temperature, const struct idg_params *p) {
  return ideal_gas_density_from_pressure_and_temperature(pressure, temperature,
                                                         &p->thermal);
}

/* rho = P / ((gamma-1) u): unique, so rho_ref and rho_sph are not needed
 * (but a NaN among them gives NaN). */
EOS_INLINE float idg_density_from_pressure_and_internal_energy(
    float pressure, float u, float rho_ref, float rho_sph, const struct idg_params *p) {
  (void)p;
  return eos_nan_or(rho_ref, rho_sph,
                    ideal_gas_positive(ideal_gas_nonnegative(pressure) / ideal_gas_positive(u) *
                                       hydro_one_over_gamma_minus_one));
}

/* No table: 0 (eos_table_flag). */
EOS_INLINE int idg_out_of_table_from_internal_energy(float density, float u,
                                                     const struct idg_params *p) {
  (void)density;
  (void)u;
  (void)p;
  return 0;
}

/* u = c_v T. */
EOS_INLINE float idg_internal_energy_from_density_and_temperature(float density,
                                                                  float temperature,
                                                                  const struct idg_params *p) {
  return eos_nan_pass(
      density, ideal_gas_internal_energy_from_temperature(density, temperature, &p->thermal));
}

/* dP/drho|_u = (gamma-1) u. */
EOS_INLINE float idg_dP_drho_from_internal_energy(float density, float u,
                                                  const struct idg_params *p) {
  (void)p;
  return ideal_gas_dP_drho_from_internal_energy(density, u);
}

/* dP/du|_rho = (gamma-1) rho. */
EOS_INLINE float idg_dP_du_from_internal_energy(float density, float u,
                                                const struct idg_params *p) {
  (void)p;
  return ideal_gas_dP_du_from_internal_energy(density, u);
}

/* Gamma = gamma - 1. */
EOS_INLINE float idg_gruneisen_parameter_from_internal_energy(float density, float u,
                                                              const struct idg_params *p) {
  (void)p;
  return ideal_gas_gruneisen_parameter_from_internal_energy(density, u);
}

/* K_s = gamma P. */
EOS_INLINE float idg_bulk_modulus_from_internal_energy(float density, float u,
                                                       const struct idg_params *p) {
  (void)p;
  return ideal_gas_bulk_modulus_from_internal_energy(density, u);
}

/* c_v = u / T. */
EOS_INLINE float idg_specific_heat_from_internal_energy(float density, float u,
                                                        const struct idg_params *p) {
  return ideal_gas_specific_heat_from_internal_energy(density, u, &p->thermal);
}

#endif /* EOSKIT_PLANETARY_IDEAL_GAS_H */
