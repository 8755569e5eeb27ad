/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: self-gravity in the SPH driver (Gravity: keys, the KDK
 * scheme with gravity, conservation, Potentials in snapshots). */
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <random>
#include <string>
#include <vector>

#include "eos/error.hpp"
#include "eos/parameters.hpp"
#include "eos/units.hpp"
#include "gravity/gravity.hpp"
#include "gravity/plummer.hpp"
#include "sph/driver.hpp"
#include "sph_test_util.hpp"

namespace {

using namespace eoskit;
using namespace eoskit::test;
using sph::RunSummary;

const char *kGravity =
    "Gravity:\n"
    "  eta: 0.025\n"
    "  MAC: geometric\n"
    "  theta_cr: 0.6\n"
    "  max_physical_baryon_softening: 0.02\n";

sph::GravityConfig read_gravity(const std::string &text, std::vector<std::string> &w) {
  const Parameters p = Parameters::from_string(text, "gravity.yml");
  return sph::gravity_from_parameters(p, UnitSystem::from_parameters(p), w);
}

/* The message of the eoskit::Error that `f` throws ("" when none). */
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const Error &e) {
    return e.what();
  }
  return "";
}

RunConfig gravity_config(double t_end, double epsilon) {
  RunConfig c = quiet_config(t_end);
  c.sph.h_max = 5.;
  c.gravity.enabled = true;
  c.gravity.G = 1.;
  c.gravity.eta = 0.025;
  c.gravity.theta = 0.5;
  c.gravity.epsilon = epsilon;
  return c;
}

}  // namespace

TEST(SphGravity, ParametersAreReadAndChecked) {
  std::vector<std::string> w;
  const sph::GravityConfig g = read_gravity(kGravity, w);
  EXPECT_TRUE(g.enabled);
  EXPECT_EQ(g.eta, 0.025);
  EXPECT_EQ(g.theta, 0.6);
  EXPECT_EQ(g.epsilon, 0.02);
  /* No InternalUnitSystem: SI internal units. */
  EXPECT_NEAR(g.G, 6.67430e-11, 1e-20);
  EXPECT_TRUE(w.empty());

  /* Earth mass, Earth radius, second (SWIFT's planetary units): G M T^2 / R^3. */
  const std::string planetary =
      "InternalUnitSystem:\n  UnitMass_in_cgs: 5.9724e27\n  UnitLength_in_cgs: 6.371e8\n"
      "  UnitVelocity_in_cgs: 6.371e8\n  UnitCurrent_in_cgs: 1\n  UnitTemp_in_cgs: 1\n";
  const sph::GravityConfig gp = read_gravity(planetary + kGravity, w);
  EXPECT_NEAR(gp.G, 6.67430e-11 * 5.9724e24 / std::pow(6.371e6, 3), 1e-9 * gp.G);

  /* No section: no gravity. */
  EXPECT_FALSE(read_gravity("SPH:\n  CFL_condition: 0.2\n", w).enabled);

  /* adaptive / gadget: accepted with a warning; comoving keys: warned. */
  w.clear();
  std::string t = kGravity;
  t.replace(t.find("geometric"), 9, "adaptive");
  EXPECT_TRUE(read_gravity(t + "  epsilon_fmm: 0.001\n  comoving_baryon_softening: 0.1\n", w)
                  .enabled);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].find("geometric criterion"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("comoving_baryon_softening"), std::string::npos) << w[1];
}

TEST(SphGravity, BadKeysAreErrorsNamingTheKey) {
  std::vector<std::string> w;
  for (const char *key : {"eta", "MAC", "theta_cr", "max_physical_baryon_softening"}) {
    std::string t = kGravity;
    const size_t at = t.find(std::string("  ") + key + ":");
    t.erase(at, t.find('\n', at) + 1 - at);
    const std::string e = error_of([&] { read_gravity(t, w); });
    EXPECT_NE(e.find(std::string("Gravity:") + key), std::string::npos) << key << ": " << e;
  }
  struct Bad {
    const char *from, *to, *key;
  } bad[] = {{"0.02\n", "0\n", "max_physical_baryon_softening"},
             {"0.02\n", "-1\n", "max_physical_baryon_softening"},
             {"0.6\n", "1.0\n", "theta_cr"},
             {"0.6\n", "0\n", "theta_cr"},
             {"geometric", "tree", "MAC"},
             {"0.025", "0", "eta"}};
  for (const Bad &b : bad) {
    std::string t = kGravity;
    t.replace(t.find(b.from), std::string(b.from).size(), b.to);
    const std::string e = error_of([&] { read_gravity(t, w); });
    EXPECT_NE(e.find(std::string("Gravity:") + b.key), std::string::npos) << t << ": " << e;
    EXPECT_NE(e.find("gravity.yml:"), std::string::npos) << e;
  }
}

