/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: self-gravity (src/gravity): the octree against direct
 * summation, the softening kernel, conservation and the error paths. */
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "eos/error.hpp"
#include "gravity/gravity.hpp"
#include "gravity/plummer.hpp"

namespace {

using eoskit::gravity::Vec3;
namespace grav = eoskit::gravity;

double norm(const Vec3 &v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, size_t(p * (v.size() - 1) + 0.5))];
}

}  // namespace

TEST(Gravity, TreeMatchesDirectSummation) {
  const grav::PlummerSphere ps = grav::plummer_sphere(4000, 1., 1., 1., 7);
  const std::vector<Vec3> &x = ps.x;
  const std::vector<double> &m = ps.m;
  grav::Settings s;
  s.G = 1;
  s.epsilon = 0.01;
  s.theta = 0.5;
  const grav::Result tree = grav::accelerations(x, m, s);
  const grav::Result direct = grav::accelerations_direct(x, m, s);
  std::vector<double> err(x.size()), perr(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    Vec3 d;
    for (int k = 0; k < 3; ++k) d[k] = tree.a[i][k] - direct.a[i][k];
    err[i] = norm(d) / norm(direct.a[i]);
    perr[i] = std::fabs(tree.phi[i] - direct.phi[i]) / std::fabs(direct.phi[i]);
  }
  const double p50 = percentile(err, 0.5), p99 = percentile(err, 0.99);
  std::printf("theta 0.5: force error median %.2e, p99 %.2e, max %.2e; potential p99 %.2e; "
              "%ld multipole + %ld pair interactions (direct: %ld)\n",
              p50, p99, percentile(err, 1.), percentile(perr, 0.99), tree.multipole_interactions,
              tree.pair_interactions, direct.pair_interactions);
  /* Bounds with a margin over the measured figures (doc/gravity.md); the
   * target of issue 14 is p99 < 1e-2. */
  EXPECT_LT(p99, 5e-3);
  EXPECT_LT(p50, 1e-3);
  EXPECT_LT(percentile(perr, 0.99), 5e-4);
  EXPECT_LT(tree.multipole_interactions + tree.pair_interactions,
            0.3 * direct.pair_interactions);
  /* A smaller opening angle is more accurate. */
  s.theta = 0.3;
  const grav::Result fine = grav::accelerations(x, m, s);
  for (size_t i = 0; i < x.size(); ++i) {
    Vec3 d;
    for (int k = 0; k < 3; ++k) d[k] = fine.a[i][k] - direct.a[i][k];
    err[i] = norm(d) / norm(direct.a[i]);
  }
  EXPECT_LT(percentile(err, 0.99), p99);
}

TEST(Gravity, SofteningIsSwiftsWendlandC2) {
  /* Two particles: Newtonian at r >= H = 3 epsilon, softened inside, with
   * W_a(1) = 1 and W_phi(1) = -1 so that both are continuous at H. */
  grav::Settings s;
  s.G = 2;
  s.epsilon = 0.1;
  const double H = 0.3;
  for (double r : {0.05, 0.15, 0.299999, 0.3, 0.5, 3.}) {
    const std::vector<Vec3> x = {{0, 0, 0}, {r, 0, 0}};
    const std::vector<double> m = {1.5, 0.5};
    const grav::Result res = grav::accelerations(x, m, s);
    double a_want, phi_want;
    if (r >= H) {
      a_want = s.G * 0.5 / (r * r);
      phi_want = -s.G * 0.5 / r;
    } else {
      const double u = r / H;
      const double wa = 21 * std::pow(u, 5) - 90 * std::pow(u, 4) + 140 * std::pow(u, 3) -
                        84 * u * u + 14;
      const double wp = 3 * std::pow(u, 7) - 15 * std::pow(u, 6) + 28 * std::pow(u, 5) -
                        21 * std::pow(u, 4) + 7 * u * u - 3;
      a_want = s.G * 0.5 * r * wa / (H * H * H);
      phi_want = s.G * 0.5 * wp / H;
    }
    EXPECT_NEAR(res.a[0][0], a_want, 1e-12 * std::fabs(a_want)) << r;
    EXPECT_NEAR(res.phi[0], phi_want, 1e-12 * std::fabs(phi_want)) << r;
    /* Newton's third law for the pair. */
    EXPECT_NEAR(res.a[0][0] * m[0], -res.a[1][0] * m[1], 1e-12 * std::fabs(a_want)) << r;
  }
}

