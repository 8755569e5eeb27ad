/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: EoS:planetary_soundspeed (see swift_soundspeed.hpp). */
#include "swift_soundspeed.hpp"

#include <string>

#include "eos/error.hpp"
#include "eos/parameters.hpp"
#include "eos/units.hpp"

namespace eoskit::planetary {

bool swift_soundspeed(const Parameters &params) {
  const char *key = "EoS:planetary_soundspeed";
  const char *expected = "thermodynamic (the default) or swift";
  const std::string v = params.get_string(key, std::string("thermodynamic"), expected);
  if (v == "swift") return true;
  if (v != "thermodynamic") params.invalid(key, "not a sound-speed choice", expected);
  return false;
}

void apply_soundspeed_choice(const BuildContext &ctx, Til_params &m) {
  m.soundspeed_swift = swift_soundspeed(ctx.params) ? 1 : 0;
}

void apply_soundspeed_choice(const BuildContext &ctx, HM80_params &m) {
  /* SWIFT's hm80.h constants (SI): the bulk moduli of the ice and rock mixes
   * and, for H-He, the pressure that replaces P where sqrt(gamma P/rho) <= 0. */
  double K = 0., P_min_for_c = 0.;
  switch (ctx.entry.id) {
    case 200: P_min_for_c = 1e3; break;
    case 201: K = 2.0e9; break;
    case 202: K = 3.49e10; break;
    default:
      throw Error(EOS_EMATERIAL, "material " + std::to_string(ctx.entry.id) + " (" +
                                     ctx.entry.name +
                                     ") is not an HM80 material (expected 200-202)");
  }
  const double P_si = ctx.units.to_si(eos_quantity_pressure);
  m.soundspeed_swift = swift_soundspeed(ctx.params) ? 1 : 0;
  m.swift_bulk_modulus = (float)(K / P_si);
  m.swift_P_min_for_c = (float)(P_min_for_c / P_si);
  m.swift_gamma = hydro_gamma;
}

}  // namespace eoskit::planetary
