/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the equation of state chosen at configure time.
 *
 * Includes exactly one src/equation_of_state/<eos>/equation_of_state.h.
 * Every module offers SWIFT's gas_*() functions (names, argument order and
 * internal units as in SWIFT; the planetary module adds a trailing material
 * ID), plus the library entry points of eos.h.  Valid C99 and C++17. */
#ifndef EOSKIT_EQUATION_OF_STATE_H
#define EOSKIT_EQUATION_OF_STATE_H

#include "eoskit_config.h"

#if defined(EOS_IDEAL_GAS)
#include "equation_of_state/ideal_gas/equation_of_state.h"
#elif defined(EOS_ISOTHERMAL_GAS)
#include "equation_of_state/isothermal/equation_of_state.h"
#elif defined(EOS_PLANETARY)
#include "equation_of_state/planetary/equation_of_state.h"
#else
#error "Invalid choice of equation of state: configure with --with-equation-of-state=ideal-gas|isothermal-gas|planetary"
#endif

#endif /* EOSKIT_EQUATION_OF_STATE_H */
