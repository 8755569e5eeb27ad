/* SPDX-License-Identifier: LGPL-3.0-or-later */
#include "units.hpp"

#include <cmath>
#include <cstdio>

#include "error.hpp"
#include "parameters.hpp"

namespace eoskit {

UnitSystem::UnitSystem() : u_{1000., 100., 100., 1., 1.} {}

UnitSystem::UnitSystem(const eos_unit_system &u) : u_(u) {}

UnitSystem UnitSystem::from_parameters(const Parameters &params) {
  if (!params.has_section("InternalUnitSystem")) return UnitSystem();
  const char *keys[5] = {"UnitMass_in_cgs", "UnitLength_in_cgs", "UnitVelocity_in_cgs",
                         "UnitCurrent_in_cgs", "UnitTemp_in_cgs"};
  double v[5];
  for (int i = 0; i < 5; ++i)
    v[i] = params.get_positive(std::string("InternalUnitSystem:") + keys[i],
                               "a positive number of cgs units");
  return UnitSystem(eos_unit_system{v[0], v[1], v[2], v[3], v[4]});
}

UnitSystem UnitSystem::checked(const eos_unit_system &u) {
  const struct {
    const char *name;
    double value;
  } f[5] = {{"UnitMass_in_cgs", u.UnitMass_in_cgs},
            {"UnitLength_in_cgs", u.UnitLength_in_cgs},
            {"UnitVelocity_in_cgs", u.UnitVelocity_in_cgs},
            {"UnitCurrent_in_cgs", u.UnitCurrent_in_cgs},
            {"UnitTemp_in_cgs", u.UnitTemp_in_cgs}};
  for (const auto &k : f)
    if (!(std::isfinite(k.value) && k.value > 0.))
      throw Error(EOS_EINVAL, std::string("eos_init_with_options: units.") + k.name + " = " +
                                  std::to_string(k.value) +
                                  " (expected a positive finite number of cgs units)");
  return UnitSystem(u);
}

double UnitSystem::to_si(eos_quantity q) const {
  const double mass = u_.UnitMass_in_cgs * 1e-3;
  const double length = u_.UnitLength_in_cgs * 1e-2;
  const double velocity = u_.UnitVelocity_in_cgs * 1e-2;
  const double temperature = u_.UnitTemp_in_cgs;
  switch (q) {
    case eos_quantity_mass: return mass;
    case eos_quantity_length: return length;
    case eos_quantity_time: return length / velocity;
    case eos_quantity_velocity: return velocity;
    case eos_quantity_temperature: return temperature;
    case eos_quantity_density: return mass / (length * length * length);
    case eos_quantity_specific_energy: return velocity * velocity;
    case eos_quantity_pressure:
      return mass / (length * length * length) * velocity * velocity;
    case eos_quantity_specific_entropy: return velocity * velocity / temperature;
    default: break;
  }
  throw Error(EOS_EINVAL, "unknown quantity " + std::to_string(int(q)) +
                              " (expected one of enum eos_quantity)");
}

std::string UnitSystem::describe() const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "UnitMass_in_cgs = %g, UnitLength_in_cgs = %g, "
                "UnitVelocity_in_cgs = %g, UnitCurrent_in_cgs = %g, UnitTemp_in_cgs = %g",
                u_.UnitMass_in_cgs, u_.UnitLength_in_cgs, u_.UnitVelocity_in_cgs,
                u_.UnitCurrent_in_cgs, u_.UnitTemp_in_cgs);
  return buf;
}

double UnitSystem::newton_G() const {
  const double T = to_si(eos_quantity_time), L = to_si(eos_quantity_length);
  return constants::newton_G * to_si(eos_quantity_mass) * T * T / (L * L * L);
}

}  // namespace eoskit
