/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: the SPH driver (kernels, neighbours, density, forces,
 * conservation, Sod shock tube, NaN detection). */
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <vector>

#include "cli/sph_command.hpp"
#include "eos/error.hpp"
#include "eos/functions.hpp"
#include "eos/parameters.hpp"
#include "equation_of_state.h"
#include "sph/driver.hpp"
#include "sph/hydro.hpp"
#include "sph/kernel.hpp"
#include "sph/neighbours.hpp"
#include "sph/scenes.hpp"
#include "sph_test_util.hpp"

using namespace eoskit;
using namespace eoskit::sph;
using namespace eoskit::test;

namespace {

constexpr double pi = 3.14159265358979323846;

/* Exact Riemann solver (Toro, ch. 4) for an ideal gas at rest on both sides:
 * the star pressure and velocity, the densities either side of the contact and
 * the right shock speed (the right wave of Sod is a shock). */
struct StarState {
  double p, u, rho_L, rho_R, shock_speed;
};
StarState exact_sod_star(double g, double rho_L, double P_L, double rho_R, double P_R) {
  auto fK = [g](double p, double rho, double P, double &df) {
    const double c = std::sqrt(g * P / rho);
    if (p > P) {
      const double A = 2. / ((g + 1.) * rho), B = (g - 1.) / (g + 1.) * P;
      const double s = std::sqrt(A / (p + B));
      df = s * (1. - 0.5 * (p - P) / (p + B));
      return (p - P) * s;
    }
    const double e = (g - 1.) / (2. * g);
    df = 1. / (rho * c) * std::pow(p / P, -(g + 1.) / (2. * g));
    return 2. * c / (g - 1.) * (std::pow(p / P, e) - 1.);
  };
  double p = 0.5 * (P_L + P_R);
  for (int it = 0; it < 100; ++it) {
    double dL, dR;
    const double F = fK(p, rho_L, P_L, dL) + fK(p, rho_R, P_R, dR);
    const double pn = std::max(1e-12, p - F / (dL + dR));
    if (std::fabs(pn - p) < 1e-14 * p) {
      p = pn;
      break;
    }
    p = pn;
  }
  double dL, dR;
  const double fl = fK(p, rho_L, P_L, dL), fr = fK(p, rho_R, P_R, dR);
  StarState s;
  s.p = p;
  s.u = 0.5 * (fr - fl);
  s.rho_L = rho_L * std::pow(p / P_L, 1. / g);
  const double q = (g - 1.) / (g + 1.);
  s.rho_R = rho_R * (p / P_R + q) / (q * p / P_R + 1.);
  const double c_R = std::sqrt(g * P_R / rho_R);
  s.shock_speed = c_R * std::sqrt((g + 1.) / (2. * g) * p / P_R + (g - 1.) / (2. * g));
  return s;
}


}  // namespace

/* ---------------------------------------------------------------------- */

TEST(SphKernel, NormalisedInEveryDimension) {
  for (KernelType t : {KernelType::wendland_c2, KernelType::cubic_spline})
    for (int d = 1; d <= 3; ++d) {
      const Kernel k(t, d);
      const int n = 20000;
      const double H = k.gamma(); /* h = 1 */
      double sum = 0.;
      for (int s = 0; s < n; ++s) {
        const double r = (s + 0.5) * H / n;
        const double area = d == 1 ? 2. : d == 2 ? 2. * pi * r : 4. * pi * r * r;
        sum += k.value(r) * area * H / n;
      }
      EXPECT_NEAR(sum, 1., 1e-6) << k.name() << " in " << d << "D";
      EXPECT_EQ(k.value(H), 0.);
      EXPECT_GT(k.root(), 0.);
    }
}

TEST(SphKernel, DerivativeMatchesFiniteDifference) {
  for (KernelType t : {KernelType::wendland_c2, KernelType::cubic_spline})
    for (int d = 1; d <= 3; ++d) {
      const Kernel k(t, d);
      for (double x = 0.02; x < 0.99; x += 0.0173) {
        const double u = x * k.gamma(), e = 1e-6;
        double w, dw;
        k.deval(u, w, dw);
        const double fd = (k.value(u + e) - k.value(u - e)) / (2. * e);
        EXPECT_NEAR(dw, fd, 1e-6 * std::max(1., std::fabs(fd))) << k.name() << " " << d
                                                                << "D u = " << u;
      }
    }
}

