/* SPDX-License-Identifier: LGPL-3.0-or-later */
#include "ideal_gas_thermal.hpp"

#include <cmath>

#include "parameters.hpp"
#include "units.hpp"

namespace eoskit {

ideal_gas_thermal_params make_ideal_gas_thermal(const Parameters &params,
                                                const UnitSystem &units) {
  const double mu = params.get_positive("EoS:mean_molecular_weight",
                                        default_mean_molecular_weight,
                                        "a positive mean molecular weight in proton masses");
  /* T / u in SI (K per J/kg), then in internal units. */
  const double T_per_u_si = (hydro_gamma_d - 1.) * mu * constants::proton_mass /
                            constants::boltzmann_k;
  const double T_per_u = T_per_u_si * units.to_si(eos_quantity_specific_energy) /
                         units.to_si(eos_quantity_temperature);
  ideal_gas_thermal_params p;
  p.mean_molecular_weight = float(mu);
  p.temperature_per_internal_energy = float(T_per_u);
  p.internal_energy_per_temperature = float(1. / T_per_u);
  p.log_temperature_ref = float(-std::log(units.to_si(eos_quantity_temperature)));
  p.log_density_ref = float(-std::log(units.to_si(eos_quantity_density)));
  return p;
}

void print_ideal_gas_thermal(std::ostream &out, const ideal_gas_thermal_params &p,
                             const UnitSystem &units) {
  out << "Mean molecular weight: " << p.mean_molecular_weight << " (EoS:mean_molecular_weight)\n"
      << "Temperature per internal energy: "
      << p.temperature_per_internal_energy * units.to_si(eos_quantity_temperature) /
             units.to_si(eos_quantity_specific_energy)
      << " K per J/kg\n";
}

MaterialDescription describe_ideal_gas(double rho_ref_si, double u_ref_si,
                                       const UnitSystem &units) {
  MaterialDescription d;
  d.policy.finite_for_every_non_nan_input = true;
  d.domain = domain_around(rho_ref_si / units.to_si(eos_quantity_density),
                           u_ref_si / units.to_si(eos_quantity_specific_energy));
  return d;
}

}  // namespace eoskit
