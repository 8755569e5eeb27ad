/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit planets: profiles against analytic solutions (constant density,
 * Lane-Emden polytropes), the solve modes, bad input, particles, the impact
 * orbit and the C entry points. */
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>
#include <sstream>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "eos.h"
#include "eos/error.hpp"
#include "planet/eos_relation.hpp"
#include "planet/impact.hpp"
#include "planet/particles.hpp"
#include "planet/planet.h"
#include "planet/profile.hpp"
#include "test_util.hpp"

using namespace eoskit::planet;
using eoskit::Error;

namespace {

/* P = K rho^gamma (gamma = 1 + 1/n), exact in double. */
class Polytrope : public Relation {
 public:
  Polytrope(double K, double gamma) : K_(K), g_(gamma) {}
  double anchor(double P, double) override { return density(P, 0.); }
  double pressure(double rho) const override { return K_ * std::pow(rho, g_); }
  double density(double P, double) const override { return std::pow(P / K_, 1. / g_); }
  void state(double rho, double &T, double &u, double &s) const override {
    T = K_ * std::pow(rho, g_ - 1.);
    u = T / (g_ - 1.);
    s = 0.;
  }
  int material_id() const override { return 0; }
  std::string describe() const override { return "polytrope"; }

 private:
  double K_, g_;
};

/* An incompressible layer. */
class ConstantDensity : public Relation {
 public:
  explicit ConstantDensity(double rho, int id = 1) : rho_(rho), id_(id) {}
  double anchor(double, double) override { return rho_; }
  double pressure(double rho) const override { return rho >= rho_ ? INFINITY : 0.; }
  double density(double, double) const override { return rho_; }
  void state(double, double &T, double &u, double &s) const override { T = u = s = 1.; }
  int material_id() const override { return id_; }
  std::string describe() const override { return "rho = " + std::to_string(rho_); }

 private:
  double rho_;
  int id_;
};

/* Lane-Emden theta(xi) for index n at increasing xi (GSL rk8pd, 1e-14, from
 * the series at xi = 1e-4). */
std::vector<double> lane_emden(double n, const std::vector<double> &xi) {
  struct P {
    double n;
  } par{n};
  auto f = [](double x, const double y[], double dy[], void *p) -> int {
    const double nn = static_cast<P *>(p)->n;
    dy[0] = y[1];
    dy[1] = -std::pow(std::max(y[0], 0.), nn) - 2. * y[1] / x;
    return GSL_SUCCESS;
  };
  gsl_odeiv2_system sys{f, nullptr, 2, &par};
  gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-8, 1e-14, 0.);
  double x = 1e-4;
  double y[2] = {1. - x * x / 6. + n * std::pow(x, 4) / 120., -x / 3. + n * std::pow(x, 3) / 30.};
  std::vector<double> out;
  for (double xv : xi) {
    if (xv <= x) {
      out.push_back(1. - xv * xv / 6. + n * std::pow(xv, 4) / 120.);
      continue;
    }
    gsl_odeiv2_driver_apply(d, &x, xv, y);
    out.push_back(y[0]);
  }
  gsl_odeiv2_driver_free(d);
  return out;
}

ProfileSpec one_layer(std::shared_ptr<Relation> r, double M, double P_s) {
  ProfileSpec s;
  s.layers.push_back({r, 0., 0.});
  s.mass = M;
  s.surface_pressure = P_s;
  s.surface_temperature = 1.;
  s.tolerance = 1e-12;
  s.relation_step = 0.;
  return s;
}

/* make_profile(s) throws `status` with every one of `parts` in its message. */
void expect_error(const ProfileSpec &s, int status, const std::vector<std::string> &parts) {
  try {
    make_profile(s);
    ADD_FAILURE() << "no error";
  } catch (const Error &e) {
    const std::string m = e.what();
    EXPECT_EQ(e.status(), status) << m;
    for (const auto &p : parts) EXPECT_NE(m.find(p), std::string::npos) << p << " in " << m;
  }
}

