/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: initialisation of the isothermal-gas module. */
#include "eos/error.hpp"
#include "eos/ideal_gas_thermal.hpp"
#include "eos/module.hpp"
#include "eos/parameters.hpp"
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
  const char *key = "EoS:isothermal_internal_energy";
  if (!params.has(key))
    throw Error(EOS_EINVAL, params.file() + ": missing required parameter " + key +
                                " (the isothermal-gas build needs the thermal energy per "
                                "unit mass, a positive number in internal units)");
  const double u = params.get_positive(key, "a positive number in internal units");
  if (!(u < 3.4e38)) params.invalid(key, "too large for a float", "a value below 3.4e38");
  eos.idg = make_ideal_gas_thermal(params, units);
  eos.isothermal_internal_energy = float(u);
  init_units = units;
}

void print(std::ostream &out) {
  out << "Isothermal internal energy: " << eos.isothermal_internal_energy
      << " (internal units) = "
      << eos.isothermal_internal_energy * init_units.to_si(eos_quantity_specific_energy)
      << " J/kg\n";
  print_ideal_gas_thermal(out, eos.idg, init_units);
}

void clean() { eos = eos_parameters{}; }

std::vector<MaterialInfo> materials() {
  /* The probe state must lie on the isotherm for round trips to hold. */
  const double u_ref = eos.isothermal_internal_energy > 0.f
                           ? eos.isothermal_internal_energy *
                                 init_units.to_si(eos_quantity_specific_energy)
                           : 1e5;
  return {{0, "isothermal gas", "isothermal", "u = EoS:isothermal_internal_energy", 1., u_ref,
           true}};
}

MaterialDescription describe(int) {
  const MaterialInfo m = materials()[0];
  return describe_ideal_gas(m.rho_ref_si, m.u_ref_si, init_units);
}

}  // namespace eoskit::module