TEST(SphKernel, SwiftKernelGammas) {
  EXPECT_NEAR(Kernel(KernelType::wendland_c2, 3).gamma(), 1.936492, 1e-6);
  EXPECT_NEAR(Kernel(KernelType::wendland_c2, 2).gamma(), 1.897367, 1e-6);
  EXPECT_NEAR(Kernel(KernelType::cubic_spline, 3).gamma(), 1.825742, 1e-6);
  EXPECT_NEAR(Kernel(KernelType::cubic_spline, 1).gamma(), 1.732051, 1e-6);
  /* gamma = H / (2 sigma), sigma^2 = <r^2> / d: check the definition. */
  for (KernelType t : {KernelType::wendland_c2, KernelType::cubic_spline})
    for (int d = 1; d <= 3; ++d) {
      const Kernel k(t, d);
      const int n = 20000;
      double m0 = 0., m2 = 0.;
      for (int s = 0; s < n; ++s) {
        const double r = (s + 0.5) / n * k.gamma();
        const double area = d == 1 ? 2. : d == 2 ? 2. * pi * r : 4. * pi * r * r;
        m0 += k.value(r) * area;
        m2 += k.value(r) * area * r * r;
      }
      EXPECT_NEAR(1. / (2. * std::sqrt(m2 / m0 / d)), 1., 1e-5) << k.name() << " " << d;
    }
}

/* ---------------------------------------------------------------------- */

namespace {
void check_neighbours(bool periodic, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0., 1.);
  const size_t N = 1500;
  Domain dom;
  dom.dim = D;
  dom.periodic = periodic;
  dom.box = {1., D >= 2 ? 0.7 : 1., D >= 3 ? 1.3 : 1.};
  std::vector<Vec3> x(N);
  for (auto &p : x)
    for (int d = 0; d < 3; ++d) p[d] = d < D ? U(rng) * dom.box[d] : 0.;
  CellGrid g;
  g.build(x, dom, 0.05);
  for (size_t q = 0; q < 60; ++q) {
    const Vec3 xi = x[(q * 37) % N];
    /* Up to just below half the 0.7 box: some ranges need 15 of its 14 cells. */
    const double R = 0.03 + 0.319 * U(rng);
    std::set<size_t> found;
    g.for_each_within(xi, R, [&](size_t j, const double *dx, double r2) {
      EXPECT_TRUE(found.insert(j).second) << "duplicate neighbour " << j;
      EXPECT_NEAR(r2, dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2], 1e-15);
    });
    std::set<size_t> brute;
    for (size_t j = 0; j < N; ++j) {
      double r2 = 0.;
      for (int d = 0; d < D; ++d) {
        double s = xi[d] - x[j][d];
        if (periodic) s -= dom.box[d] * std::round(s / dom.box[d]);
        r2 += s * s;
      }
      if (r2 < R * R) brute.insert(j);
    }
    EXPECT_EQ(found, brute) << (periodic ? "periodic" : "open") << " query " << q;
    /* collect_within: the same entries in the same order, minus the skipped
     * one, with the same separations. */
    NeighbourList list;
    const size_t skip = (q * 37) % N;
    size_t skip_entry = N;
    for (size_t e = 0; e < N; ++e)
      if (g.order()[e] == skip) skip_entry = e;
    g.collect_within(xi, R, skip_entry, list);
    std::vector<size_t> visited;
    std::vector<std::array<double, 4>> seps;
    g.for_each_entry_within(xi, R, [&](size_t e, const double *dx, double r2) {
      if (e == skip_entry) return;
      visited.push_back(e);
      seps.push_back({dx[0], dx[1], dx[2], r2});
    });
    ASSERT_EQ(list.n, visited.size()) << "query " << q;
    for (size_t n = 0; n < list.n; ++n) {
      ASSERT_EQ(list.e[n], visited[n]);
      EXPECT_EQ(list.dx[n], seps[n][0]);
      EXPECT_EQ(list.dy[n], seps[n][1]);
      EXPECT_EQ(list.dz[n], seps[n][2]);
      EXPECT_EQ(list.r2[n], seps[n][3]);
    }
  }
}
}  // namespace

TEST(SphNeighbours, EqualBruteForcePeriodic) { check_neighbours(true, 11); }