/* Two incompressible layers (rho_core at the centre), P_s = 1e5 Pa. */
ProfileSpec two_constant(double rho_core, double rho_mantle, double M, double R) {
  ProfileSpec s;
  s.layers = {{std::make_shared<ConstantDensity>(rho_core), 0., 0.},
              {std::make_shared<ConstantDensity>(rho_mantle), 0., 0.}};
  s.mass = M;
  s.radius = R;
  s.surface_pressure = 1e5;
  s.surface_temperature = 1.;
  s.tolerance = 1e-12;
  s.relation_step = 0.;
  return s;
}

/* Max |(rho / rho_c)^(1/n) - theta_LE(r / a)| over the rows. */
double lane_emden_error(const Profile &p, double n, double K) {
  const double a = std::sqrt((n + 1.) * K * std::pow(p.rho_c, 1. / n - 1.) / (4. * pi * newton_G));
  std::vector<double> xi;
  for (double r : p.r) xi.push_back(r / a);
  const std::vector<double> th = lane_emden(n, xi);
  double e = 0.;
  for (size_t i = 0; i < p.r.size(); ++i)
    e = std::max(e, std::fabs(std::pow(p.rho[i] / p.rho_c, 1. / n) - th[i]));
  return e;
}

}  // namespace

TEST(PlanetProfile, ConstantDensityPressureIsExact) {
  const double rho = 5000., M = 6e24, P_s = 1e5;
  const Profile p = make_profile(one_layer(std::make_shared<ConstantDensity>(rho), M, P_s));
  const double R = std::cbrt(3. * M / (4. * pi * rho));
  EXPECT_LT(std::fabs(p.radius / R - 1.), 1e-11);
  double worst = 0.;
  for (size_t i = 0; i < p.r.size(); ++i) {
    const double Rp = p.radius; /* R itself is checked above */
    const double want = P_s + (2. * pi / 3.) * newton_G * rho * rho * (Rp * Rp - p.r[i] * p.r[i]);
    worst = std::max(worst, std::fabs(p.P[i] / want - 1.));
    EXPECT_LT(std::fabs(p.m[i] - (4. / 3.) * pi * rho * std::pow(p.r[i], 3)), 1e-10 * M);
  }
  EXPECT_LT(worst, 1e-10);
  EXPECT_LT(std::fabs(p.moment_of_inertia - 0.4), 1e-10);
  std::printf("measured: constant density: |R/R_exact - 1| = %.1e, max |P/P_exact - 1| = %.1e, "
              "|I/(M R^2) - 0.4| = %.1e\n",
              std::fabs(p.radius / R - 1.), worst, std::fabs(p.moment_of_inertia - 0.4));
}

TEST(PlanetProfile, PolytropeN1MatchesSinXOverX) {
  /* n = 1: theta = sin(xi) / xi, a = sqrt(K / (2 pi G)) for every rho_c. */
  const double K = 4e4, M = 1e24, a = std::sqrt(K / (2. * pi * newton_G));
  const double rho_c_guess = M / (4. * pi * pi * a * a * a), P_s = 1e-12 * K * rho_c_guess * rho_c_guess;
  for (double step : {0., 5e-4}) {
    ProfileSpec s = one_layer(std::make_shared<Polytrope>(K, 2.), M, P_s);
    s.relation_step = step;
    const Profile p = make_profile(s);
    double worst = 0.;
    for (size_t i = 0; i < p.r.size(); ++i) {
      const double x = p.r[i] / a, th = x > 0. ? std::sin(x) / x : 1.;
      worst = std::max(worst, std::fabs(p.rho[i] / p.rho_c - th));
    }
    EXPECT_LT(worst, 1e-8) << "relation_step " << step;
    /* R: sin(xi_s) / xi_s = rho_s / rho_c; M = 4 pi a^3 rho_c (sin xi - xi cos xi). */
    const double xs = p.radius / a, th_s = std::sqrt(P_s / K) / p.rho_c;
    EXPECT_LT(std::fabs(std::sin(xs) / xs - th_s), 1e-9) << "relation_step " << step;
    const double dM =
        std::fabs(4. * pi * a * a * a * p.rho_c * (std::sin(xs) - xs * std::cos(xs)) / M - 1.);
    EXPECT_LT(dM, 1e-9);
    std::printf("measured: n = 1 (relation_step %g): max |rho/rho_c - sin(xi)/xi| = %.1e, "
                "|theta(R/a) - theta_s| = %.1e, |M(R)/M - 1| = %.1e\n",
                step, worst, std::fabs(std::sin(xs) / xs - th_s), dM);
  }
}

