/* eoskit: ideal-gas kernels, written once and used by the ideal-gas and
 * isothermal modules and by the planetary ideal-gas material (ID 0).
 *
 * "Entropy" A is SWIFT's entropic function, P = A rho^gamma.  The physical
 * specific entropy s (J/K/kg in SI) is also provided, with the reference
 * s = 0 at T = 1 K and rho = 1 kg/m^3:
 *   s = c_v [ln(T / 1 K) - (gamma - 1) ln(rho / 1 kg m^-3)],  c_v = u / T.
 * Temperatures use T = (gamma - 1) mu m_p u / k_B. */
#ifndef EOSKIT_IDEAL_GAS_KERNELS_H
#define EOSKIT_IDEAL_GAS_KERNELS_H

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

/* u = A rho^(gamma-1) / (gamma-1). */
EOS_INLINE float ideal_gas_internal_energy_from_entropy(float density, float entropy) {
  return entropy * pow_gamma_minus_one(density) * hydro_one_over_gamma_minus_one;
}

/* P = A rho^gamma. */
EOS_INLINE float ideal_gas_pressure_from_entropy(float density, float entropy) {
  return entropy * pow_gamma(density);
}

/* A = P rho^(-gamma). */
EOS_INLINE float ideal_gas_entropy_from_pressure(float density, float pressure) {
  return pressure * pow_minus_gamma(density);
}

/* c_s = sqrt(gamma A rho^(gamma-1)). */
EOS_INLINE float ideal_gas_soundspeed_from_entropy(float density, float entropy) {
  return sqrtf(hydro_gamma * pow_gamma_minus_one(density) * entropy);
}

/* A = (gamma-1) u rho^(1-gamma). */
EOS_INLINE float ideal_gas_entropy_from_internal_energy(float density, float u) {
  return hydro_gamma_minus_one * u * pow_minus_gamma_minus_one(density);
}

/* P = (gamma-1) u rho. */
EOS_INLINE float ideal_gas_pressure_from_internal_energy(float density, float u) {
  return hydro_gamma_minus_one * u * density;
}

/* u = P / ((gamma-1) rho). */
EOS_INLINE float ideal_gas_internal_energy_from_pressure(float density, float pressure) {
  return hydro_one_over_gamma_minus_one * pressure / density;
}

/* c_s = sqrt(gamma (gamma-1) u). */
EOS_INLINE float ideal_gas_soundspeed_from_internal_energy(float density, float u) {
  (void)density;
  return sqrtf(u * hydro_gamma * hydro_gamma_minus_one);
}

/* c_s = sqrt(gamma P / rho). */
EOS_INLINE float ideal_gas_soundspeed_from_pressure(float density, float pressure) {
  return sqrtf(hydro_gamma * pressure / density);
}

/* T = (gamma-1) mu m_p u / k_B. */
EOS_INLINE float ideal_gas_temperature_from_internal_energy(
    float density, float u, const struct ideal_gas_thermal_params *p) {
  (void)density;
  return p->temperature_per_internal_energy * u;
}

/* u = c_v T. */
EOS_INLINE float ideal_gas_internal_energy_from_temperature(
    float density, float temperature, const struct ideal_gas_thermal_params *p) {
  (void)density;
  return p->internal_energy_per_temperature * temperature;
}

/* P = (gamma-1) rho c_v T = rho k_B T / (mu m_p). */
EOS_INLINE float ideal_gas_pressure_from_density_and_temperature(
    float density, float temperature, const struct ideal_gas_thermal_params *p) {
  return hydro_gamma_minus_one * density * p->internal_energy_per_temperature *
         temperature;
}

/* rho = P / ((gamma-1) c_v T) = P mu m_p / (k_B T). */
EOS_INLINE float ideal_gas_density_from_pressure_and_temperature(
    float pressure, float temperature, const struct ideal_gas_thermal_params *p) {
  return pressure * hydro_one_over_gamma_minus_one /
         (p->internal_energy_per_temperature * temperature);
}

/* s = c_v [ln(T / T_ref) - (gamma-1) ln(rho / rho_ref)]. */
EOS_INLINE float ideal_gas_specific_entropy_from_internal_energy(
    float density, float u, const struct ideal_gas_thermal_params *p) {
  const float T = p->temperature_per_internal_energy * u;
  return p->internal_energy_per_temperature *
         (logf(T) - p->log_temperature_ref -
          hydro_gamma_minus_one * (logf(density) - p->log_density_ref));
}

#endif /* EOSKIT_IDEAL_GAS_KERNELS_H */
