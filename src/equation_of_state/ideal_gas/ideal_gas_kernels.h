/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: ideal-gas kernels, written once and used by the ideal-gas and
 * isothermal modules and by the planetary ideal-gas material (ID 0).
 *
 * "Entropy" A is SWIFT's entropic function, P = A rho^gamma.  The physical
 * specific entropy s (J/K/kg in SI) is also provided, with the reference
 * s = 0 at T = 1 K and rho = 1 kg/m^3:
 *   s = c_v [ln(T / 1 K) - (gamma - 1) ln(rho / 1 kg m^-3)],  c_v = u / T.
 * Temperatures use T = (gamma - 1) mu m_p u / k_B.
 *
 * Domain policy (the same for every function, cheap enough for the hot
 * path): a density is clamped to [FLT_MIN, FLT_MAX], an energy, entropy,
 * pressure or temperature to [0, FLT_MAX]; results are clamped to the finite
 * float range, sound speeds are at least sqrt(FLT_MIN) ~ 1e-19 and densities
 * at least FLT_MIN.  So a finite input always gives a finite output and
 * c_s > 0; a NaN input gives NaN, also where the formula does not use that
 * input (it is the caller's to report).  Inside the domain the formulas are
 * SWIFT's, unchanged. */
#ifndef EOSKIT_IDEAL_GAS_KERNELS_H
#define EOSKIT_IDEAL_GAS_KERNELS_H

#include <float.h>
#include <math.h>

#include "../../adiabatic_index.h"
#include "../../inline.h"

/* Thermal constants of an ideal gas, in internal units (set by eos_init). */
struct ideal_gas_thermal_params {
  float mean_molecular_weight;           /* mu */
  float temperature_per_internal_energy; /* T / u = (gamma-1) mu m_p / k_B */
  float internal_energy_per_temperature; /* c_v = u / T */
  float log_temperature_ref;             /* ln(1 K in internal units) */
  float log_density_ref;                 /* ln(1 kg/m^3 in internal units) */
};

/* x clamped to [FLT_MIN, FLT_MAX] (densities); NaN stays NaN. */
EOS_INLINE float ideal_gas_positive(float x) {
  return x < FLT_MIN ? FLT_MIN : (x > FLT_MAX ? FLT_MAX : x);
}

/* x clamped to [0, FLT_MAX] (energies, entropies, pressures, T); NaN stays. */
EOS_INLINE float ideal_gas_nonnegative(float x) {
  return x < 0.f ? 0.f : (x > FLT_MAX ? FLT_MAX : x);
}

/* A result clamped to the finite float range (overflow -> FLT_MAX). */
EOS_INLINE float ideal_gas_finite(float x) {
  return x > FLT_MAX ? FLT_MAX : (x < -FLT_MAX ? -FLT_MAX : x);
}

/* sqrt(x) of a squared sound speed, at least sqrt(FLT_MIN), finite. */
EOS_INLINE float ideal_gas_soundspeed(float c2) {
  return sqrtf(c2 < FLT_MIN ? FLT_MIN : (c2 > FLT_MAX ? FLT_MAX : c2));
}

/* u = A rho^(gamma-1) / (gamma-1). */
EOS_INLINE float ideal_gas_internal_energy_from_entropy(float density, float entropy) {
  return ideal_gas_finite(ideal_gas_nonnegative(entropy) *
                          pow_gamma_minus_one(ideal_gas_positive(density)) *
                          hydro_one_over_gamma_minus_one);
}

/* P = A rho^gamma. */
EOS_INLINE float ideal_gas_pressure_from_entropy(float density, float entropy) {
  /* The power is clamped first: 0 * inf must not happen. */
  return ideal_gas_finite(ideal_gas_nonnegative(entropy) *
                          ideal_gas_finite(pow_gamma(ideal_gas_positive(density))));
}

/* A = P rho^(-gamma). */
EOS_INLINE float ideal_gas_entropy_from_pressure(float density, float pressure) {
  return ideal_gas_finite(ideal_gas_nonnegative(pressure) *
                          ideal_gas_finite(pow_minus_gamma(ideal_gas_positive(density))));
}

/* c_s = sqrt(gamma A rho^(gamma-1)). */
EOS_INLINE float ideal_gas_soundspeed_from_entropy(float density, float entropy) {
  return ideal_gas_soundspeed(
      hydro_gamma * (ideal_gas_finite(pow_gamma_minus_one(ideal_gas_positive(density))) *
                     ideal_gas_nonnegative(entropy)));
}

/* A = (gamma-1) u rho^(1-gamma). */
EOS_INLINE float ideal_gas_entropy_from_internal_energy(float density, float u) {
  return ideal_gas_finite(
      hydro_gamma_minus_one * ideal_gas_nonnegative(u) *
      ideal_gas_finite(pow_minus_gamma_minus_one(ideal_gas_positive(density))));
}

/* P = (gamma-1) u rho. */
EOS_INLINE float ideal_gas_pressure_from_internal_energy(float density, float u) {
  return ideal_gas_finite(hydro_gamma_minus_one * ideal_gas_nonnegative(u) *
                          ideal_gas_positive(density));
}

/* u = P / ((gamma-1) rho). */
EOS_INLINE float ideal_gas_internal_energy_from_pressure(float density, float pressure) {
  return ideal_gas_finite(hydro_one_over_gamma_minus_one * ideal_gas_nonnegative(pressure) /
                          ideal_gas_positive(density));
}

/* c_s = sqrt(gamma (gamma-1) u). */
EOS_INLINE float ideal_gas_soundspeed_from_internal_energy(float density, float u) {
  return ideal_gas_soundspeed(eos_nan_pass(density, ideal_gas_nonnegative(u)) * hydro_gamma *
                              hydro_gamma_minus_one);
}

/* c_s = sqrt(gamma P / rho). */
EOS_INLINE float ideal_gas_soundspeed_from_pressure(float density, float pressure) {
  return ideal_gas_soundspeed(hydro_gamma * ideal_gas_nonnegative(pressure) /
                              ideal_gas_positive(density));
}

/* T = (gamma-1) mu m_p u / k_B. */
EOS_INLINE float ideal_gas_temperature_from_internal_energy(
    float density, float u, const struct ideal_gas_thermal_params *p) {
  return ideal_gas_finite(p->temperature_per_internal_energy *
                          eos_nan_pass(density, ideal_gas_nonnegative(u)));
}

/* u = c_v T. */
EOS_INLINE float ideal_gas_internal_energy_from_temperature(
    float density, float temperature, const struct ideal_gas_thermal_params *p) {
  return ideal_gas_finite(p->internal_energy_per_temperature *
                          eos_nan_pass(density, ideal_gas_nonnegative(temperature)));
}

/* P = (gamma-1) rho c_v T = rho k_B T / (mu m_p). */
EOS_INLINE float ideal_gas_pressure_from_density_and_temperature(
    float density, float temperature, const struct ideal_gas_thermal_params *p) {
  /* c_v T first: rho * (0 * c_v) must not become inf * 0. */
  return ideal_gas_finite(hydro_gamma_minus_one * ideal_gas_positive(density) *
                          (p->internal_energy_per_temperature *
                           ideal_gas_nonnegative(temperature)));
}

/* rho = P / ((gamma-1) c_v T) = P mu m_p / (k_B T). */
EOS_INLINE float ideal_gas_density_from_pressure_and_temperature(
    float pressure, float temperature, const struct ideal_gas_thermal_params *p) {
  /* P / T first: the products alone could overflow to inf / inf. */
  return ideal_gas_positive(
      ideal_gas_nonnegative(pressure) / ideal_gas_positive(temperature) *
      (hydro_one_over_gamma_minus_one / p->internal_energy_per_temperature));
}

/* s = c_v [ln(T / T_ref) - (gamma-1) ln(rho / rho_ref)]. */
EOS_INLINE float ideal_gas_specific_entropy_from_internal_energy(
    float density, float u, const struct ideal_gas_thermal_params *p) {
  const float T = ideal_gas_positive(p->temperature_per_internal_energy * u);
  return p->internal_energy_per_temperature *
         (logf(T) - p->log_temperature_ref -
          hydro_gamma_minus_one * (logf(ideal_gas_positive(density)) - p->log_density_ref));
}

/* ------------------------------------------------------------------------ */
/* Derivatives (the same domain policy; a NaN in either input gives NaN).   */

/* dP/drho|_u = (gamma-1) u. */
EOS_INLINE float ideal_gas_dP_drho_from_internal_energy(float density, float u) {
  return eos_nan_pass(density,
                            ideal_gas_finite(hydro_gamma_minus_one * ideal_gas_nonnegative(u)));
}

/* dP/du|_rho = (gamma-1) rho. */
EOS_INLINE float ideal_gas_dP_du_from_internal_energy(float density, float u) {
  return eos_nan_pass(
      u, ideal_gas_finite(hydro_gamma_minus_one * ideal_gas_positive(density)));
}

/* Grueneisen parameter Gamma = (1/rho) dP/du|_rho = gamma - 1. */
EOS_INLINE float ideal_gas_gruneisen_parameter_from_internal_energy(float density, float u) {
  return eos_nan_pass(density, eos_nan_pass(u, hydro_gamma_minus_one));
}

/* Isentropic bulk modulus K_s = rho c_s^2 = gamma P = gamma (gamma-1) rho u. */
EOS_INLINE float ideal_gas_bulk_modulus_from_internal_energy(float density, float u) {
  return ideal_gas_finite(hydro_gamma * ideal_gas_pressure_from_internal_energy(density, u));
}

/* c_v = du/dT|_rho = k_B / ((gamma-1) mu m_p). */
EOS_INLINE float ideal_gas_specific_heat_from_internal_energy(
    float density, float u, const struct ideal_gas_thermal_params *p) {
  return eos_nan_pass(density, eos_nan_pass(u, p->internal_energy_per_temperature));
}

#endif /* EOSKIT_IDEAL_GAS_KERNELS_H */