/* A periodic box thinner than one cell in y: every query takes the
 * minimum-image path there. */
TEST(SphNeighbours, ThinPeriodicBoxMatchesBruteForce) {
  if (D < 2) GTEST_SKIP() << "needs 2D or 3D";
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0., 1.);
  Domain dom;
  dom.dim = D;
  dom.periodic = true;
  dom.box = {1., 0.04, D >= 3 ? 0.5 : 1.};
  std::vector<Vec3> x(800);
  for (auto &p : x)
    for (int d = 0; d < 3; ++d) p[d] = d < D ? U(rng) * dom.box[d] : 0.;
  CellGrid g;
  g.build(x, dom, 0.05);
  for (size_t q = 0; q < 40; ++q) {
    const Vec3 xi = x[q * 13];
    const double R = 0.0199 * (0.2 + 0.8 * U(rng));
    NeighbourList list;
    g.collect_within(xi, R, x.size(), list);
    std::set<size_t> found, brute;
    for (size_t n = 0; n < list.n; ++n) found.insert(g.order()[list.e[n]]);
    for (size_t j = 0; j < x.size(); ++j) {
      double r2 = 0.;
      for (int d = 0; d < D; ++d) {
        double s = xi[d] - x[j][d];
        s -= dom.box[d] * std::round(s / dom.box[d]);
        r2 += s * s;
      }
      if (r2 < R * R) brute.insert(j);
    }
    EXPECT_EQ(found, brute) << "query " << q;
  }
}

/* The driver's compile-time kernels give the run-time kernel's values. */
TEST(SphKernel, FixedKernelsMatchTheRunTimeKernel) {
  auto check = [](auto k) {
    using K = decltype(k);
    const Kernel rt(K::type, K::dim);
    EXPECT_EQ(K::gamma, rt.gamma());
    for (double u = 0.; u < 1.2 * K::gamma; u += 0.0137) {
      double w, dw, w2, dw2, w3, dw3;
      rt.deval(u, w, dw);
      K::deval(u, w2, dw2);
      K::deval_x(u * K::inv_gamma, w3, dw3);
      EXPECT_EQ(w, w2) << rt.name() << " " << K::dim << "D u = " << u;
      EXPECT_EQ(dw, dw2) << rt.name() << " " << K::dim << "D u = " << u;
      EXPECT_NEAR(w3, w, 1e-14 * rt.root()) << rt.name() << " " << K::dim << "D u = " << u;
      EXPECT_NEAR(dw3, dw, 1e-13 * rt.root()) << rt.name() << " " << K::dim << "D u = " << u;
    }
  };
  for (KernelType t : {KernelType::wendland_c2, KernelType::cubic_spline})
    for (int d = 1; d <= 3; ++d) with_fixed_kernel(t, d, check);
}
TEST(SphNeighbours, EqualBruteForceOpen) { check_neighbours(false, 12); }

/* ---------------------------------------------------------------------- */

TEST(SphDensity, UniformLatticeGivesInputDensity) {
  ensure_eos();
  for (KernelType t : {KernelType::wendland_c2, KernelType::cubic_spline}) {
    io::SimHeader hd;
    const int n = D == 3 ? 14 : D == 2 ? 40 : 200;
    io::ParticleSet p = lattice(n, 1., 2.5, 1., 0., 1, hd);
    /* At the default eta (57 neighbours in 3D) the lattice sum is biased
     * high by the self contribution (Wendland C2 ~2%, cubic spline ~0.4% in
     * 3D; Dehnen & Aly 2012): test the quadrature at eta = 2, where it is
     * accurate, so that a wrong kernel, h solve or search shows. */
    SphSettings s;
    s.kernel = t;
    s.eta = D == 1 ? 3.0 : 2.0;
    for (double &h : p.h) h *= s.eta / 1.2348;
    Hydro hydro(s, domain_of(hd));
    HydroFields f;
    hydro.density(p.x, p.v, p.m, p.h, p.id, f);
    double worst = 0.;
    for (size_t i = 0; i < p.size(); ++i) worst = std::max(worst, std::fabs(f.rho[i] / 2.5 - 1.));
    EXPECT_LT(worst, 1e-3) << kernel_key(t);
  }
}