TEST(PlanetProfile, PolytropeN1MassGivenRadius) {
  const double K = 4e4, a = std::sqrt(K / (2. * pi * newton_G)), P_s = 1e3;
  ProfileSpec s = one_layer(std::make_shared<Polytrope>(K, 2.), 0., P_s);
  const double xs = 0.999 * pi;
  s.radius = xs * a;
  const Profile p = make_profile(s);
  const double rho_c = std::sqrt(P_s / K) / (std::sin(xs) / xs);
  const double M = 4. * pi * a * a * a * rho_c * (std::sin(xs) - xs * std::cos(xs));
  EXPECT_LT(std::fabs(p.mass / M - 1.), 1e-9);
  EXPECT_LT(std::fabs(p.rho_c / rho_c - 1.), 1e-9);
}

TEST(PlanetProfile, PolytropeN32MatchesLaneEmdenTo1e8) {
  const double K = 3e6, M = 1e24;
  ProfileSpec s = one_layer(std::make_shared<Polytrope>(K, 5. / 3.), M, 1.);
  for (double step : {0., 5e-4}) {
    s.relation_step = step;
    const Profile p = make_profile(s);
    const double e = lane_emden_error(p, 1.5, K);
    EXPECT_LT(e, 1e-8) << "relation_step " << step;
    std::printf("measured: n = 3/2 (relation_step %g): max |theta - theta_LE| = %.1e\n", step, e);
  }
}

TEST(PlanetProfile, TwoConstantLayersFindTheCoreRadius) {
  const double r1 = 9000., r2 = 3000., R = 6e6, R1 = 3e6;
  const double M = (4. * pi / 3.) * (r1 * std::pow(R1, 3) + r2 * (std::pow(R, 3) - std::pow(R1, 3)));
  const ProfileSpec s = two_constant(r1, r2, M, R);
  const Profile p = make_profile(s);
  EXPECT_LT(std::fabs(p.layer_radius[0] / R1 - 1.), 1e-10);
  std::printf("measured: two constant layers: |R_1/R_1,exact - 1| = %.1e\n",
              std::fabs(p.layer_radius[0] / R1 - 1.));
  /* P in the mantle: P_s + G rho2 (4 pi / 3) [(rho1 - rho2) R1^3 (1/r - 1/R) + rho2 (R^2 - r^2) / 2] */
  for (size_t i = 0; i < p.r.size(); ++i)
    if (p.layer[i] == 1) {
      const double r = p.r[i];
      const double want = 1e5 + newton_G * r2 * (4. * pi / 3.) *
                                    ((r1 - r2) * std::pow(R1, 3) * (1. / r - 1. / R) +
                                     r2 * (R * R - r * r) / 2.);
      EXPECT_LT(std::fabs(p.P[i] / want - 1.), 1e-10) << "r = " << r;
    }
  /* Given the layer masses instead: R and R_1 follow. */
  ProfileSpec m = s;
  m.mass = m.radius = 0.;
  m.layers[0].mass = (4. * pi / 3.) * r1 * std::pow(R1, 3);
  m.layers[1].mass = M - m.layers[0].mass;
  const Profile q = make_profile(m);
  EXPECT_LT(std::fabs(q.radius / R - 1.), 1e-10);
  EXPECT_LT(std::fabs(q.layer_radius[0] / R1 - 1.), 1e-10);
}