TEST(SphGravity, RunNeedsThreeDimensionsAndOpenBoundaries) {
  ensure_eos();
  io::SimHeader hd;
  io::ParticleSet p = random_box(hd, 3);
  RunConfig c = gravity_config(0.01, 0.01);
  const std::string e = error_of([&] { run(p, hd, c, std::cerr, nullptr); });
  if (D == 3)
    EXPECT_NE(e.find("open boundaries"), std::string::npos) << e;
  else
    EXPECT_NE(e.find("--with-hydro-dimension"), std::string::npos) << e;
}

TEST(SphGravity, MomentumIsConservedInAGasBallRun) {
  if (D != 3) GTEST_SKIP() << "self-gravity needs a 3D build";
  ensure_eos();
  io::SimHeader hd;
  io::ParticleSet p = gas_ball(600, 0.05, hd);
  Vec3 p0 = {0, 0, 0};
  double scale = 0.;
  for (size_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < 3; ++d) p0[d] += p.m[i] * p.v[i][d];
  RunConfig c = gravity_config(1.0, 0.05);
  const RunSummary s = run(p, hd, c, std::cerr, nullptr);
  EXPECT_GT(s.steps, 20);
  Vec3 p1 = {0, 0, 0};
  for (size_t i = 0; i < p.size(); ++i) {
    for (int d = 0; d < 3; ++d) p1[d] += p.m[i] * p.v[i][d];
    scale += p.m[i] * std::sqrt(p.v[i][0] * p.v[i][0] + p.v[i][1] * p.v[i][1] +
                                p.v[i][2] * p.v[i][2]);
  }
  /* The tree's forces are not exactly antisymmetric (multipoles): the
   * momentum drifts by the force error, not by round-off. */
  const double dp = std::sqrt((p1[0] - p0[0]) * (p1[0] - p0[0]) + (p1[1] - p0[1]) * (p1[1] - p0[1]) +
                              (p1[2] - p0[2]) * (p1[2] - p0[2]));
  std::printf("gas ball, 600 particles, t = 1 (%ld steps): |dP| / sum m|v| = %.2e\n", s.steps,
              dp / scale);
  /* Measured 1e-5 (doc/gravity.md). */
  EXPECT_LT(dp / scale, 1e-4);
}

TEST(SphGravity, EnergyIsConservedOverSeveralDynamicalTimes) {
  if (D != 3) GTEST_SKIP() << "self-gravity needs a 3D build";
#if defined(EOS_ISOTHERMAL_GAS)
  GTEST_SKIP() << "isothermal gas: u is not evolved, so the total energy is not conserved";
#endif
  ensure_eos();
  io::SimHeader hd;
  /* A Plummer sphere of cold gas (u << |W| / M ~ 0.3): t_dyn = sqrt(a^3 / G M) = 1. */
  io::ParticleSet p = gas_ball(500, 0.02, hd);
  RunConfig c = gravity_config(4.0, 0.05);
  std::vector<double> e_snap;
  c.write_snapshots = true;
  c.snapshot_delta = 1.0;
  const RunSummary s = run(p, hd, c, std::cerr, [&](const std::string &, const io::ParticleSet &q,
                                                    const io::SimHeader &) {
    ASSERT_EQ(q.phi.size(), q.size());
    double e = 0.;
    for (size_t i = 0; i < q.size(); ++i)
      e += q.m[i] * (0.5 * (q.v[i][0] * q.v[i][0] + q.v[i][1] * q.v[i][1] +
                            q.v[i][2] * q.v[i][2]) + q.u[i] + 0.5 * q.phi[i]);
    e_snap.push_back(e);
  });
  EXPECT_TRUE(s.gravity);
  EXPECT_EQ(e_snap.size(), 5u);
  double worst = 0.;
  for (double e : e_snap) worst = std::max(worst, std::fabs(e - e_snap[0]) / std::fabs(e_snap[0]));
  std::printf("Plummer gas sphere, 500 particles, 4 t_dyn (%ld steps): |dE/E| = %.2e at the end, "
              "%.2e worst at the snapshots\n", s.steps, s.energy_error, worst);
  /* Measured 2e-5 (doc/gravity.md). */
  EXPECT_LT(s.energy_error, 1e-3);
  EXPECT_LT(worst, 1e-3);
  EXPECT_LT(e_snap[0], 0.);
}