TEST(SphDensity, SmoothingLengthReachesEtaTarget) {
  ensure_eos();
  io::SimHeader hd;
  const int n = D == 3 ? 12 : D == 2 ? 40 : 200;
  io::ParticleSet p = lattice(n, 1., 1., 1., 0.6, 3, hd);
  for (size_t i = 0; i < p.size(); ++i) p.h[i] *= (i % 3 == 0) ? 2.5 : 0.5; /* bad guesses */
  SphSettings s;
  Hydro hydro(s, domain_of(hd));
  HydroFields f;
  hydro.density(p.x, p.v, p.m, p.h, p.id, f);
  for (size_t i = 0; i < p.size(); ++i) {
    const double target = s.eta * std::pow(p.m[i] / f.rho[i], 1. / D);
    ASSERT_LT(std::fabs(p.h[i] / target - 1.), 10. * s.h_tolerance) << "particle " << i;
    /* rho is the sum at the returned h. */
    double rho = p.m[i] * hydro.kernel().root() / std::pow(p.h[i], D);
    for (size_t j = 0; j < p.size(); ++j) {
      if (j == i) continue;
      double dx[3];
      hydro.grid().separation(p.x[i], p.x[j], dx);
      const double r = std::sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]);
      rho += p.m[j] * hydro.kernel().value(r / p.h[i]) / std::pow(p.h[i], D);
    }
    ASSERT_NEAR(f.rho[i], rho, 1e-10 * rho);
  }
  EXPECT_LE(hydro.max_h_iterations_used(), s.max_h_iterations);
}

TEST(SphDensity, HMaxCeilingIsRespected) {
  ensure_eos();
  io::SimHeader hd;
  const int n = D == 3 ? 8 : D == 2 ? 20 : 60;
  io::ParticleSet p = lattice(n, 1., 1., 1., 0.3, 5, hd);
  SphSettings s;
  s.h_max = 0.8 / n; /* below the eta target 1.2348 / n */
  Hydro hydro(s, domain_of(hd));
  HydroFields f;
  hydro.density(p.x, p.v, p.m, p.h, p.id, f);
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_LE(p.h[i], s.h_max);
    EXPECT_DOUBLE_EQ(f.f[i], 1.); /* grad-h ignored at the ceiling */
  }
}

/* ---------------------------------------------------------------------- */


TEST(SphForces, MomentumConservedToRoundOff) {
  ensure_eos();
  io::SimHeader hd;
  io::ParticleSet p = random_box(hd, 21);
  Hydro hydro(SphSettings{}, domain_of(hd));
  HydroFields f;
  hydro.density(p.x, p.v, p.m, p.h, p.id, f);
  hydro.equation_of_state(p.u, p.mat_id, p.h, f);
  hydro.forces(p.x, p.v, p.m, p.h, f);
  double tot[3] = {0., 0., 0.}, scale = 0.;
  for (size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      tot[d] += p.m[i] * f.a[i][d];
      scale += p.m[i] * std::fabs(f.a[i][d]);
    }
  ASSERT_GT(scale, 0.);
  for (int d = 0; d < 3; ++d) EXPECT_LT(std::fabs(tot[d]) / scale, 1e-13) << "axis " << d;

  /* And over a short run. */
  double p0[3] = {0., 0., 0.}, p1[3] = {0., 0., 0.}, ps = 0.;
  for (size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < 3; ++d) {
      p0[d] += p.m[i] * p.v[i][d];
      ps += p.m[i] * std::fabs(p.v[i][d]);
    }
  RunConfig c = quiet_config(0.05);
  const RunSummary s = run(p, hd, c, std::cerr, nullptr);
  EXPECT_GT(s.steps, 3);
  for (size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < 3; ++d) p1[d] += p.m[i] * p.v[i][d];
  for (int d = 0; d < 3; ++d) EXPECT_LT(std::fabs(p1[d] - p0[d]) / ps, 1e-12) << "axis " << d;
}

/* A dense clump (a lattice of n_c^D in [0, 0.3)^D) in a sparse lattice of
 * n_s^D filling the rest of the unit box, equal masses, random velocities:
 * the sparse particles' h is several times the clump's. */