TEST(PlanetProfile, ThreeLayersFromMassRadiusAndMomentOfInertia) {
  const double rho[3] = {9000., 5000., 1500.}, R = 6e6, R1 = 2e6, R2 = 4.5e6;
  const double Rs[3] = {R1, R2, R};
  double M = 0., I = 0., below = 0.;
  for (int k = 0; k < 3; ++k) {
    M += (4. * pi / 3.) * rho[k] * (std::pow(Rs[k], 3) - std::pow(below, 3));
    I += (8. * pi / 15.) * rho[k] * (std::pow(Rs[k], 5) - std::pow(below, 5));
    below = Rs[k];
  }
  ProfileSpec s;
  for (double r : rho) s.layers.push_back({std::make_shared<ConstantDensity>(r), 0., 0.});
  s.mass = M;
  s.radius = R;
  s.moment_of_inertia = I / (M * R * R);
  s.surface_pressure = 1e5;
  s.surface_temperature = 1.;
  s.tolerance = 1e-12;
  s.relation_step = 0.;
  const Profile p = make_profile(s);
  EXPECT_LT(std::fabs(p.layer_radius[0] / R1 - 1.), 1e-7);
  EXPECT_LT(std::fabs(p.layer_radius[1] / R2 - 1.), 1e-7);
  std::printf("measured: three layers from M, R, I: |R_1/R_1,exact - 1| = %.1e, "
              "|R_2/R_2,exact - 1| = %.1e (%ld integrations)\n",
              std::fabs(p.layer_radius[0] / R1 - 1.), std::fabs(p.layer_radius[1] / R2 - 1.),
              p.integrations);
  EXPECT_LT(std::fabs(p.moment_of_inertia - s.moment_of_inertia), 1e-10);
  /* The outer boundary alone, given R_1. */
  ProfileSpec t = s;
  t.moment_of_inertia = 0.;
  t.layers[0].radius = R1;
  EXPECT_LT(std::fabs(make_profile(t).layer_radius[1] / R2 - 1.), 1e-10);
}

TEST(PlanetProfile, BadSpecsSayWhatIsMissing) {
  auto rel = std::make_shared<ConstantDensity>(3000.);
  ProfileSpec s = one_layer(rel, 6e24, 1e5);
  s.radius = 6e6; /* M and R: nothing left to solve */
  expect_error(s, EOS_EINVAL, {"over-determined"});
  s.mass = s.radius = 0.;
  expect_error(s, EOS_EINVAL, {"2 unknowns (R, M)"});
  expect_error(one_layer(rel, 6e24, -1.), EOS_EINVAL, {"surface pressure"});
  s = one_layer(rel, 6e24, 1e5);
  s.moment_of_inertia = 0.3;
  expect_error(s, EOS_EINVAL, {"moment_of_inertia_factor is used only"});
}

TEST(PlanetProfile, UnreachableMassNamesTheRange) {
  /* A mantle of 3000 and a core of 9000 kg/m^3 in R = 6e6 m hold between
   * 2.7e24 and 8.1e24 kg; 9e24 kg cannot be reached. */
  expect_error(two_constant(9000., 3000., 9e24, 6e6), EOS_EDOM,
               {"no profile reaches", "holds between 2.71", "and 8.14", "layer 1 (rho = 9000"});
}

TEST(PlanetProfile, InvertedLayersAreRefused) {
  expect_error(two_constant(3000., 9000., 5e24, 6e6), EOS_EDOM,
               {"layer 1 (rho = 3000", "is less dense", "densest first"});
}

