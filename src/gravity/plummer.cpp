/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit gravity: Plummer sphere sampling (see plummer.hpp). */
#include "gravity/plummer.hpp"

#include <cmath>
#include <random>

namespace eoskit::gravity {

PlummerSphere plummer_sphere(int n, double M, double a, double G, std::uint64_t seed,
                             double r_max) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0., 1.);
  auto direction = [&](double len) {
    const double ct = 2 * U(rng) - 1, st = std::sqrt(1 - ct * ct), ph = 2 * M_PI * U(rng);
    return Vec3{len * st * std::cos(ph), len * st * std::sin(ph), len * ct};
  };
  PlummerSphere s;
  s.m.assign(n, M / n);
  while ((int)s.x.size() < n) {
    /* Radius from the inverse of the cumulative mass M(r) / M = r^3 / (r^2 + 1)^(3/2). */
    const double r = 1. / std::sqrt(std::pow(U(rng), -2. / 3.) - 1.);
    if (!(r < r_max)) continue;
    /* Speed q v_esc, v_esc = sqrt(2 G M / a) (1 + r^2)^(-1/4), with q drawn
     * from g(q) = q^2 (1 - q^2)^(7/2) by rejection (max of g < 0.1). */
    double q;
    do q = U(rng);
    while (0.1 * U(rng) > q * q * std::pow(1 - q * q, 3.5));
    const double v_esc = std::sqrt(2 * G * M / a) * std::pow(1 + r * r, -0.25);
    s.x.push_back(direction(r * a));
    s.v.push_back(direction(q * v_esc));
  }
  /* Centre of mass and its velocity at the origin. */
  Vec3 cx{0, 0, 0}, cv{0, 0, 0};
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) cx[k] += s.x[i][k] / n, cv[k] += s.v[i][k] / n;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) s.x[i][k] -= cx[k], s.v[i][k] -= cv[k];
  return s;
}

}  // namespace eoskit::gravity