TEST(Gravity, MomentumAndUniformSphereEnergy) {
  /* A uniform sphere of radius 1, mass 1: W = -3/5 G M^2 / R up to the
   * discreteness and the softening. */
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-1., 1.);
  std::vector<Vec3> x;
  while (x.size() < 20000) {
    const Vec3 p = {U(rng), U(rng), U(rng)};
    if (norm(p) <= 1) x.push_back(p);
  }
  const std::vector<double> m(x.size(), 1. / x.size());
  grav::Settings s;
  s.G = 1;
  s.epsilon = 0.005;
  const grav::Result res = grav::accelerations(x, m, s);
  const double W = grav::potential_energy(m, res);
  EXPECT_NEAR(W, -0.6, 0.01) << W;
  Vec3 p{0, 0, 0};
  double scale = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    for (int k = 0; k < 3; ++k) p[k] += m[i] * res.a[i][k];
    scale += m[i] * norm(res.a[i]);
  }
  std::printf("uniform sphere: W = %.5f (-0.6 exact); |sum m a| / sum m |a| = %.2e\n", W,
              norm(p) / scale);
  EXPECT_LT(norm(p) / scale, 1e-4);
}

TEST(Gravity, CoincidentParticlesAndEmptySet) {
  grav::Settings s;
  s.G = 1;
  s.epsilon = 0.1;
  EXPECT_TRUE(grav::accelerations({}, {}, s).a.empty());
  /* 50 particles at one point: the tree stops subdividing; the softened
   * force between coincident particles is zero. */
  const std::vector<Vec3> x(50, Vec3{1, 2, 3});
  const std::vector<double> m(50, 1.);
  const grav::Result res = grav::accelerations(x, m, s);
  for (const Vec3 &a : res.a) EXPECT_EQ(norm(a), 0.);
  EXPECT_NEAR(res.phi[0], 49 * -3. / 0.3, 1e-9);
}

TEST(Gravity, BadSettingsAndParticlesAreErrors) {
  const std::vector<Vec3> x = {{0, 0, 0}, {1, 0, 0}};
  const std::vector<double> m = {1, 1};
  grav::Settings s;
  s.G = 1;
  s.epsilon = 0.1;
  auto status_of = [&](const std::vector<Vec3> &xx, const std::vector<double> &mm,
                       const grav::Settings &ss) {
    try {
      grav::accelerations(xx, mm, ss);
    } catch (const eoskit::Error &e) {
      return e.status();
    }
    return 0;
  };
  grav::Settings bad = s;
  bad.epsilon = 0;
  EXPECT_EQ(status_of(x, m, bad), EOS_EINVAL);
  bad = s;
  bad.theta = 1.2;
  EXPECT_EQ(status_of(x, m, bad), EOS_EINVAL);
  bad = s;
  bad.G = -1;
  EXPECT_EQ(status_of(x, m, bad), EOS_EINVAL);
  EXPECT_EQ(status_of({{0, 0, 0}, {NAN, 0, 0}}, m, s), EOS_EDOM);
  EXPECT_EQ(status_of(x, {1}, s), EOS_EINVAL);
}

TEST(Gravity, PlummerSphereIsInVirialEquilibrium) {
  /* 2 T + W = 0 and W = -3 pi G M^2 / (32 a) for the untruncated sphere
   * (the truncation at 20 a changes W by < 0.1 %). */
  const double G = 2., M = 3., a = 0.5;
  const grav::PlummerSphere ps = grav::plummer_sphere(20000, M, a, G, 11);
  grav::Settings s;
  s.G = G;
  s.epsilon = 1e-3 * a;
  const double W = grav::potential_energy(ps.m, grav::accelerations(ps.x, ps.m, s));
  double T = 0;
  for (size_t i = 0; i < ps.m.size(); ++i)
    T += 0.5 * ps.m[i] * (ps.v[i][0] * ps.v[i][0] + ps.v[i][1] * ps.v[i][1] + ps.v[i][2] * ps.v[i][2]);
  const double W_exact = -3 * M_PI * G * M * M / (32 * a);
  std::printf("Plummer: W = %.5f (exact %.5f), 2T/|W| = %.4f\n", W, W_exact, 2 * T / -W);
  EXPECT_NEAR(W / W_exact, 1., 0.02);
  EXPECT_NEAR(2 * T / -W, 1., 0.03);
}

TEST(Gravity, SwiftTimestepCriterion) {
  /* dt = sqrt(2 eta epsilon / |a|). */
  EXPECT_DOUBLE_EQ(grav::timestep({3, 4, 0}, 0.025, 0.2), std::sqrt(2 * 0.025 * 0.2 / 5));
  EXPECT_TRUE(std::isinf(grav::timestep({0, 0, 0}, 0.025, 0.2)));
}
