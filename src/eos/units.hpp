/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: SWIFT's internal unit system and the physical constants the
 * equations of state need.  Tables and the eval interface are in SI; the
 * kernels work in internal units, converted once at initialisation. */
#ifndef EOSKIT_EOS_UNITS_HPP
#define EOSKIT_EOS_UNITS_HPP

#include <string>

#include "eos.h"

namespace eoskit {

class Parameters;

/* CODATA 2018, SI. */
namespace constants {
constexpr double boltzmann_k = 1.380649e-23;       /* J / K */
constexpr double proton_mass = 1.67262192369e-27;  /* kg */
constexpr double newton_G = 6.67430e-11;           /* m^3 / (kg s^2) */
}  // namespace constants

class UnitSystem {
 public:
  /* SI expressed in cgs: the default when a parameter file has no
   * InternalUnitSystem section. */
  UnitSystem();
  explicit UnitSystem(const eos_unit_system &u);

  /* Reads InternalUnitSystem: (all five keys required when the section is
   * present; each a positive finite number). */
  static UnitSystem from_parameters(const Parameters &params);
  /* The units a host gives (eos_init_options.units): each factor must be a
   * positive finite number (EOS_EINVAL naming the first that is not). */
  static UnitSystem checked(const eos_unit_system &u);

  const eos_unit_system &base() const { return u_; }
  /* value_SI = factor * value_internal. */
  double to_si(eos_quantity q) const;
  double from_si(eos_quantity q) const { return 1. / to_si(q); }
  /* Newton's G in internal units: G_SI M_u T_u^2 / L_u^3 (SWIFT's
   * const_newton_G). */
  double newton_G() const;
  std::string describe() const;

 private:
  eos_unit_system u_;
};

}  // namespace eoskit

#endif /* EOSKIT_EOS_UNITS_HPP */
