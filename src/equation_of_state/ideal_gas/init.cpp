/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: initialisation of the ideal-gas module. */
#include "eos/ideal_gas_thermal.hpp"
#include "eos/module.hpp"
#include "eos/units.hpp"
#include "equation_of_state.h"

extern "C" {
struct eos_parameters eos;
}

namespace eoskit::module {

namespace {
UnitSystem init_units;
}

void init(const Parameters &params, const UnitSystem &units, const eos_init_options &) {
  eos.idg = make_ideal_gas_thermal(params, units);
  init_units = units;
}

void print(std::ostream &out) { print_ideal_gas_thermal(out, eos.idg, init_units); }

void clean() { eos = eos_parameters{}; }

std::vector<MaterialInfo> materials() {
  return {{0, "ideal gas", "ideal gas", "P = (gamma-1) u rho", 1., 1e5, true}};
}

MaterialDescription describe(int) {
  const MaterialInfo m = materials()[0];
  return describe_ideal_gas(m.rho_ref_si, m.u_ref_si, init_units);
}

}  // namespace eoskit::module
