/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: the particle sets and run settings the SPH tests share. */
#ifndef EOSKIT_TESTS_SPH_TEST_UTIL_HPP
#define EOSKIT_TESTS_SPH_TEST_UTIL_HPP

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gravity/plummer.hpp"
#include "sph/driver.hpp"
#include "sph/hydro.hpp"
#include "test_util.hpp"

namespace eoskit::test {

using sph::Domain;
using sph::RunConfig;
using sph::Vec3;
constexpr int D = sph::hydro_dimension;

/* The EoS every test uses: MaterialID 0 (u_iso = 1.5 when isothermal). */
inline void ensure_eos() {
  if (eos_is_initialised()) return;
  const int ids[] = {0};
  ASSERT_EQ(init_from_yaml("EoS:\n  isothermal_internal_energy: 1.5\n", ids, 1),
            EOS_SUCCESS)
      << eos_last_error_message();
}

/* A periodic box of side L in the build's dimension with n^D particles on a
 * lattice (optionally jittered), density rho0, internal energy u0. */
inline io::ParticleSet lattice(int n, double L, double rho0, double u0, double jitter,
                        unsigned seed, io::SimHeader &header) {
  io::ParticleSet p;
  const double a = L / n;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-0.5, 0.5);
  const int ny = D >= 2 ? n : 1, nz = D >= 3 ? n : 1;
  long long id = 1;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < n; ++i) {
        Vec3 x = {(i + 0.5) * a, D >= 2 ? (j + 0.5) * a : 0., D >= 3 ? (k + 0.5) * a : 0.};
        for (int d = 0; d < D; ++d) x[d] += jitter * a * U(rng);
        p.x.push_back(x);
        p.v.push_back({0., 0., 0.});
        p.m.push_back(rho0 * std::pow(a, D));
        p.h.push_back(1.2348 * a);
        p.u.push_back(u0);
        p.id.push_back(id++);
        p.mat_id.push_back(0);
      }
  header.box = {L, D >= 2 ? L : 1., D >= 3 ? L : 1.};
  header.dimension = D;
  header.periodic = true;
  return p;
}

inline Domain domain_of(const io::SimHeader &h) {
  Domain d;
  d.box = h.box;
  d.periodic = h.periodic;
  d.dim = D;
  return d;
}


/* A short run without snapshots or progress lines. */
inline RunConfig quiet_config(double t_end) {
  RunConfig c;
  c.time_end = t_end;
  c.dt_max = t_end;
  c.dt_min = 1e-12;
  c.write_snapshots = false;
  c.quiet = true;
  return c;
}

/* A jittered periodic lattice with random velocities, energies and masses. */
inline io::ParticleSet random_box(io::SimHeader &hd, unsigned seed) {
  const int n = D == 3 ? 10 : D == 2 ? 30 : 120;
  io::ParticleSet p = lattice(n, 1., 1., 1., 0.5, seed, hd);
  std::mt19937 rng(seed + 1);
  std::uniform_real_distribution<double> U(-1., 1.);
  for (size_t i = 0; i < p.size(); ++i) {
    for (int d = 0; d < D; ++d) p.v[i][d] = 0.5 * U(rng);
    p.u[i] = 1. + 0.5 * U(rng);
    p.m[i] *= 1. + 0.3 * U(rng);
  }
  return p;
}

/* A gas ball: a Plummer sphere (G = M = a = 1, truncated at 3 a) of cold
 * gas, n particles, h from the local density, open boundaries. */
inline io::ParticleSet gas_ball(int n, double u, io::SimHeader &hd) {
  const gravity::PlummerSphere ps = gravity::plummer_sphere(n, 1., 1., 1., 11, 3.);
  io::ParticleSet p;
  p.x = ps.x;
  p.v = ps.v;
  p.m = ps.m;
  for (int i = 0; i < n; ++i) {
    const double r2 = ps.x[i][0] * ps.x[i][0] + ps.x[i][1] * ps.x[i][1] + ps.x[i][2] * ps.x[i][2];
    const double rho = 3. / (4. * M_PI) * std::pow(1. + r2, -2.5);
    p.h.push_back(1.2348 * std::cbrt(p.m[i] / rho));
    p.u.push_back(u);
    p.id.push_back(i + 1);
    p.mat_id.push_back(0);
  }
  hd.periodic = false;
  hd.dimension = D;
  hd.box = {10., 10., 10.};
  return p;
}

}  // namespace eoskit::test

#endif /* EOSKIT_TESTS_SPH_TEST_UTIL_HPP */
