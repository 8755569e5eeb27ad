/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the isothermal-gas equation of state
 * (--with-equation-of-state=isothermal-gas).
 *
 * As in SWIFT, the internal energy is fixed, u = u_iso
 * (EoS:isothermal_internal_energy, internal units), whatever u, A or P is
 * passed in; pressures and sound speeds follow from the ideal-gas relations
 * at u_iso, and temperature is T(u_iso) for every density.  A NaN input
 * still gives NaN (the caller's bug to see), through eos_isothermal_u_or_nan(). */
#ifndef EOSKIT_ISOTHERMAL_EQUATION_OF_STATE_H
#define EOSKIT_ISOTHERMAL_EQUATION_OF_STATE_H

#include "../../eos.h"
#include "../ideal_gas/ideal_gas_kernels.h"

#ifdef __cplusplus
extern "C" {
#endif

struct eos_parameters {
  struct ideal_gas_thermal_params idg;
  float isothermal_internal_energy; /* u_iso */
};

/* The parameters eos_init() fills (defined in the library). */
extern struct eos_parameters eos;

#ifdef __cplusplus
}
#endif

/* u_iso, or x if x (the u, A, P or T passed in) is NaN. */
EOS_INLINE float eos_isothermal_u_or_nan(float x) {
  return eos_nan_pass(x, eos.isothermal_internal_energy);
}

/* u = u_iso. */
EOS_INLINE float gas_internal_energy_from_entropy(float density, float entropy) {
  return eos_nan_or(density, entropy, eos.isothermal_internal_energy);
}

/* P = (gamma-1) u_iso rho. */
EOS_INLINE float gas_pressure_from_entropy(float density, float entropy) {
  return ideal_gas_pressure_from_internal_energy(density, eos_isothermal_u_or_nan(entropy));
}

/* A = (gamma-1) u_iso rho^(1-gamma). */
EOS_INLINE float gas_entropy_from_pressure(float density, float pressure) {
  return ideal_gas_entropy_from_internal_energy(density, eos_isothermal_u_or_nan(pressure));
}

/* c_s = sqrt(gamma (gamma-1) u_iso). */
EOS_INLINE float gas_soundspeed_from_entropy(float density, float entropy) {
  return ideal_gas_soundspeed_from_internal_energy(density, eos_isothermal_u_or_nan(entropy));
}

/* A = (gamma-1) u_iso rho^(1-gamma). */
EOS_INLINE float gas_entropy_from_internal_energy(float density, float u) {
  return ideal_gas_entropy_from_internal_energy(density, eos_isothermal_u_or_nan(u));
}

/* P = (gamma-1) u_iso rho. */
EOS_INLINE float gas_pressure_from_internal_energy(float density, float u) {
  return ideal_gas_pressure_from_internal_energy(density, eos_isothermal_u_or_nan(u));
}

/* u = u_iso. */
EOS_INLINE float gas_internal_energy_from_pressure(float density, float pressure) {
  return eos_nan_or(density, pressure, eos.isothermal_internal_energy);
}

/* c_s = sqrt(gamma (gamma-1) u_iso). */
EOS_INLINE float gas_soundspeed_from_internal_energy(float density, float u) {
  return ideal_gas_soundspeed_from_internal_energy(density, eos_isothermal_u_or_nan(u));
}

/* c_s = sqrt(gamma (gamma-1) u_iso). */
EOS_INLINE float gas_soundspeed_from_pressure(float density, float pressure) {
  return ideal_gas_soundspeed_from_internal_energy(density, eos_isothermal_u_or_nan(pressure));
}

/* T = (gamma-1) mu m_p u_iso / k_B. */
EOS_INLINE float gas_temperature_from_internal_energy(float density, float u) {
  return ideal_gas_temperature_from_internal_energy(density, eos_isothermal_u_or_nan(u), &eos.idg);
}

/* P = (gamma-1) u_iso rho: the gas is at T(u_iso) whatever T is asked. */
EOS_INLINE float gas_pressure_from_density_and_temperature(float density,
                                                           float temperature) {
  return ideal_gas_pressure_from_internal_energy(density, eos_isothermal_u_or_nan(temperature));
}

/* rho = P / ((gamma-1) u_iso), the inverse of the pressure above. */
EOS_INLINE float gas_density_from_pressure_and_temperature(float pressure,
                                                           float temperature) {
  return ideal_gas_positive(ideal_gas_nonnegative(pressure) * hydro_one_over_gamma_minus_one /
                            eos_isothermal_u_or_nan(temperature));
}

/* s = c_v [ln(T(u_iso) / 1 K) - (gamma-1) ln(rho / 1 kg m^-3)]. */
EOS_INLINE float gas_specific_entropy_from_internal_energy(float density, float u) {
  return ideal_gas_specific_entropy_from_internal_energy(density, eos_isothermal_u_or_nan(u), &eos.idg);
}

/* No table: always 0 (eos_table_flag in eos.h). */
EOS_INLINE int gas_out_of_table_from_internal_energy(float density, float u) {
  (void)density;
  (void)u;
  return 0;
}

/* u = u_iso whatever T is asked (a NaN input gives NaN). */
EOS_INLINE float gas_internal_energy_from_density_and_temperature(float density,
                                                                  float temperature) {
  return eos_nan_pass(density,
                            eos_nan_pass(temperature, eos.isothermal_internal_energy));
}

/* dP/drho|_u = (gamma-1) u_iso. */
EOS_INLINE float gas_dP_drho_from_internal_energy(float density, float u) {
  return eos_nan_pass(u, ideal_gas_dP_drho_from_internal_energy(
                                   density, eos.isothermal_internal_energy));
}

/* dP/du|_rho = 0: P does not depend on u. */
EOS_INLINE float gas_dP_du_from_internal_energy(float density, float u) {
  return eos_nan_pass(density, eos_nan_pass(u, 0.f));
}

/* Gamma = (1/rho) dP/du|_rho = 0. */
EOS_INLINE float gas_gruneisen_parameter_from_internal_energy(float density, float u) {
  return gas_dP_du_from_internal_energy(density, u);
}

/* K_s = rho c_s^2 = gamma P(rho, u_iso), with the module's c_s. */
EOS_INLINE float gas_bulk_modulus_from_internal_energy(float density, float u) {
  return eos_nan_pass(u, ideal_gas_bulk_modulus_from_internal_energy(
                                   density, eos.isothermal_internal_energy));
}

/* c_v = k_B / ((gamma-1) mu m_p), the gas's (u itself is held at u_iso). */
EOS_INLINE float gas_specific_heat_from_internal_energy(float density, float u) {
  return ideal_gas_specific_heat_from_internal_energy(density, u, &eos.idg);
}

#endif /* EOSKIT_ISOTHERMAL_EQUATION_OF_STATE_H */
