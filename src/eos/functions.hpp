/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the configured module's functions behind one C++ signature,
 * f(a, b, mat_id), so that tools (eoskit info/eval, tests, benchmarks) can
 * walk them as a table.  The non-planetary builds ignore mat_id. */
#ifndef EOSKIT_EOS_FUNCTIONS_HPP
#define EOSKIT_EOS_FUNCTIONS_HPP

#include "equation_of_state.h"

namespace eoskit {

/* fn(a, b) of the configured module for the MaterialID `mat`, with one
 * signature in every build: the planetary functions take the MaterialID as
 * a third argument; the gas modules have one material (0) and take none.
 * E.g. eos_call<gas_pressure_from_internal_energy>(rho, u, mat). */
#if defined(EOS_PLANETARY)
template <float (*fn)(float, float, enum eos_planetary_material_id)>
inline float eos_call(float a, float b, int mat) {
  return fn(a, b, (enum eos_planetary_material_id)mat);
}
/* Planetary entropies are physical specific entropies. */
#define EOSKIT_ENTROPY "s"
#else
template <float (*fn)(float, float)>
inline float eos_call(float a, float b, int /* mat: the only material, 0 */) {
  return fn(a, b);
}
/* SWIFT's entropic function A = P / rho^gamma. */
#define EOSKIT_ENTROPY "A"
#endif

/* What a function's two arguments are. */
enum class Inputs { rho_u, rho_entropy, rho_P, rho_T, P_T, P_u };

/* What a function returns (the last five: the derivatives dP/drho|_u,
 * dP/du|_rho, the Grueneisen parameter, K_s = rho c^2, c_v). */
enum class Output { u, P, c, T, entropy, s, rho, dP_drho, dP_du, gruneisen, bulk_modulus,
                    specific_heat };

struct Function {
  const char *name;  /* SWIFT's name */
  const char *label; /* e.g. "P(rho,u)" */
  Inputs inputs;
  Output output;
  /* rho_hint: a density near the answer, used by rho(P, u) only. */
  float (*call)(float a, float b, float rho_hint, int mat_id);
};

#define EOSKIT_FN(fn, label, in, out)                                 \
  {#fn, label, in, out, [](float a, float b, float, int m) -> float { \
     return eos_call<fn>(a, b, m);                                     \
   }}

inline const Function functions[] = {
    EOSKIT_FN(gas_pressure_from_internal_energy, "P(rho,u)", Inputs::rho_u, Output::P),
    EOSKIT_FN(gas_soundspeed_from_internal_energy, "c(rho,u)", Inputs::rho_u, Output::c),
    EOSKIT_FN(gas_temperature_from_internal_energy, "T(rho,u)", Inputs::rho_u, Output::T),
    EOSKIT_FN(gas_entropy_from_internal_energy, EOSKIT_ENTROPY "(rho,u)", Inputs::rho_u,
              Output::entropy),
#if !defined(EOS_PLANETARY) /* planetary entropies already are specific entropies */
    EOSKIT_FN(gas_specific_entropy_from_internal_energy, "s(rho,u)", Inputs::rho_u,
              Output::s),
#endif
    EOSKIT_FN(gas_internal_energy_from_entropy, "u(rho," EOSKIT_ENTROPY ")",
              Inputs::rho_entropy, Output::u),
    EOSKIT_FN(gas_pressure_from_entropy, "P(rho," EOSKIT_ENTROPY ")", Inputs::rho_entropy,
              Output::P),
    EOSKIT_FN(gas_soundspeed_from_entropy, "c(rho," EOSKIT_ENTROPY ")", Inputs::rho_entropy,
              Output::c),
    EOSKIT_FN(gas_entropy_from_pressure, EOSKIT_ENTROPY "(rho,P)", Inputs::rho_P,
              Output::entropy),
    EOSKIT_FN(gas_internal_energy_from_pressure, "u(rho,P)", Inputs::rho_P, Output::u),
    EOSKIT_FN(gas_soundspeed_from_pressure, "c(rho,P)", Inputs::rho_P, Output::c),
    EOSKIT_FN(gas_pressure_from_density_and_temperature, "P(rho,T)", Inputs::rho_T,
              Output::P),
    EOSKIT_FN(gas_density_from_pressure_and_temperature, "rho(P,T)", Inputs::P_T,
              Output::rho),
#if defined(EOS_PLANETARY)
    {"gas_density_from_pressure_and_internal_energy", "rho(P,u)", Inputs::P_u, Output::rho,
     [](float P, float u, float rho_hint, int m) -> float {
       return gas_density_from_pressure_and_internal_energy(
           P, u, rho_hint, rho_hint, (enum eos_planetary_material_id)m);
     }},
#endif
    EOSKIT_FN(gas_internal_energy_from_density_and_temperature, "u(rho,T)", Inputs::rho_T,
              Output::u),
    EOSKIT_FN(gas_dP_drho_from_internal_energy, "dP/drho", Inputs::rho_u, Output::dP_drho),
    EOSKIT_FN(gas_dP_du_from_internal_energy, "dP/du", Inputs::rho_u, Output::dP_du),
    EOSKIT_FN(gas_gruneisen_parameter_from_internal_energy, "Gamma", Inputs::rho_u,
              Output::gruneisen),
    EOSKIT_FN(gas_bulk_modulus_from_internal_energy, "K_s", Inputs::rho_u,
              Output::bulk_modulus),
    EOSKIT_FN(gas_specific_heat_from_internal_energy, "c_v", Inputs::rho_u,
              Output::specific_heat),
};

#undef EOSKIT_FN

/* gas_out_of_table_from_internal_energy of material mat (internal units):
 * eos_table_flag bits, always 0 in the ideal-gas and isothermal builds. */
inline int out_of_table(float rho, float u, int mat) {
#if defined(EOS_PLANETARY)
  return gas_out_of_table_from_internal_energy(rho, u, (enum eos_planetary_material_id)mat);
#else
  (void)mat;
  return gas_out_of_table_from_internal_energy(rho, u);
#endif
}

}  // namespace eoskit

#endif /* EOSKIT_EOS_FUNCTIONS_HPP */