io::ParticleSet clump_in_sparse_box(bool periodic, io::SimHeader &hd) {
  const int n_c = D == 3 ? 10 : D == 2 ? 30 : 100, n_s = D == 3 ? 7 : D == 2 ? 12 : 20;
  io::SimHeader hc, hs;
  io::ParticleSet c = lattice(n_c, 0.3, 1., 1., 0.3, 5, hc);
  const io::ParticleSet s = lattice(n_s, 1., 1., 1., 0.3, 6, hs);
  for (size_t i = 0; i < s.size(); ++i) {
    bool inside = true;
    for (int d = 0; d < D; ++d) inside = inside && s.x[i][d] < 0.3;
    if (inside) continue;
    c.x.push_back(s.x[i]);
    c.h.push_back(s.h[i]);
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1., 1.);
  const size_t N = c.x.size();
  c.v.assign(N, {0., 0., 0.});
  c.m.assign(N, 1. / (double)N);
  c.u.assign(N, 1.);
  c.mat_id.assign(N, 0);
  c.id.resize(N);
  for (size_t i = 0; i < N; ++i) {
    for (int d = 0; d < D; ++d) c.v[i][d] = 0.3 * U(rng);
    c.u[i] = 1. + 0.5 * U(rng);
    c.id[i] = (long long)i + 1;
  }
  hd = hs;
  hd.periodic = periodic;
  return c;
}

/* Long particles (h > long_h_ratio x the median) are searched in their own
 * grid instead of widening their neighbours' force search: the same pairs,
 * so the same forces as the wide search (to round-off: the sums run in
 * another order), and momentum is still conserved. */
TEST(SphForces, LongParticlesGiveTheForcesOfTheWideSearch) {
  ensure_eos();
  const double saved = long_h_ratio;
  for (bool periodic : {true, false}) {
    io::SimHeader hd;
    const io::ParticleSet p0 = clump_in_sparse_box(periodic, hd);
    HydroFields f[2];
    size_t n_long[2];
    for (int pass = 0; pass < 2; ++pass) {
      long_h_ratio = pass == 0 ? saved : std::numeric_limits<double>::infinity();
      io::ParticleSet p = p0;
      Hydro hydro(SphSettings{}, domain_of(hd));
      hydro.density(p.x, p.v, p.m, p.h, p.id, f[pass]);
      hydro.equation_of_state(p.u, p.mat_id, p.h, f[pass]);
      hydro.forces(p.x, p.v, p.m, p.h, f[pass]);
      n_long[pass] = hydro.num_long();
    }
    long_h_ratio = saved;
    EXPECT_GT(n_long[0], 10u) << "periodic " << periodic;
    EXPECT_EQ(n_long[1], 0u);
    const size_t N = p0.size();
    double sa = 0., su = 0., sh = 0., mom[3] = {0., 0., 0.}, ms = 0.;
    for (size_t i = 0; i < N; ++i) {
      for (int d = 0; d < 3; ++d) {
        sa = std::max(sa, std::fabs(f[1].a[i][d]));
        mom[d] += p0.m[i] * f[0].a[i][d];
        ms += p0.m[i] * std::fabs(f[0].a[i][d]);
      }
      su = std::max(su, std::fabs(f[1].du_dt[i]));
      sh = std::max(sh, std::fabs(f[1].h_dt[i]));
    }
    for (size_t i = 0; i < N; ++i) {
      for (int d = 0; d < 3; ++d)
        ASSERT_NEAR(f[0].a[i][d], f[1].a[i][d], 1e-12 * sa) << "particle " << i << " axis " << d;
      ASSERT_NEAR(f[0].du_dt[i], f[1].du_dt[i], 1e-12 * su) << "particle " << i;
      ASSERT_NEAR(f[0].h_dt[i], f[1].h_dt[i], 1e-12 * sh) << "particle " << i;
      ASSERT_EQ(f[0].v_sig[i], f[1].v_sig[i]) << "particle " << i;
    }
    for (int d = 0; d < 3; ++d) EXPECT_LT(std::fabs(mom[d]) / ms, 1e-13) << "axis " << d;
  }
}

TEST(SphForces, EnergyConservedInShortRun) {
  ensure_eos();
#if defined(EOS_ISOTHERMAL_GAS)
  GTEST_SKIP() << "isothermal gas: u is not evolved, so kinetic + internal is not conserved";
#endif
  io::SimHeader hd;
  io::ParticleSet p = random_box(hd, 31);
  RunConfig c = quiet_config(0.05);
  const RunSummary s = run(p, hd, c, std::cerr, nullptr);
  EXPECT_GT(s.steps, 5);
  EXPECT_LT(s.energy_error, 1e-3) << "E " << s.energy_begin << " -> " << s.energy_end;
}

