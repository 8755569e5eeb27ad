/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit gravity: a Plummer sphere (Plummer 1911; sampling of Aarseth,
 * Henon & Wielen 1974), the standard self-gravitating test system.
 * Density rho(r) = 3 M / (4 pi a^3) (1 + r^2 / a^2)^(-5/2); velocities from
 * its isotropic distribution function f(E) ~ (-E)^(7/2), so the sphere is in
 * virial equilibrium (2 T + W = 0, W = -3 pi G M^2 / (32 a)). */
#ifndef EOSKIT_GRAVITY_PLUMMER_HPP
#define EOSKIT_GRAVITY_PLUMMER_HPP

#include <cstdint>
#include <vector>

#include "gravity/gravity.hpp"

namespace eoskit::gravity {

struct PlummerSphere {
  std::vector<Vec3> x, v;
  std::vector<double> m;
};

/* n equal-mass particles of total mass M, scale radius a, truncated at
 * r_max (in units of a), centred on the origin at rest; velocities for the
 * gravitational constant G (G = 0: all at rest).  Deterministic in seed. */
PlummerSphere plummer_sphere(int n, double M, double a, double G, std::uint64_t seed,
                             double r_max = 20.);

}  // namespace eoskit::gravity

#endif /* EOSKIT_GRAVITY_PLUMMER_HPP */