TEST(PlanetParticles, EqualMassesCountsAndDensity) {
  const double rho1 = 9000., rho2 = 3000., R = 6e6, R1 = 3e6;
  ProfileSpec s;
  s.layers = {{std::make_shared<ConstantDensity>(rho1, 10), R1, 0.},
              {std::make_shared<ConstantDensity>(rho2, 20), 0., 0.}};
  s.radius = R;
  s.surface_pressure = 1e5;
  s.surface_temperature = 1.;
  s.relation_step = 0.;
  const Profile p = make_profile(s);
  ParticleOptions o;
  o.number = 20000;
  o.seed = 7;
  const Particles a = place_particles(p, o);
  ASSERT_EQ(a.size(), o.number);
  const double mp = p.mass / (double)o.number;
  size_t in_core = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.m[i], mp);
    const double r = std::sqrt(a.x[i][0] * a.x[i][0] + a.x[i][1] * a.x[i][1] + a.x[i][2] * a.x[i][2]);
    EXPECT_LE(r, R);
    EXPECT_EQ(a.mat_id[i], a.layer[i] == 0 ? 10 : 20);
    EXPECT_EQ(a.layer[i] == 0, r < R1) << "r = " << r;
    in_core += a.layer[i] == 0;
    EXPECT_LT(std::fabs(a.h[i] - o.eta * std::cbrt(mp / a.rho[i])), 1e-9 * a.h[i]);
  }
  EXPECT_EQ(in_core, (size_t)std::llround(p.layer_mass[0] / mp));
  /* The same seed gives the same particles. */
  const Particles b = place_particles(p, o);
  EXPECT_EQ(a.x, b.x);
  /* SPH density of the interior particles: within 3 % (median) of the profile. */
  const auto d = density_error(p, a.x, a.m, a.h, o.eta);
  ASSERT_EQ(d.size(), 2u);
  for (const auto &e : d) {
    std::printf("measured: constant-density layer %zu, N = %zu: interior SPH density median %.2e, "
                "p95 %.2e, bias %+.2e\n",
                e.layer + 1, o.number, e.interior_median, e.interior_p95, e.interior_bias);
    EXPECT_GT(e.interior_count, 1000u);
    EXPECT_LT(e.interior_median, 0.03) << "layer " << e.layer;
    EXPECT_LT(e.interior_p95, 0.05) << "layer " << e.layer;
  }
}

TEST(PlanetImpact, OrbitConservesEnergyAndAngularMomentum) {
  ImpactGeometry g;
  g.M_t = 0.887 * 5.9724e24;
  g.M_i = 0.133 * 5.9724e24;
  g.R_t = 0.96 * 6.371e6;
  g.R_i = 0.57 * 6.371e6;
  const double mu = newton_G * (g.M_t + g.M_i), r_c = g.R_t + g.R_i;
  const double v_esc = std::sqrt(2. * mu / r_c);
  for (double b : {0., 0.3, std::sin(pi / 4.), 0.99})
    for (double vc : {0.8, 1.0, 1.5}) {
      g.b = b;
      g.v_contact = vc * v_esc;
      g.separation = vc < 1. ? 1.5 * r_c : 4. * 6.371e6;
      const ImpactOrbit o = impact_orbit(g);
      const auto &x = o.position, &v = o.velocity;
      const double r = std::hypot(x[0], x[1], x[2]), v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
      EXPECT_LT(std::fabs(r / g.separation - 1.), 1e-12);
      const double eps = 0.5 * g.v_contact * g.v_contact - mu / r_c;
      EXPECT_LT(std::fabs((0.5 * v2 - mu / r) - eps), 1e-10 * mu / r_c);
      const double h = x[0] * v[1] - x[1] * v[0];
      EXPECT_LT(std::fabs(h - b * r_c * g.v_contact), 1e-9 * r_c * g.v_contact + 1e-6);
      /* Integrate the two-body motion for time_to_contact: the impactor
       * arrives at (sqrt(1 - b^2) r_c, b r_c) moving along -x. */
      struct P {
        double mu;
      } par{mu};
      auto f = [](double, const double y[], double dy[], void *pp) -> int {
        const double m = static_cast<P *>(pp)->mu;
        const double rr = std::hypot(y[0], y[1]), a = -m / (rr * rr * rr);
        dy[0] = y[2];
        dy[1] = y[3];
        dy[2] = a * y[0];
        dy[3] = a * y[1];
        return GSL_SUCCESS;
      };
      gsl_odeiv2_system sys{f, nullptr, 4, &par};
      gsl_odeiv2_driver *d =
          gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1., 1e-13, 1e-13);
      double t = 0., y[4] = {x[0], x[1], v[0], v[1]};
      ASSERT_EQ(gsl_odeiv2_driver_apply(d, &t, o.time_to_contact, y), GSL_SUCCESS);
      gsl_odeiv2_driver_free(d);
      EXPECT_LT(std::fabs(y[0] - std::sqrt(1. - b * b) * r_c), 1e-6 * r_c) << b << " " << vc;
      EXPECT_LT(std::fabs(y[1] - b * r_c), 1e-6 * r_c) << b << " " << vc;
      EXPECT_LT(std::fabs(y[2] + g.v_contact), 1e-6 * g.v_contact) << b << " " << vc;
      EXPECT_LT(std::fabs(y[3]), 1e-6 * g.v_contact) << b << " " << vc;
    }
  g.b = 0.5;
  g.v_contact = 0.5 * v_esc;
  g.separation = 100. * r_c; /* beyond the apoapsis */
  EXPECT_THROW(impact_orbit(g), Error);
  g.separation = 0.5 * r_c;
  EXPECT_THROW(impact_orbit(g), Error);
}