/* ---------------------------------------------------------------------- */

TEST(SphSod, PlateauMatchesExactSolution) {
  ensure_eos();
#if defined(EOS_ISOTHERMAL_GAS)
  GTEST_SKIP() << "the Sod shock tube needs an adiabatic gas (this build is isothermal)";
#endif
  const double g = hydro_gamma_d;
  const StarState star = exact_sod_star(g, 1., 1., 0.125, 0.1);
#if defined(HYDRO_GAMMA_5_3)
  EXPECT_NEAR(star.p, 0.2939, 2e-4); /* the known gamma = 5/3 value */
#elif defined(HYDRO_GAMMA_7_5)
  EXPECT_NEAR(star.p, 0.30313, 1e-5);
  EXPECT_NEAR(star.u, 0.92745, 1e-5);
#endif
  Scene sc = D == 1 ? make_sod_scene(400, 0, 1) : make_sod_scene(48, 12, D);
  RunConfig c = quiet_config(sc.time_end);
  const RunSummary s = run(sc.particles, sc.header, c, std::cerr, nullptr);
  ASSERT_NEAR(s.time_end, 0.2, 1e-12);
  const double t = s.time_end;
  const double x_contact = 1. + star.u * t, x_shock = 1. + star.shock_speed * t;
  /* Stay a few smoothing lengths (of the shocked gas) away from both. */
  const double h_star = 1.2348 * std::pow(sc.particles.m.back() / star.rho_R, 1. / D);
  const double margin = 0.5 * h_star * Kernel().gamma();
  ASSERT_LT(x_contact + margin, x_shock - margin)
      << "p* " << star.p << " u* " << star.u << " rho*_R " << star.rho_R << " S " << star.shock_speed;
  double sum = 0., worst = 0.;
  int n = 0;
  for (size_t i = 0; i < sc.particles.size(); ++i) {
    const double x = sc.particles.x[i][0];
    if (x > x_contact + margin && x < x_shock - margin) {
      sum += sc.particles.rho[i];
      worst = std::max(worst, std::fabs(sc.particles.rho[i] / star.rho_R - 1.));
      ++n;
    }
  }
  ASSERT_GT(n, 0);
  const double mean = sum / n;
  EXPECT_LT(std::fabs(mean / star.rho_R - 1.), 0.05)
      << "plateau " << mean << " vs exact rho*_R = " << star.rho_R << " (" << n
      << " particles)";
  EXPECT_LT(worst, D == 1 ? 0.10 : 0.25); /* 2D/3D: perturbed lattice noise */
  std::printf("[sod] %dD, %zu particles, %ld steps, %.2f s: plateau rho = %.4f, exact %.4f "
              "(%.2f%%), worst %.2f%%, energy error %.2e\n",
              D, sc.particles.size(), s.steps, s.wall_seconds, mean, star.rho_R,
              100. * (mean / star.rho_R - 1.), 100. * worst, s.energy_error);
}
TEST(SphDriver, ParametersAreReadAndChecked) {
  const Parameters ok = Parameters::from_string(
      "SPH:\n  resolution_eta: 1.3\n  CFL_condition: 0.2\n  kernel: cubic_spline\n"
      "  viscosity_alpha: 0.8\nTimeIntegration:\n  time_end: 1.5\n  dt_max: 0.01\n"
      "Snapshots:\n  basename: out\n  delta_time: 0.5\n  subdir: snaps\n",
      "ok.yml");
  const RunConfig c = run_config_from_parameters(ok, RunConfig{});
  EXPECT_EQ(c.sph.kernel, KernelType::cubic_spline);
  EXPECT_DOUBLE_EQ(c.sph.eta, 1.3);
  EXPECT_DOUBLE_EQ(c.sph.cfl, 0.2);
  EXPECT_DOUBLE_EQ(c.sph.alpha, 0.8);
  EXPECT_DOUBLE_EQ(c.sph.h_tolerance, 1e-4);
  EXPECT_DOUBLE_EQ(c.time_end, 1.5);
  EXPECT_DOUBLE_EQ(c.dt_max, 0.01);
  EXPECT_EQ(c.snapshot_basename, "out");
  EXPECT_NE(c.snapshot_dir.find("snaps"), std::string::npos);

  const Parameters bad_kernel =
      Parameters::from_string("SPH:\n  kernel: quintic\nTimeIntegration:\n  time_end: 1\n",
                              "bad.yml");
  try {
    run_config_from_parameters(bad_kernel, RunConfig{});
    FAIL();
  } catch (const Error &e) {
    EXPECT_NE(std::string(e.what()).find("SPH:kernel"), std::string::npos) << e.what();
  }
  const Parameters bad_cfl = Parameters::from_string(
      "SPH:\n  CFL_condition: -1\nTimeIntegration:\n  time_end: 1\n", "bad.yml");
  EXPECT_THROW(run_config_from_parameters(bad_cfl, RunConfig{}), Error);
  const Parameters no_end = Parameters::from_string("SPH:\n  CFL_condition: 0.1\n", "x.yml");
  EXPECT_THROW(run_config_from_parameters(no_end, RunConfig{}), Error);

  /* SWIFT's planetary viscosity by default; eoskit's keys change it. */
  EXPECT_DOUBLE_EQ(c.sph.beta, 4.);
  EXPECT_TRUE(c.sph.visc_grad_h);
  const RunConfig old = run_config_from_parameters(
      Parameters::from_string("SPH:\n  viscosity_beta: 3\n  viscosity_grad_h: 0\n"
                              "TimeIntegration:\n  time_end: 1\n",
                              "old.yml"),
      RunConfig{});
  EXPECT_DOUBLE_EQ(old.sph.beta, 3.);
  EXPECT_FALSE(old.sph.visc_grad_h);
  for (const char *text : {"SPH:\n  viscosity_beta: -1\n", "SPH:\n  viscosity_beta: nan\n",
                           "SPH:\n  viscosity_grad_h: 2\n"}) {
    const Parameters bad =
        Parameters::from_string(std::string(text) + "TimeIntegration:\n  time_end: 1\n", "v.yml");
    try {
      run_config_from_parameters(bad, RunConfig{});
      FAIL() << text;
    } catch (const Error &e) {
      EXPECT_NE(std::string(e.what()).find("SPH:viscosity_"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("v.yml"), std::string::npos) << e.what();
    }
  }
}

TEST(SphDriver, ResultsDoNotDependOnTheThreadCount) {
  ensure_eos();
  const double saved_min = sph::omp_min_work;
  sph::omp_min_work = 0.; /* really use the threads on this small box */
  io::SimHeader h1, h2;
  io::ParticleSet a = random_box(h1, 51), b = random_box(h2, 51);
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  run(a, h1, quiet_config(0.01), std::cerr, nullptr);
  omp_set_num_threads(2);
  run(b, h2, quiet_config(0.01), std::cerr, nullptr);
  omp_set_num_threads(saved);
  sph::omp_min_work = saved_min;
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.x[i], b.x[i]) << i;
    ASSERT_EQ(a.u[i], b.u[i]) << i;
  }
}

