/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit planets: the two-body (Keplerian) orbit of an impact.
 *
 * Point masses M_t (target, at the origin) and M_i, mu = G (M_t + M_i),
 * contact at r_c = R_t + R_i with speed v_c and impact parameter b = sin B
 * (B the angle between the velocity and the line of centres).  Energy
 * eps = v_c^2 / 2 - mu / r_c and angular momentum h = b r_c v_c fix the
 * conic: p = h^2 / mu, e = sqrt(1 + 2 eps h^2 / mu^2), r = p / (1 + e cos nu);
 * the impactor comes in on the branch nu < 0.  The frame is WoMa's: at
 * contact the impactor moves along -x, at y = +b r_c.  Its position and
 * velocity at separation r follow from the true anomaly there; the time to
 * contact from Kepler's equation (elliptic, parabolic, hyperbolic; by
 * quadrature for b = 0).  v_esc = sqrt(2 mu / r_c) is the mutual escape
 * speed, v_inf^2 = v_c^2 - v_esc^2. */
#ifndef EOSKIT_PLANET_IMPACT_HPP
#define EOSKIT_PLANET_IMPACT_HPP

#include <array>

namespace eoskit::planet {

struct ImpactGeometry {
  double M_t = 0., M_i = 0., R_t = 0., R_i = 0.; /* kg, m */
  double b = 0.;          /* impact parameter sin B, in [0, 1] */
  double v_contact = 0.;  /* speed at contact (m/s), > 0 */
  double separation = 0.; /* initial distance between the centres (m), >= R_t + R_i */
};

struct ImpactOrbit {
  std::array<double, 3> position{}, velocity{}; /* impactor relative to the target */
  double time_to_contact = 0.;                  /* s */
  double v_esc = 0., eccentricity = 0., semi_major_axis = 0.; /* a < 0: hyperbolic */
};

/* Throws eoskit::Error (EOS_EINVAL) for bad input: b outside [0, 1], a
 * separation below contact or beyond the apoapsis of a bound orbit. */
ImpactOrbit impact_orbit(const ImpactGeometry &g);

/* Speed at contact from the speed at infinity: v_c^2 = v_inf^2 + v_esc^2. */
double contact_speed_from_infinity(const ImpactGeometry &g, double v_inf);

}  // namespace eoskit::planet

#endif /* EOSKIT_PLANET_IMPACT_HPP */