TEST(SphGravity, PotentialsMatchDirectSummation) {
  if (D != 3) GTEST_SKIP() << "self-gravity needs a 3D build";
  ensure_eos();
  io::SimHeader hd;
  io::ParticleSet p = gas_ball(400, 0.05, hd);
  RunConfig c = gravity_config(0.01, 0.05);
  c.write_snapshots = true;
  c.snapshot_delta = 0.01;
  int calls = 0;
  run(p, hd, c, std::cerr, [&](const std::string &, const io::ParticleSet &q,
                               const io::SimHeader &) {
    gravity::Settings g;
    g.G = 1.;
    g.epsilon = 0.05;
    const gravity::Result d = gravity::accelerations_direct(q.x, q.m, g);
    ASSERT_EQ(q.phi.size(), q.size());
    for (size_t i = 0; i < q.size(); ++i) EXPECT_NEAR(q.phi[i], d.phi[i], 1e-3 * std::fabs(d.phi[i]));
    ++calls;
  });
  EXPECT_EQ(calls, 2);
}

/* ---------------------------------------------------------------------- */

namespace {

/* The data lines of a statistics file, each as its numbers. */
std::vector<std::vector<double>> read_statistics(const std::string &path, int *header_lines) {
  std::ifstream in(path);
  std::vector<std::vector<double>> rows;
  std::string line;
  *header_lines = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '#') {
      ++*header_lines;
      continue;
    }
    std::istringstream s(line);
    std::vector<double> row;
    double x;
    while (s >> x) row.push_back(x);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST(SphStatistics, ParametersAreReadAndChecked) {
  const Parameters none = Parameters::from_string("SPH:\n  CFL_condition: 0.2\n", "s.yml");
  EXPECT_FALSE(sph::statistics_from_parameters(none).enabled);
  const Parameters p = Parameters::from_string(
      "Statistics:\n  delta_time: 0.5\n  time_first: 0.25\n  energy_file_name: energies\n",
      "s.yml");
  const sph::StatisticsConfig c = sph::statistics_from_parameters(p);
  EXPECT_TRUE(c.enabled);
  EXPECT_EQ(c.delta_time, 0.5);
  EXPECT_EQ(c.time_first, 0.25);
  EXPECT_EQ(c.file_name, "energies");
  const Parameters d = Parameters::from_string("Statistics:\n  delta_time: 1\n", "s.yml");
  EXPECT_EQ(sph::statistics_from_parameters(d).file_name, "statistics");
  for (const char *bad : {"Statistics:\n  time_first: 0\n", "Statistics:\n  delta_time: 0\n",
                          "Statistics:\n  delta_time: 1\n  energy_file_name: ''\n"}) {
    const Parameters b = Parameters::from_string(bad, "s.yml");
    const std::string e = error_of([&] { sph::statistics_from_parameters(b); });
    EXPECT_NE(e.find("s.yml"), std::string::npos) << bad << ": " << e;
    EXPECT_NE(e.find(std::string(bad).find("energy_file") != std::string::npos
                         ? "Statistics:energy_file_name"
                         : "Statistics:delta_time"),
              std::string::npos)
        << bad << ": " << e;
  }
}

/* The columns against sums computed here from the final particles; the
 * line times against Statistics:time_first + k delta_time. */
TEST(SphStatistics, ColumnsMatchTheParticles) {
  ensure_eos();
  TempDir dir;
  io::SimHeader hd;
  const bool grav = D == 3;
  io::ParticleSet p = grav ? gas_ball(300, 0.05, hd) : random_box(hd, 5);
  RunConfig c = grav ? gravity_config(0.5, 0.05) : quiet_config(0.05);
  const double t_end = c.time_end;
  c.statistics.enabled = true;
  c.statistics.time_first = 0.1 * t_end;
  c.statistics.delta_time = 0.3 * t_end;
  c.statistics.file_name = "energies";
  c.output_dir = dir.path();
  /* A last line at t_end: dt_max lands a step there and the final state is
   * what the last line describes. */
  c.dt_max = 0.01 * t_end;
  const RunSummary s = run(p, hd, c, std::cerr, nullptr);
  int header = 0;
  const auto rows = read_statistics(dir.file("energies.txt"), &header);
  EXPECT_GT(header, 30);
  /* Lines at the first steps reaching 0.1, 0.4, 0.7, 1.0 t_end. */
  ASSERT_EQ(rows.size(), 4u);
  for (size_t k = 0; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), 16u);
    const double tk = c.statistics.time_first + (double)k * c.statistics.delta_time;
    EXPECT_GE(rows[k][1], tk * (1 - 1e-12)) << k;
    EXPECT_LT(rows[k][1], tk + c.dt_max * (1 + 1e-9)) << k;
  }
  const std::vector<double> &last = rows.back();
  EXPECT_EQ(last[0], (double)s.steps);
  EXPECT_DOUBLE_EQ(last[1], t_end);
  double M = 0., ek = 0., ei = 0., ep = 0.;
  double com[3] = {0, 0, 0}, mom[3] = {0, 0, 0}, L[3] = {0, 0, 0};
  std::vector<double> phi(p.size(), 0.);
  if (grav) {
    gravity::Settings g;
    g.G = 1.;
    g.epsilon = 0.05;
    phi = gravity::accelerations_direct(p.x, p.m, g).phi;
  }
  for (size_t i = 0; i < p.size(); ++i) {
    const auto &x = p.x[i];
    const auto &v = p.v[i];
    const double m = p.m[i];
    M += m;
    ek += 0.5 * m * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    ei += m * p.u[i];
    ep += 0.5 * m * phi[i];
    for (int d = 0; d < 3; ++d) {
      com[d] += m * x[d] / 1.;
      mom[d] += m * v[d];
    }
    L[0] += m * (x[1] * v[2] - x[2] * v[1]);
    L[1] += m * (x[2] * v[0] - x[0] * v[2]);
    L[2] += m * (x[0] * v[1] - x[1] * v[0]);
  }
  const double escale = ek + ei + std::fabs(ep);
  EXPECT_NEAR(last[2], M, 1e-12 * M);
  EXPECT_NEAR(last[3], ek, 1e-12 * escale);
  EXPECT_NEAR(last[4], ei, 1e-12 * escale);
  /* The tree's potential against direct summation. */
  EXPECT_NEAR(last[5], ep, grav ? 1e-3 * std::fabs(ep) : 0.);
  if (grav) {
    EXPECT_LT(last[5], 0.);
  }
  EXPECT_NEAR(last[6], last[3] + last[4] + last[5], 1e-12 * escale);
  double pscale = 0., lscale = 0.;
  for (size_t i = 0; i < p.size(); ++i) {
    const double sp = std::sqrt(p.v[i][0] * p.v[i][0] + p.v[i][1] * p.v[i][1] + p.v[i][2] * p.v[i][2]);
    const double r = std::sqrt(p.x[i][0] * p.x[i][0] + p.x[i][1] * p.x[i][1] + p.x[i][2] * p.x[i][2]);
    pscale += p.m[i] * sp;
    lscale += p.m[i] * sp * r;
  }
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(last[7 + d], com[d] / M, 1e-12 * (1. + std::fabs(com[d] / M))) << d;
    EXPECT_NEAR(last[10 + d], mom[d], 1e-12 * pscale) << d;
    EXPECT_NEAR(last[13 + d], L[d], 1e-12 * lscale) << d;
  }
  /* A folder that cannot be made: an error naming the file. */
  c.output_dir = dir.file("energies.txt");
  io::ParticleSet q = grav ? gas_ball(300, 0.05, hd) : random_box(hd, 5);
  const std::string e = error_of([&] { run(q, hd, c, std::cerr, nullptr); });
  EXPECT_NE(e.find("energies.txt"), std::string::npos) << e;
}