TEST(SphCli, DemoRunsWithoutSnapshots) {
#if defined(EOS_ISOTHERMAL_GAS)
  std::ostringstream out, err;
  cli::SphCliOptions o;
  o.quiet = true;
  EXPECT_EQ(cli::run_sph("", o, out, err), 1);
  EXPECT_NE(err.str().find("isothermal"), std::string::npos) << err.str();
  GTEST_SKIP() << "the built-in demo needs an adiabatic gas";
#else
  std::ostringstream out, err;
  cli::SphCliOptions o;
  o.quiet = true;
  o.no_snapshots = true;
  o.demo_resolution = D == 1 ? 160 : 12;
  EXPECT_EQ(cli::run_sph("", o, out, err), 0) << err.str();
  EXPECT_NE(out.str().find("SPH run summary"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("particle-updates/s"), std::string::npos);
  EXPECT_NE(out.str().find("EoS time"), std::string::npos);
  ensure_eos(); /* run_sph cleans up its EoS */
#endif
}

TEST(SphCli, UnknownDemoIsAnErrorListingTheValidOnes) {
  std::ostringstream out, err;
  cli::SphCliOptions o;
  o.quiet = true;
  o.demo = "sedov";
  EXPECT_EQ(cli::run_sph("", o, out, err), 1);
  EXPECT_NE(err.str().find("unknown demo 'sedov' (--demo takes one of: sod;"), std::string::npos)
      << err.str();
  EXPECT_EQ(out.str(), "");
  o.demo = "sod";
  EXPECT_EQ(cli::run_sph("params.yml", o, out, err), 1);
  EXPECT_NE(err.str().find("give a parameter file or --demo sod, not both"), std::string::npos)
      << err.str();
  ensure_eos();
}

TEST(SphCli, DemoSodIsTheDefaultDemo) {
#if defined(EOS_ISOTHERMAL_GAS)
  GTEST_SKIP() << "the built-in demo needs an adiabatic gas";
#else
  /* --demo sod and no file at all run the same scene, bit for bit. */
  std::vector<std::string> summaries;
  for (const char *name : {"sod", ""}) {
    std::ostringstream out, err;
    cli::SphCliOptions o;
    o.quiet = true;
    o.no_snapshots = true;
    o.demo = name;
    o.demo_resolution = D == 1 ? 80 : 8;
    ASSERT_EQ(cli::run_sph("", o, out, err), 0) << err.str();
    EXPECT_NE(out.str().find("built-in demo 'sod' (Sod shock tube)"), std::string::npos)
        << out.str();
    const std::string s = out.str();
    summaries.push_back(s.substr(s.find("energy conservation")));
    summaries.back() = summaries.back().substr(0, summaries.back().find('\n'));
  }
  EXPECT_EQ(summaries[0], summaries[1]);
  ensure_eos();
#endif
}

TEST(SphCli, MissingParameterFileIsAnError) {
  std::ostringstream out, err;
  EXPECT_EQ(cli::run_sph("/nonexistent/params.yml", cli::SphCliOptions{}, out, err), 1);
  EXPECT_NE(err.str().find("/nonexistent/params.yml"), std::string::npos) << err.str();
  ensure_eos();
}

/* Every snapshot carries each particle's out-of-table flags, and the run
 * summary counts the states outside each material's table (granite below
 * Tillotson's rho_min in the planetary build; none for a gas). */
TEST(SphDriver, OutOfTableStatesAreFlaggedAndCounted) {
  eos_clean();
#if defined(EOS_PLANETARY)
  const int ids[] = {0, 101};
  ASSERT_EQ(test::init_from_yaml("EoS: {}\n", ids, 2), EOS_SUCCESS) << eos_last_error_message();
  const int granite = 101;
#else
  ensure_eos();
  const int granite = 0;
#endif
  io::SimHeader hd;
  io::ParticleSet p = lattice(6, 1., 0.5, 1e6, 0., 1, hd); /* rho = 0.5: below 1 kg/m^3 */
  for (size_t i = 0; i < p.size(); i += 2) p.mat_id[i] = granite;
  RunConfig c = quiet_config(1e-7);
  c.write_snapshots = true;
  c.snapshot_delta = c.time_end;
  std::vector<std::vector<int>> flags;
  const RunSummary s = run(p, hd, c, std::cerr,
                           [&](const std::string &, const io::ParticleSet &q,
                               const io::SimHeader &) { flags.push_back(q.table_flags); });
  ASSERT_EQ(flags.size(), 2u);
  for (const auto &f : flags) {
    ASSERT_EQ(f.size(), p.size());
    for (size_t i = 0; i < p.size(); ++i)
      EXPECT_EQ(f[i], p.mat_id[i] == 101 ? (int)eos_table_density_low : 0) << "particle " << i;
  }
  std::ostringstream out;
  print_summary(out, s);
#if defined(EOS_PLANETARY)
  const long n = (long)p.size() / 2 * 3; /* 2 snapshots and the end */
  EXPECT_EQ(s.out_of_table.outside(), n);
  EXPECT_NE(out.str().find("material 101 (Tillotson granite): " + std::to_string(n) + " of " +
                           std::to_string(n) + " states outside its table (density below " +
                           std::to_string(n) + ", above 0; u below 0, above 0)"),
            std::string::npos)
      << out.str();
#else
  EXPECT_EQ(s.out_of_table.outside(), 0);
  EXPECT_NE(out.str().find("outside the tables  : none"), std::string::npos) << out.str();
#endif
  eos_clean();
}
