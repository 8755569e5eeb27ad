/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the planetary ideal-gas family's builder (material 0). */
#include <sstream>

#include "builders.hpp"
#include "eos/ideal_gas_thermal.hpp"

namespace eoskit::planetary {

/* The thermal constants from EoS:mean_molecular_weight; nothing to prepare. */
std::unique_ptr<MaterialStorage> build_idg(const BuildContext &ctx, idg_params &out) {
  out.thermal = make_ideal_gas_thermal(ctx.params, ctx.units);
  return nullptr;
}

/* Reference state 1 kg/m^3, 1e5 J/kg. */
MaterialDescription describe_idg(const idg_params &p, const UnitSystem &units) {
  MaterialDescription d = describe_ideal_gas(1., 1e5, units);
  std::ostringstream details;
  print_ideal_gas_thermal(details, p.thermal, units);
  d.details = details.str();
  return d;
}

}  // namespace eoskit::planetary