/* ---- Through the planetary EoS ---------------------------------------- */

class PlanetEos : public ::testing::Test {
 protected:
  void SetUp() override {
    const int ids[] = {0, 100, 101};
    eos_init_options o{};
    o.material_ids = ids;
    o.num_material_ids = 3;
    ASSERT_EQ(eos_init_with_options(&o), EOS_SUCCESS);
  }
  void TearDown() override { eos_clean(); }
  static ProfileSpec earth(double tol, double step) {
    ProfileSpec s;
    const TRho t = parse_T_rho("power=2", "test");
    s.layers = {{std::make_shared<EosRelation>(100, t, "layer 1"), 0., 0.},
                {std::make_shared<EosRelation>(101, t, "layer 2"), 0., 0.}};
    s.mass = 5.9724e24;
    s.radius = 6.371e6;
    s.surface_pressure = 1e5;
    s.surface_temperature = 500.;
    s.tolerance = tol;
    s.relation_step = step;
    return s;
  }
};

TEST_F(PlanetEos, IdealGasAdiabatIsLaneEmdenN32) {
  /* Material 0 (gamma 5/3) along an adiabat: P = K rho^(5/3); the float
   * kernels resolve rho to ~1e-7. */
  ProfileSpec s;
  s.layers = {{std::make_shared<EosRelation>(0, parse_T_rho("adiabatic", "t"), "layer 1"), 0., 0.}};
  s.mass = 1e22;
  s.surface_pressure = 1.;
  s.surface_temperature = 20.;
  const Profile p = make_profile(s);
  const double K = p.P_c / std::pow(p.rho_c, 5. / 3.);
  const double e = lane_emden_error(p, 1.5, K);
  EXPECT_LT(e, 2e-5);
  std::printf("measured: ideal gas (MaterialID 0) adiabat: max |theta - theta_LE(3/2)| = %.1e\n",
              e);
}

TEST_F(PlanetEos, TillotsonEarthConverges) {
  const Profile a = make_profile(earth(1e-7, 5e-4)), b = make_profile(earth(1e-9, 5e-4));
  EXPECT_LT(std::fabs(a.layer_radius[0] / b.layer_radius[0] - 1.), 1e-7);
  EXPECT_LT(std::fabs(a.P_c / b.P_c - 1.), 2e-6);
  EXPECT_LT(std::fabs(a.T_c / b.T_c - 1.), 2e-6);
  /* The interpolated rho(P) against the EoS's own root search. */
  const Profile c = make_profile(earth(1e-8, 0.));
  EXPECT_LT(std::fabs(c.layer_radius[0] / b.layer_radius[0] - 1.), 1e-7);
  EXPECT_LT(std::fabs(c.P_c / b.P_c - 1.), 2e-6);
  /* Hydrostatic: dP/dr = -G m rho / r^2 between rows (central difference). */
  for (size_t i = 1; i + 1 < b.r.size(); ++i) {
    if (b.layer[i - 1] != b.layer[i + 1] || b.r[i] < 0.05 * b.radius) continue;
    const double dPdr = (b.P[i + 1] - b.P[i - 1]) / (b.r[i + 1] - b.r[i - 1]);
    const double want = -newton_G * b.m[i] * b.rho[i] / (b.r[i] * b.r[i]);
    EXPECT_LT(std::fabs(dPdr / want - 1.), 1e-3) << "r = " << b.r[i];
  }
  /* T continuous at the boundary, rho jumps. */
  for (size_t i = 1; i < b.r.size(); ++i)
    if (b.layer[i] != b.layer[i - 1]) {
      EXPECT_EQ(b.r[i], b.r[i - 1]);
      EXPECT_LT(std::fabs(b.T[i] / b.T[i - 1] - 1.), 1e-5);
      EXPECT_LT(std::fabs(b.P[i] / b.P[i - 1] - 1.), 1e-12);
      EXPECT_GT(b.rho[i - 1], 1.5 * b.rho[i]);
    }
}

