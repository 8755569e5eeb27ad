/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the ideal-gas thermal constants (mean molecular weight, T(u) and
 * entropy references) in internal units, shared by the ideal-gas,
 * isothermal and planetary ideal-gas modules. */
#ifndef EOSKIT_EOS_IDEAL_GAS_THERMAL_HPP
#define EOSKIT_EOS_IDEAL_GAS_THERMAL_HPP

#include <ostream>

#include "eos/module.hpp"
#include "equation_of_state/ideal_gas/ideal_gas_kernels.h"

namespace eoskit {

class Parameters;
class UnitSystem;

/* Neutral primordial gas, mu = 4 / (1 + 3 X) with X = 0.76: SWIFT's
 * hydrogen mass fraction default. */
constexpr double default_mean_molecular_weight = 4. / (1. + 3. * 0.76);

/* Reads EoS:mean_molecular_weight (optional, positive) and converts. */
ideal_gas_thermal_params make_ideal_gas_thermal(const Parameters &params,
                                                const UnitSystem &units);

void print_ideal_gas_thermal(std::ostream &out, const ideal_gas_thermal_params &p,
                             const UnitSystem &units);

/* An ideal gas with the reference state (rho_ref_si, u_ref_si): the
 * kernels' domain policy (ideal_gas_kernels.h: every non-NaN input, +-inf
 * included, gives a finite output; NaN propagates), four decades either side
 * of the reference state, no seams. */
MaterialDescription describe_ideal_gas(double rho_ref_si, double u_ref_si,
                                       const UnitSystem &units);

}  // namespace eoskit

#endif /* EOSKIT_EOS_IDEAL_GAS_THERMAL_HPP */