TEST_F(PlanetEos, RelationOutsideTheMaterialIsRefused) {
  /* Tillotson entropies are isentropes labelled by T_0 in [1e-3, 1e9] K:
   * s = -1e5 J/K/kg is not one of them. */
  ProfileSpec s = earth(1e-8, 5e-4);
  s.layers[1].relation =
      std::make_shared<EosRelation>(101, parse_T_rho("entropy=-1e5", "t"), "layer 2");
  expect_error(s, EOS_EDOM,
               {"layer 2 (MaterialID 101, Tillotson granite", "cannot follow this T-rho relation",
                "outside what the material represents"});
  EXPECT_THROW(parse_T_rho("power", "t"), Error);
  EXPECT_THROW(parse_T_rho("polytrope=1", "t"), Error);
  EXPECT_THROW(EosRelation(300, parse_T_rho("adiabatic", "t"), "layer 1"), Error); /* not loaded */
}

TEST_F(PlanetEos, CEntryPoints) {
  eos_planet_spec s{};
  s.num_layers = 2;
  s.layer[0] = {100, eos_planet_power, 2., 0., 0., 0.};
  s.layer[1] = {101, eos_planet_power, 2., 0., 0., 0.};
  s.surface_pressure = 1e5;
  s.surface_temperature = 500.;
  s.mass = 5.9724e24;
  s.radius = 6.371e6;
  eos_planet_profile p{};
  ASSERT_EQ(eos_planet_profile_make(&s, &p), EOS_SUCCESS);
  const Profile q = make_profile(earth(1e-8, ProfileSpec{}.relation_step));
  EXPECT_EQ(p.num_points, q.r.size());
  EXPECT_EQ(p.layer_radius[0], q.layer_radius[0]);
  EXPECT_EQ(p.P_c, q.P_c);
  eos_planet_particles a{};
  ASSERT_EQ(eos_planet_particles_make(&p, 5000, 3, 0., &a), EOS_SUCCESS);
  EXPECT_EQ(a.num, 5000u);
  EXPECT_EQ(a.m[0], p.mass / 5000.);
  eos_planet_particles_free(&a);
  eos_planet_profile_free(&p);
  EXPECT_EQ(p.r, nullptr);
  /* Errors come back as codes with the message. */
  eos_error_handler_t *old = eos_set_error_handler(nullptr);
  s.layer[0].mat_id = 101;
  s.layer[1].mat_id = 100;
  EXPECT_EQ(eos_planet_profile_make(&s, &p), EOS_EDOM);
  EXPECT_NE(std::string(eos_last_error_message()).find("less dense"), std::string::npos);
  s.num_layers = 4;
  EXPECT_EQ(eos_planet_profile_make(&s, &p), EOS_EINVAL);
  double x[3], v[3], t;
  EXPECT_EQ(eos_planet_impact_orbit(1e24, 1e23, 6e6, 3e6, 2., 1e4, 2e7, x, v, &t), EOS_EINVAL);
  EXPECT_EQ(eos_planet_impact_orbit(1e24, 1e23, 6e6, 3e6, 0.5, 1e4, 2e7, x, v, &t), EOS_SUCCESS);
  eos_set_error_handler(old);
}
