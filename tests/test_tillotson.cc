/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: the Tillotson family (MaterialIDs 100-104, 190-199).
 *
 *  - P(rho, u) against an independent double transcription of SWIFT's
 *    formula (every branch, the taper, the floor) and SWIFT's parameters;
 *  - the thermodynamic sound speed against central finite differences of
 *    that transcription on a dense grid (hybrid and taper included), with
 *    SWIFT's blended sound speed measured on the same grid for comparison;
 *  - the cold curve against an independent RK4 integration in long double;
 *  - every round trip, continuity, finite output for extreme input.
 * Custom parameter files (190-199) are in test_tillotson_custom.cc.
 * Internal units are cgs, so every SI conversion is a real factor. */
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "equation_of_state.h"
#include "test_util.hpp"

using eoskit::test::flt_eps;
using eoskit::test::rel_err;
using eoskit::test::TempFile;

namespace {

/* cgs internal units: rho [g/cm^3] = 1e-3 rho [kg/m^3], u [erg/g] = 1e4 u
 * [J/kg], P [Ba] = 10 P [Pa], C_V [erg/g/K] = 1e4 C_V [J/kg/K]. */
constexpr double rho_cgs = 1e-3, u_cgs = 1e4, P_cgs = 10.;

const char *units_yaml =
    "InternalUnitSystem:\n"
    "  UnitMass_in_cgs: 1\n  UnitLength_in_cgs: 1\n  UnitVelocity_in_cgs: 1\n"
    "  UnitCurrent_in_cgs: 1\n  UnitTemp_in_cgs: 1\n";

/* SWIFT's Tillotson parameters (SI), written out independently. */
struct Swift {
  int id;
  const char *name;
  double rho_0, a, b, A, B, u_0, u_iv, u_cv, alpha, beta, eta_min, eta_zero, P_min, C_V;
};
const Swift swift_materials[] = {
    {100, "iron", 7800., 0.5, 1.5, 1.28e11, 1.05e11, 9.5e6, 2.4e6, 8.67e6, 5., 5., 0., 0., 0.01,
     449.},
    {101, "granite", 2680., 0.5, 1.3, 1.8e10, 1.8e10, 1.6e7, 3.5e6, 1.8e7, 5., 5., 0., 0., 0.01,
     790.},
    {102, "water", 998., 0.7, 0.15, 2.18e9, 1.325e10, 7.0e6, 4.19e5, 2.69e6, 10., 5., 0.925,
     0.875, 0.01, 4186.},
    {103, "basalt", 2700., 0.5, 1.5, 2.67e10, 2.67e10, 4.87e8, 4.72e6, 1.82e7, 5., 5., 0., 0.,
     0.01, 790.},
    {104, "ice", 1293., 0.3, 0.1, 1.07e10, 6.5e10, 1.0e7, 7.73e5, 3.04e6, 10., 5., 0.925, 0.875,
     0., 2093.},
};

/* The parameters in internal units, read back from the loaded material so
 * that the formula (not float rounding of the parameters) is tested. */
struct Mat {
  double rho_0, a, b, A, B, u_0, u_iv, u_cv, alpha, beta, eta_min, eta_zero, P_min, C_V;
};
Mat mat_of(const Til_params &p) {
  return {p.rho_0, p.a,   p.b,    p.A,       p.B,        p.u_0,     p.u_iv,
          p.u_cv,  p.alpha, p.beta, p.eta_min, p.eta_zero, p.P_min, p.C_V};
}

/* SWIFT's P(rho, u), transcribed in T precision; raw (without the floor) on
 * request.  Term magnitudes go to *scale for the float error budget. */
template <class T>
T swift_P(const Mat &m, T rho, T u, bool floor = true, T *scale = nullptr) {
  const T eta = rho / m.rho_0, mu = eta - 1, nu = 1 / eta - 1;
  const T w = u / (m.u_0 * eta * eta) + 1;
  T Pc = (m.a + m.b / w) * rho * u + m.A * mu + m.B * mu * mu;
  T f = 1;
  if (eta < m.eta_zero)
    f = 0;
  else if (eta < m.eta_min)
    f = (eta - m.eta_zero) / (m.eta_min - m.eta_zero);
  Pc *= f;
  const T Eb = std::exp(-m.beta * nu), Ea = std::exp(-m.alpha * nu * nu);
  const T Pe = m.a * rho * u + (m.b * rho * u / w + m.A * mu * Eb) * Ea;
  T P, sc;
  const T sc_c = ((m.a + m.b) * rho * u + m.A * (1 + eta) + m.B * mu * mu) *
                 (1 + (f > 0 && f < 1 ? eta / (eta - m.eta_zero) : 0));
  const T sc_e = m.a * rho * u + (m.b * rho * u + m.A * std::fabs(mu) * Eb * (1 + m.beta * std::fabs(nu)) +
                                  m.A * eta) * Ea * (1 + m.alpha * nu * nu);
  if (1 < eta || u < m.u_iv) {
    P = Pc;
    sc = sc_c;
  } else if (eta < 1 && m.u_cv < u) {
    P = Pe;
    sc = sc_e;
  } else {
    P = ((u - m.u_iv) * Pe + (m.u_cv - u) * Pc) / (m.u_cv - m.u_iv);
    sc = (sc_c + sc_e) * (1 + u / (m.u_cv - m.u_iv));
  }
  if (scale) *scale = sc;
  if (floor && P < m.P_min) P = m.P_min;
  return P;
}

/* SWIFT's blended sound speed (for comparison only), double. */
double swift_cs(const Mat &m, double rho, double u) {
  const double eta = rho / m.rho_0, rho_inv = 1 / rho, eta_sq = eta * eta, mu = eta - 1,
               nu = 1 / eta - 1, w = u / (m.u_0 * eta_sq) + 1, w_inv = 1 / w,
               w_inv_sq = w_inv * w_inv, exp_beta = std::exp(-m.beta * nu),
               exp_alpha = std::exp(-m.alpha * nu * nu), r0i = 1 / m.rho_0;
  double Pc = (m.a + m.b * w_inv) * rho * u + m.A * mu + m.B * mu * mu;
  if (eta < m.eta_zero)
    Pc = 0;
  else if (eta < m.eta_min)
    Pc *= (eta - m.eta_zero) / (m.eta_min - m.eta_zero);
  const double c2c = Pc * rho_inv * (1 + m.a + m.b * w_inv) +
                     m.b * (w - 1) * w_inv_sq * (2 * u - Pc * rho_inv) +
                     rho_inv * (m.A + m.B * (eta_sq - 1));
  const double Pe = m.a * rho * u + (m.b * rho * u * w_inv + m.A * mu * exp_beta) * exp_alpha;
  const double c2e =
      Pe * rho_inv * (1 + m.a + m.b * w_inv * exp_alpha) +
      (m.b * rho * u * w_inv_sq / eta_sq *
           (rho_inv / m.u_0 * (2 * u - Pe * rho_inv) + 2 * m.alpha * nu * w * r0i) +
       m.A * r0i * (1 + mu / eta_sq * (m.beta + 2 * m.alpha * nu - eta)) * exp_beta) *
          exp_alpha;
  double c2;
  if (1 < eta || u < m.u_iv)
    c2 = c2c;
  else if (eta < 1 && m.u_cv < u)
    c2 = c2e;
  else
    c2 = ((u - m.u_iv) * c2e + (m.u_cv - u) * c2c) / (m.u_cv - m.u_iv);
  return std::sqrt(std::fmax(c2, m.A * r0i));
}

/* Thermodynamic c^2 by fourth-order central differences (5 points, step
 * 1e-4 relative) of the long double transcription. */
double fd_c2(const Mat &m, double rho, double u, double *scale) {
  using L = long double;
  const L r = rho, e = u, hr = 1e-4L * r, hu = 1e-4L * std::fmax(e, 1e-3L * m.u_0);
  auto d = [](auto f, L h) { return (8 * (f(h) - f(-h)) - (f(2 * h) - f(-2 * h))) / (12 * h); };
  const L P = swift_P<L>(m, r, e);
  const double Pr = (double)d([&](L h) { return swift_P<L>(m, r + h, e); }, hr);
  const double Pu = (double)d([&](L h) { return swift_P<L>(m, r, e + h); }, hu);
  *scale = std::fabs(Pr) + std::fabs(P / (rho * rho) * Pu);
  return Pr + P / (rho * rho) * Pu;
}

/* Is (rho, u) within a relative band of a branch boundary of P? */
bool near_boundary(const Mat &m, double rho, double u, double band) {
  const double eta = rho / m.rho_0;
  auto near = [&](double x, double x0) { return x0 > 0 && std::fabs(x - x0) <= band * x0; };
  if (near(eta, 1.) || near(eta, m.eta_min) || near(eta, m.eta_zero) || near(u, m.u_iv) ||
      near(u, m.u_cv))
    return true;
  /* The floor: the raw pressure crosses P_min nearby. */
  const double lo = std::fmin(swift_P<double>(m, rho * (1 - band), u * (1 - band), false),
                              swift_P<double>(m, rho * (1 + band), u * (1 + band), false));
  const double hi = std::fmax(swift_P<double>(m, rho * (1 - band), u * (1 - band), false),
                              swift_P<double>(m, rho * (1 + band), u * (1 + band), false));
  const double lo2 = std::fmin(swift_P<double>(m, rho * (1 - band), u * (1 + band), false),
                               swift_P<double>(m, rho * (1 + band), u * (1 - band), false));
  const double hi2 = std::fmax(swift_P<double>(m, rho * (1 - band), u * (1 + band), false),
                               swift_P<double>(m, rho * (1 + band), u * (1 - band), false));
  return std::fmin(lo, lo2) <= m.P_min * 1.0000001 + 1e-300 &&
         std::fmax(hi, hi2) >= m.P_min * 0.9999999;
}

enum Region { cold = 0, hot, hybrid, taper };
Region region(const Mat &m, double rho, double u) {
  const double eta = rho / m.rho_0;
  if (eta > m.eta_zero && eta < m.eta_min) return taper;
  if (1 < eta || u < m.u_iv) return cold;
  if (eta < 1 && m.u_cv < u) return hot;
  return hybrid;
}

const Til_params &til(int id) {
  return eos_planetary_material(id)->p.Til;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/* Densities 0.3 - 30 rho_0 (log) and energies 0 - 20 u_cv, denser through
 * the hybrid range and the taper. */
std::vector<std::pair<double, double>> grid(const Til_params &p) {
  std::vector<std::pair<double, double>> g;
  const Mat m = mat_of(p);
  std::vector<double> etas, us;
  for (double le = std::log(0.3); le <= std::log(30.); le += 0.0137) etas.push_back(std::exp(le));
  if (m.eta_min > m.eta_zero)
    for (double e = m.eta_zero; e <= m.eta_min; e += (m.eta_min - m.eta_zero) / 97) etas.push_back(e);
  for (double e = 0.9; e < 1.1; e += 0.0023) etas.push_back(e);
  for (double lu = std::log(1e-3 * m.u_iv); lu <= std::log(20 * m.u_cv); lu += 0.029)
    us.push_back(std::exp(lu));
  for (double u = m.u_iv; u <= m.u_cv; u += (m.u_cv - m.u_iv) / 113) us.push_back(u);
  us.push_back(0.);
  for (double e : etas)
    for (double u : us) g.emplace_back((float)(e * m.rho_0), (float)u);
  return g;
}

class Tillotson : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const int ids[5] = {100, 101, 102, 103, 104};
    ASSERT_EQ(eoskit::test::init_from_yaml(units_yaml, ids, 5), EOS_SUCCESS)
        << eos_last_error_message();
  }
  static void TearDownTestSuite() { eos_clean(); }
};

TEST_F(Tillotson, ParametersAreSwiftsInInternalUnits) {
  for (const Swift &s : swift_materials) {
    const Til_params &p = til(s.id);
    ASSERT_EQ(eos_planetary_material(s.id)->family, eos_family_Til) << s.name;
    const double tol = 2 * flt_eps;
    EXPECT_LE(rel_err(p.rho_0, s.rho_0 * rho_cgs), tol) << s.name;
    EXPECT_LE(rel_err(p.a, s.a), tol);
    EXPECT_LE(rel_err(p.b, s.b), tol);
    EXPECT_LE(rel_err(p.A, s.A * P_cgs), tol);
    EXPECT_LE(rel_err(p.B, s.B * P_cgs), tol);
    EXPECT_LE(rel_err(p.u_0, s.u_0 * u_cgs), tol);
    EXPECT_LE(rel_err(p.u_iv, s.u_iv * u_cgs), tol);
    EXPECT_LE(rel_err(p.u_cv, s.u_cv * u_cgs), tol);
    EXPECT_LE(rel_err(p.alpha, s.alpha), tol);
    EXPECT_LE(rel_err(p.beta, s.beta), tol);
    EXPECT_LE(rel_err(p.eta_min, s.eta_min), tol);
    EXPECT_LE(rel_err(p.eta_zero, s.eta_zero), tol);
    EXPECT_LE(rel_err(p.P_min, s.P_min * P_cgs), tol);
    EXPECT_LE(rel_err(p.C_V, s.C_V * u_cgs), tol);
  }
}

TEST_F(Tillotson, PressureIsSwiftsFormula) {
  for (const Swift &s : swift_materials) {
    const Til_params &p = til(s.id);
    const Mat m = mat_of(p);
    std::array<int, 4> count{};
    double worst = 0;
    for (auto [rho, u] : grid(p)) {
      const float rf = (float)rho, uf = (float)u;
      if (near_boundary(m, rf, uf, 1e-5)) continue;
      double scale;
      const double want = swift_P<double>(m, rf, uf, true, &scale);
      const double got = Til_pressure_from_internal_energy(rf, uf, &p);
      const double err = std::fabs(got - want) / (std::fabs(want) + scale);
      worst = std::fmax(worst, err);
      EXPECT_LE(err, 16 * flt_eps) << s.name << " rho=" << rf << " u=" << uf << " got " << got
                                   << " want " << want;
      ++count[region(m, rf, uf)];
      /* The dispatch reaches the same kernel. */
      if (count[0] % 97 == 1) {
        EXPECT_EQ(gas_pressure_from_internal_energy(rf, uf, (eos_planetary_material_id)s.id),
                  (float)got);
      }
    }
    EXPECT_GT(count[cold], 100);
    EXPECT_GT(count[hot], 100);
    EXPECT_GT(count[hybrid], 100);
    if (s.eta_min > 0) {
      EXPECT_GT(count[taper], 100);
    }
    std::printf("[ P      ] %-8s worst |dP| / (|P| + term scale) = %.2e FLT_EPSILON\n", s.name,
                worst / flt_eps);
  }
}

TEST_F(Tillotson, ThermodynamicSoundSpeed) {
  for (const Swift &s : swift_materials) {
    const Til_params &p = til(s.id);
    const Mat m = mat_of(p);
    std::array<std::vector<double>, 4> ours, swift;
    for (auto [rho, u] : grid(p)) {
      if (near_boundary(m, rho, u, 3e-4)) continue;
      double scale;
      const double c2 = fd_c2(m, rho, u, &scale);
      const double c_min = p.c_s_min;
      const double got = Til_soundspeed_from_internal_energy((float)rho, (float)u, &p);
      ASSERT_TRUE(std::isfinite(got) && got > 0) << rho << " " << u;
      if (c2 <= c_min * c_min * 1.01) {
        /* Floored (tension, P on its floor, or dP/drho < 0). */
        if (c2 < c_min * c_min * 0.99) {
          EXPECT_EQ(got, (float)c_min) << s.name << rho << " " << u;
        }
        continue;
      }
      if (c2 < 1e-6 * scale) continue; /* finite differences cannot resolve it */
      const Region r = region(m, rho, u);
      const double want = std::sqrt(c2);
      const double e = rel_err(got, want);
      ours[r].push_back(e);
      swift[r].push_back(rel_err(swift_cs(m, rho, u), want));
      EXPECT_LE(e, 1e-4) << s.name << " rho=" << rho << " u=" << u << " region " << r;
    }
    const char *rn[4] = {"cold", "hot", "hybrid", "taper"};
    for (int r = 0; r < 4; ++r) {
      if (ours[r].empty()) continue;
      std::printf(
          "[ c_s    ] %-8s %-6s n=%6zu  ours: max %.1e median %.1e   SWIFT blend: max %.1e "
          "median %.1e\n",
          s.name, rn[r], ours[r].size(), *std::max_element(ours[r].begin(), ours[r].end()),
          median(ours[r]), *std::max_element(swift[r].begin(), swift[r].end()), median(swift[r]));
    }
    EXPECT_GT(ours[hybrid].size(), 1000u) << s.name;
    if (s.eta_min > 0) {
      EXPECT_GT(ours[taper].size(), 100u) << s.name;
    }
  }
}

/* RK4 in long double in x = ln rho, with a very fine step, from rho_0. */
TEST_F(Tillotson, ColdCurve) {
  for (const Swift &s : swift_materials) {
    const Til_params &p = til(s.id);
    const Mat m = mat_of(p);
    EXPECT_EQ(til_u_cold_d(&p, p.rho_0), til_u_cold_d(&p, p.rho_0));
    EXPECT_LE(std::fabs(til_u_cold_d(&p, p.rho_0)), 1e-12 * m.u_0);
    using L = long double;
    auto f = [&](L x, L u) { const L r = std::exp(x); return swift_P<L>(m, r, u) / r; };
    double worst_node = 0, worst_interp = 0;
    for (int dir = 1; dir >= -1; dir -= 2) {
      const L x0 = std::log((L)m.rho_0);
      const L h = dir * (L)2e-5;
      L x = x0, u = 0;
      /* Stops at the table nodes and at midpoints (interpolation). */
      const int n = p.cold_n;
      int i = dir > 0 ? (int)std::ceil((double)((x0 - p.cold_x0) / p.cold_dx))
                      : (int)std::floor((double)((x0 - p.cold_x0) / p.cold_dx));
      for (; i >= 0 && i < n; i += 3 * dir) {
        for (int half = 0; half < 2; ++half) {
          const L target = p.cold_x0 + (i + (half ? 0.5 * dir : 0.)) * p.cold_dx;
          if ((target - x) * dir < 0) continue;
          while ((target - x) * dir > 0) {
            const L hh = (std::fabs(target - x) < std::fabs(h)) ? target - x : h;
            const L k1 = f(x, u), k2 = f(x + hh / 2, u + hh / 2 * k1),
                    k3 = f(x + hh / 2, u + hh / 2 * k2), k4 = f(x + hh, u + hh * k3);
            u += hh / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
            x += hh;
          }
          const double rho = std::exp((double)target);
          const double got = til_u_cold_d(&p, rho);
          const double err = std::fabs(got - (double)u) / (std::fabs((double)u) + 1e-9 * m.A / m.rho_0);
          /* Interpolation: absolute error against the scale A / rho_0 (u_cold
           * vanishes quadratically at rho_0, so relative error means nothing
           * there); only inside the table. */
          const bool inside = target < p.cold_x0 + (n - 1) * p.cold_dx && target > p.cold_x0;
          if (half && inside)
            worst_interp = std::fmax(worst_interp, std::fabs(got - (double)u) /
                                                       (std::fabs((double)u) + 1e-6 * m.A / m.rho_0));
          else if (!half)
            worst_node = std::fmax(worst_node, err);
        }
      }
    }
    EXPECT_LE(worst_node, 1e-8) << s.name;
    EXPECT_LE(worst_interp, 5e-5) << s.name;
    std::printf("[ u_cold ] %-8s nodes: max rel err %.1e, midpoints (interpolation, vs |u| + 1e-6 A/rho_0): %.1e; "
                "built in %.3f ms (%d nodes); isentropes %dx%d in %.0f ms\n",
                s.name, worst_node, worst_interp, p.build_ms_cold_curve, p.cold_n, p.isen_nx,
                p.isen_ny, p.build_ms_isentropes);
    /* u_cold is C1 across the table ends. */
    const double lo = std::exp(p.cold_x0), hi = std::exp(p.cold_x0 + (p.cold_n - 1) * p.cold_dx);
    for (double r : {lo, hi}) {
      const double d = 1e-7;
      EXPECT_LE(std::fabs(til_u_cold_d(&p, r * (1 + d)) - til_u_cold_d(&p, r * (1 - d))),
                1e-5 * (std::fabs(til_u_cold_d(&p, r)) + 1e-6 * m.u_0));
    }
  }
}

TEST_F(Tillotson, TemperatureFromColdCurve) {
  for (const Swift &s : swift_materials) {
    const Til_params &p = til(s.id);
    double worst = 0;
    for (double eta = 0.05; eta < 30; eta *= 1.13)
      for (double T = 1; T < 1e7; T *= 2.7) {
        const double rho = eta * p.rho_0;
        const double u = til_u_cold_d(&p, rho) + p.C_V * T;
        const double T2 = til_temperature_d(&p, rho, u);
        worst = std::fmax(worst, rel_err(T2, T));
        EXPECT_LE(rel_err(T2, T), 1e-9 * (1 + std::fabs(til_u_cold_d(&p, rho)) / (p.C_V * T)))
            << s.name << " " << rho << " " << T;
        /* Float: u and rho are rounded; u_cold(rho) moves by (P / rho) eps. */
        const float Tf = Til_temperature_from_internal_energy((float)rho, (float)u, &p);
        const double P = til_P_d(&p, rho, u, nullptr, nullptr);
        EXPECT_LE(rel_err(Tf, T), 4 * flt_eps * (1 + (std::fabs(u) + P / rho) / (p.C_V * T)))
            << s.name << " " << rho << " " << T;
        /* P(rho, T) = P(rho, u(rho, T)). */
        EXPECT_EQ(Til_pressure_from_density_and_temperature((float)rho, (float)T, &p),
                  Til_pressure_from_internal_energy(
                      (float)rho,
                      (float)(til_u_cold_d(&p, (float)rho) + (double)p.C_V * (double)(float)T),
                      &p));
      }
    /* Below the cold curve T is 0, never negative or NaN. */
    EXPECT_EQ(Til_temperature_from_internal_energy(p.rho_0 * 3, 0.f, &p), 0.f);
    EXPECT_EQ(Til_temperature_from_internal_energy(p.rho_0, -1e10f, &p), 0.f);
    std::printf("[ T      ] %-8s T -> u -> T worst rel err %.1e (double)\n", s.name, worst);
  }
}

TEST_F(Tillotson, InternalEnergyFromPressure) {
  for (const Swift &s : swift_materials) {
    const Til_params &p = til(s.id);
    double worst = 0, worst_f = 0;
    int nonunique = 0, n = 0;
    for (auto [rho, u] : grid(p)) {
      if (u <= 0) continue;
      double P_r, P_u;
      const double P = til_P_d(&p, rho, u, &P_r, &P_u);
      if (!(P > 1.001 * p.P_min) || !(P_u > 0)) continue;
      const double u2 = til_internal_energy_from_pressure_d(&p, rho, P);
      const double e = rel_err(u2, u);
      ++n;
      if (e > 1e-6) {
        /* Not unique (the hybrid blend can fall with u): another root. */
        EXPECT_LE(rel_err(til_P_d(&p, rho, u2, nullptr, nullptr), P), 1e-9);
        ++nonunique;
        continue;
      }
      worst = std::fmax(worst, e);
      /* Float: the float P carries an error of eps (|P| + term scale);
       * dividing by dP/du turns it into an error of u. */
      double scale;
      swift_P<double>(mat_of(p), rho, u, true, &scale);
      const float Pf = Til_pressure_from_internal_energy((float)rho, (float)u, &p);
      const float uf = Til_internal_energy_from_pressure((float)rho, Pf, &p);
      const double ef = std::fabs(uf - u) / (u + (std::fabs(P) + scale) / P_u);
      if (ef > 64 * flt_eps &&
          std::fabs(Til_pressure_from_internal_energy((float)rho, uf, &p) - Pf) <=
              8 * flt_eps * (std::fabs(P) + scale)) {
        ++nonunique; /* the float P has another root (hybrid blend) */
        continue;
      }
      worst_f = std::fmax(worst_f, ef);
      EXPECT_LE(ef, 64 * flt_eps) << s.name << " rho=" << rho << " u=" << u;
    }
    EXPECT_LE(worst, 1e-6);
    EXPECT_LT(nonunique, n / 10);
    std::printf("[ u(P)   ] %-8s u -> P -> u worst rel err %.1e (double), %.1f FLT_EPSILON x "
                "condition (float); %d of %d states non-unique\n",
                s.name, worst, worst_f / flt_eps, nonunique, n);
  }
}

TEST_F(Tillotson, EntropyRoundTrips) {
  for (const Swift &s : swift_materials) {
    const Til_params &p = til(s.id);
    double worst_us = 0, worst_su = 0, worst_fu = 0;
    for (double eta = 0.01; eta < 100; eta *= 1.19)
      for (double T0 = 2e-3; T0 < 5e8; T0 *= 3.1) {
        const double rho = eta * p.rho_0;
        const double s_ = p.C_V * std::log(T0);
        const double u = til_internal_energy_from_entropy_d(&p, rho, s_);
        ASSERT_TRUE(std::isfinite(u));
        const double s2 = til_entropy_d(&p, rho, u);
        const double e_s = std::fabs(s2 - s_) / (p.C_V * (1 + std::fabs(std::log(T0))));
        worst_su = std::fmax(worst_su, e_s);
        EXPECT_LE(e_s, 1e-6) << s.name << " rho=" << rho << " T0=" << T0;
        const double u2 = til_internal_energy_from_entropy_d(&p, rho, s2);
        worst_us = std::fmax(worst_us, rel_err(u2, u));
        EXPECT_LE(rel_err(u2, u), 1e-6) << s.name << " rho=" << rho << " T0=" << T0;
        /* Float kernels: s carries one rounding, i.e. dy = eps |s| / C_V,
         * and du / u = (u_y / u) dy with u_y / u <= ~1, so the tolerance is
         * 8 eps (1 + |s| / C_V). */
        const float sf = Til_entropy_from_internal_energy((float)rho, (float)u, &p);
        const float uf = Til_internal_energy_from_entropy((float)rho, sf, &p);
        const double tol_f = 8 * flt_eps * (1 + std::fabs(sf) / p.C_V);
        worst_fu = std::fmax(worst_fu, rel_err(uf, (float)u) / tol_f);
        EXPECT_LE(rel_err(uf, (float)u), tol_f) << s.name << " rho=" << rho << " T0=" << T0;
        /* P(rho, s) and c_s(rho, s) go through u(rho, s). */
        EXPECT_EQ(Til_pressure_from_entropy((float)rho, (float)s_, &p),
                  til_to_float(til_P_d(
                      &p, (float)rho,
                      til_internal_energy_from_entropy_d(&p, (float)rho, (float)s_), nullptr,
                      nullptr)));
        EXPECT_GT(Til_soundspeed_from_entropy((float)rho, (float)s_, &p), 0.f);
        /* s(rho, P) = s(rho, u(rho, P)). */
        const float Pf = Til_pressure_from_internal_energy((float)rho, (float)u, &p);
        EXPECT_EQ(Til_entropy_from_pressure((float)rho, Pf, &p),
                  (float)til_entropy_d(&p, (float)rho,
                                       til_internal_energy_from_pressure_d(&p, (float)rho, Pf)));
      }
    std::printf("[ s      ] %-8s s -> u -> s worst %.1e (of C_V (1+|y|)), u -> s -> u worst "
                "%.1e (double); float u -> s -> u worst %.2f of its tolerance\n",
                s.name, worst_su, worst_us, worst_fu);
  }
}

/* The table's isentropes against the physics: du = (P / rho^2) drho along
 * constant s, integrated independently (RK4, long double) from rho_0. */
TEST_F(Tillotson, IsentropesAreAdiabats) {
  for (const Swift &s : swift_materials) {
    const Til_params &p = til(s.id);
    const Mat m = mat_of(p);
    using L = long double;
    auto f = [&](L x, L u) { const L r = std::exp(x); return swift_P<L>(m, r, u) / r; };
    double worst = 0;
    std::vector<double> errs;
    for (double T0 : {0.1, 30., 300., 3000., 1e5, 1e7}) {
      const double s_ = p.C_V * std::log(T0);
      for (int dir = 1; dir >= -1; dir -= 2) {
        L x = std::log((L)m.rho_0), u = m.C_V * T0;
        const L h = dir * (L)1e-4;
        for (int k = 1; k <= 20; ++k) {
          const L target = std::log((L)m.rho_0) + dir * k * 0.21;
          if (target > std::log((L)p.rho_max) || target < std::log((L)p.rho_min)) break;
          while ((target - x) * dir > 0) {
            const L hh = (std::fabs(target - x) < std::fabs(h)) ? target - x : h;
            const L k1 = f(x, u), k2 = f(x + hh / 2, u + hh / 2 * k1),
                    k3 = f(x + hh / 2, u + hh / 2 * k2), k4 = f(x + hh, u + hh * k3);
            u += hh / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
            x += hh;
          }
          const double got = til_internal_energy_from_entropy_d(&p, std::exp((double)x), s_);
          const double e = std::fabs(got - (double)u) / (std::fabs((double)u) + 1e-9 * m.u_0);
          worst = std::fmax(worst, e);
          errs.push_back(e);
          /* Cells that contain a kink of the isentrope (P reaching its floor
           * or a branch boundary between nodes) are only C0/C1-accurate. */
          EXPECT_LE(e, 2e-2) << s.name << " T0=" << T0 << " rho=" << std::exp((double)x);
        }
      }
    }
    EXPECT_LE(median(errs), 1e-5) << s.name;
    std::printf("[ isen   ] %-8s table vs independent adiabats: worst rel err %.1e, median %.1e\n",
                s.name, worst, median(errs));
  }
}

/* u along the isentrope of label y (internal units, u(rho_0) = C_V e^y) at
 * every node and cell midpoint of the isentrope table, [k] at x = isen_x0 +
 * k isen_dx / 2: RK4 in long double from rho_0 outward, `sub` steps per
 * half cell, landing on each point exactly.  The first half cell starts
 * with steps of 1e-12 and takes at most h / 256: just below rho_0, P falls
 * from its thermal part to the floor within |mu| ~ 1e-7 - 1e-4, and one
 * coarse step across that layer would add up to 1e-4 u to cold isentropes.
 * Elsewhere a kink between nodes still costs the reference O(h^2). */
std::vector<long double> reference_isentrope(const Til_params &p, double y, int sub) {
  using L = long double;
  const Mat m = mat_of(p);
  auto f = [&](L x, L u) { const L r = std::exp(x); return swift_P<L>(m, r, u) / r; };
  const long n = 2L * p.isen_nx - 1;
  const long k0 = 2 * std::lround((std::log((double)p.rho_0) - p.isen_x0) / p.isen_dx);
  std::vector<L> out(n);
  out[k0] = (L)p.C_V * std::exp((L)y);
  for (int dir = 1; dir >= -1; dir -= 2) {
    L x = std::log((L)p.rho_0), u = out[k0];
    for (long k = k0 + dir; k >= 0 && k < n; k += dir) {
      const L x_end = (L)p.isen_x0 + k * ((L)p.isen_dx / 2), h = (x_end - x) / sub;
      /* The first half cell: steps from 1e-12 up, doubling to h / 256. */
      const bool first = k == k0 + dir;
      const L h_max = first ? h / 256 : h;
      L hq = first ? dir * (L)1e-12 : h;
      while ((x_end - x) * dir > 0) {
        if ((x + hq - x_end) * dir > 0) hq = x_end - x;
        const L k1 = f(x, u), k2 = f(x + hq / 2, u + hq / 2 * k1),
                k3 = f(x + hq / 2, u + hq / 2 * k2), k4 = f(x + hq, u + hq * k3);
        u += hq / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        x += hq;
        hq = std::fabs(2 * hq) < std::fabs(h_max) ? 2 * hq : h_max;
      }
      x = x_end;
      out[k] = u;
    }
  }
  return out;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, (size_t)(q * v.size()))];
}

/* The isentrope table against independent long-double integrations
 * (doc/tillotson.md quotes these figures), on every 29th isentrope:
 *  - at the nodes (x_i, y_j): the integration of the table itself;
 *  - half-way to the next isentrope (mid-cell in y), at the nodes and at
 *    the midpoints in x: u(rho, s) (bicubic interpolation), s(rho, u) of
 *    the reference u (as |ds| / C_V), and u -> s -> u.
 * Errors of u are relative to |u| + 1e-9 u_0.  The largest sit in the few
 * cells where an isentrope has a kink between nodes (P reaching its floor,
 * u crossing u_iv or u_cv), where the interpolant is only C1; s is
 * ill-conditioned where the cold isentropes have merged onto the cold
 * curve (du/ds -> 0). */
TEST_F(Tillotson, IsentropeTableAgainstLongDoubleReference) {
  constexpr int sub = 24;
  for (const Swift &s : swift_materials) {
    const Til_params &p = til(s.id);
    const double u_sc = 1e-9 * p.u_0;
    std::vector<double> e_node, e_mid_y, e_mid_xy, e_s, e_rt;
    for (int j = 0; j < p.isen_ny; j += 29) {
      const double y_j = p.isen_y0 + j * p.isen_dy;
      const auto ref = reference_isentrope(p, y_j, sub);
      for (int i = 0; i < p.isen_nx; ++i) {
        const double u = p.isen[4 * ((size_t)i * p.isen_ny + j)], r = (double)ref[2 * i];
        e_node.push_back(std::fabs(u - r) / (std::fabs(r) + u_sc));
      }
      if (j + 1 >= p.isen_ny) continue;
      const double y = y_j + 0.5 * p.isen_dy, s_ref = p.C_V * (y - p.log_T_ref);
      const auto mid = reference_isentrope(p, y, sub);
      for (size_t k = 0; k < mid.size(); ++k) {
        const double rho = std::exp(p.isen_x0 + 0.5 * k * p.isen_dx), u_ref = (double)mid[k];
        const double u_tab = til_internal_energy_from_entropy_d(&p, rho, s_ref);
        (k % 2 ? e_mid_xy : e_mid_y).push_back(std::fabs(u_tab - u_ref) / (std::fabs(u_ref) + u_sc));
        const double s_tab = til_entropy_d(&p, rho, u_ref);
        e_s.push_back(std::fabs(s_tab - s_ref) / p.C_V);
        e_rt.push_back(rel_err(til_internal_energy_from_entropy_d(&p, rho, s_tab), u_ref));
      }
    }
    std::printf("[ isen   ] %-8s vs long-double RK4, median / 99%% / max: nodes %.1e / %.1e / "
                "%.1e; u(rho,s) mid-y %.1e / %.1e / %.1e, mid-xy %.1e / %.1e / %.1e; |ds|/C_V "
                "%.1e / %.1e / %.1e; u->s->u %.1e / %.1e\n",
                s.name, quantile(e_node, .5), quantile(e_node, .99), quantile(e_node, 1.),
                quantile(e_mid_y, .5), quantile(e_mid_y, .99), quantile(e_mid_y, 1.),
                quantile(e_mid_xy, .5), quantile(e_mid_xy, .99), quantile(e_mid_xy, 1.),
                quantile(e_s, .5), quantile(e_s, .99), quantile(e_s, 1.), quantile(e_rt, .5),
                quantile(e_rt, 1.));
    /* Measured (doc/tillotson.md): nodes median <= 2e-10, max 9e-7 (iron,
     * the reference's own kink error); mid-cell medians 1.5e-7 (the cubic
     * in y); |ds| / C_V median 1.5e-7; u -> s -> u <= 8e-15. */
    EXPECT_LE(quantile(e_node, .5), 1e-8) << s.name;
    EXPECT_LE(quantile(e_node, .99), 1e-5) << s.name;
    EXPECT_LE(quantile(e_mid_y, .5), 1e-6) << s.name;
    EXPECT_LE(quantile(e_mid_xy, .5), 1e-6) << s.name;
    EXPECT_LE(quantile(e_mid_y, .99), 3e-4) << s.name;
    EXPECT_LE(quantile(e_mid_xy, 1.), 3e-2) << s.name;
    EXPECT_LE(quantile(e_s, .5), 1e-5) << s.name;
    EXPECT_LE(quantile(e_rt, 1.), 1e-12) << s.name;
  }
}

TEST_F(Tillotson, DensityFromPressureAndTemperature) {
  for (const Swift &s : swift_materials) {
    const Til_params &p = til(s.id);
    double worst = 0;
    for (double eta = 1.0; eta < 20; eta *= 1.07)
      for (double T : {0., 10., 300., 3000., 3e4}) {
        const double rho = (float)(eta * p.rho_0);
        if (rho >= p.rho_max) continue;
        const double u = til_u_cold_d(&p, rho) + p.C_V * T;
        const double P = til_P_d(&p, rho, u, nullptr, nullptr);
        if (!(P > 1.01 * p.P_min)) continue; /* on the floor: not unique */
        const double r2 = til_density_from_pressure_and_temperature_d(&p, P, T);
        worst = std::fmax(worst, rel_err(r2, rho));
        EXPECT_LE(rel_err(r2, rho), 1e-6) << s.name << " rho=" << rho << " T=" << T;
        const float rf = Til_density_from_pressure_and_temperature(
            Til_pressure_from_density_and_temperature((float)rho, (float)T, &p), (float)T, &p);
        /* Float: P(rho, T) carries eps (|P| + scale + u dP/du) (the float
         * P formula and the rounding of u); divided by dP/drho|_T. */
        double P_r, P_u, scale;
        til_P_d(&p, rho, u, &P_r, &P_u);
        swift_P<double>(mat_of(p), rho, u, true, &scale);
        const double dPdrho_T = P_r + P_u * P / (rho * rho);
        const double drho = flt_eps * (std::fabs(P) + scale + u * P_u) / dPdrho_T;
        EXPECT_LE(std::fabs(rf - rho), 8 * drho + 4 * flt_eps * rho)
            << s.name << " " << rho << " " << T;
      }
    /* No solution: clamps, finite. */
    EXPECT_EQ(Til_density_from_pressure_and_temperature(1e38f, 100.f, &p), p.rho_max);
    EXPECT_TRUE(std::isfinite(Til_density_from_pressure_and_temperature(-1.f, 100.f, &p)));
    std::printf("[ rho(PT)] %-8s rho -> P -> rho worst rel err %.1e (double)\n", s.name, worst);
  }
}

TEST_F(Tillotson, DensityFromPressureAndInternalEnergy) {
  for (const Swift &s : swift_materials) {
    const Til_params &p = til(s.id);
    double worst = 0;
    int n = 0, other = 0;
    for (auto [rho, u] : grid(p)) {
      if (u <= 0) continue;
      double P_r, P_u;
      const double P = til_P_d(&p, rho, u, &P_r, &P_u);
      if (!(P > 1.01 * p.P_min) || !(P_r > 0) || rho * 1.04 >= p.rho_max) continue;
      const double rho_ref = rho * 1.03;
      const double r2 = til_density_from_pressure_and_internal_energy_d(&p, P, u, rho_ref, -1.);
      if (rel_err(r2, rho) > 1e-6) {
        /* Not unique: another root (the first sign change stepping out from
         * rho_ref, nearer side first); it must reproduce P. */
        ASSERT_GT(r2, 0) << s.name << " " << rho << " " << u;
        EXPECT_LE(rel_err(til_P_d(&p, r2, u, nullptr, nullptr), P), 1e-9);
        ++other;
        continue;
      }
      ++n;
      worst = std::fmax(worst, rel_err(r2, rho));
      EXPECT_LE(rel_err(r2, rho), 1e-6) << s.name << " rho=" << rho << " u=" << u;
      const float rf = Til_density_from_pressure_and_internal_energy(
          Til_pressure_from_internal_energy((float)rho, (float)u, &p), (float)u, (float)rho_ref,
          -1.f, &p);
      double scale;
      swift_P<double>(mat_of(p), rho, u, true, &scale);
      EXPECT_LE(std::fabs(rf - rho), 8 * flt_eps * (std::fabs(P) + scale) / P_r + 4 * flt_eps * rho)
          << s.name << rho << " " << u;
    }
    EXPECT_GT(n, 1000);
    EXPECT_LT(other, n / 20);
    /* SWIFT's semantics: P on the floor, or no root, gives rho_sph. */
    EXPECT_EQ(Til_density_from_pressure_and_internal_energy(p.P_min, 1e10f, p.rho_0, 42.f, &p),
              42.f);
    EXPECT_EQ(Til_density_from_pressure_and_internal_energy(-5.f, 1e10f, p.rho_0, 42.f, &p), 42.f);
    EXPECT_EQ(Til_density_from_pressure_and_internal_energy(1e38f, 1e10f, p.rho_0, 42.f, &p),
              42.f);
    std::printf("[ rho(Pu)] %-8s rho -> P -> rho worst rel err %.1e (double, %d states; %d with "
                "another root)\n",
                s.name, worst, n, other);
  }
}

TEST_F(Tillotson, Continuity) {
  for (const Swift &s : swift_materials) {
    const Til_params &p = til(s.id);
    auto P = [&](double r, double u) { return til_P_d(&p, r, u, nullptr, nullptr); };
    /* A jump over [x - d, x + d] much larger than the one-sided changes
     * over [x + d, x + 2d] and [x - 2d, x - d] would be a discontinuity. */
    auto cont = [&](auto f, double x0) {
      const double h = 1e-9 * x0;
      const double j = std::fabs(f(x0 + h) - f(x0 - h));
      const double side = std::fabs(f(x0 + 2 * h) - f(x0 + h)) + std::fabs(f(x0 - h) - f(x0 - 2 * h));
      return j <= 3 * side + 1e-12 * std::fabs(f(x0)) + 1e-30;
    };
    /* Across eta = 1 in the hybrid range, u = u_iv and u = u_cv, the taper ends. */
    for (double f = 0.05; f < 1; f += 0.1) {
      const double u = p.u_iv + f * (p.u_cv - p.u_iv);
      EXPECT_TRUE(cont([&](double r) { return P(r, u); }, p.rho_0)) << s.name;
      EXPECT_TRUE(cont([&](double r) { return til_temperature_d(&p, r, u); }, p.rho_0));
      EXPECT_TRUE(cont([&](double r) { return til_entropy_d(&p, r, u); }, p.rho_0));
    }
    for (double eta : {0.3, 0.6, 0.9, 0.95, 1.5}) {
      const double r = eta * p.rho_0;
      for (double u0 : {(double)p.u_iv, (double)p.u_cv}) {
        EXPECT_TRUE(cont([&](double u) { return P(r, u); }, u0)) << s.name << eta;
        EXPECT_TRUE(cont([&](double u) { return til_entropy_d(&p, r, u); }, u0)) << s.name;
      }
    }
    if (p.eta_min > 0) {
      for (double u : {0., 1e-3 * p.u_iv, 0.5 * p.u_iv, 2. * p.u_iv}) {
        for (double e : {(double)p.eta_zero, (double)p.eta_min}) {
          EXPECT_TRUE(cont([&](double r) { return P(r, u); }, e * p.rho_0))
              << s.name << " taper " << e << " u=" << u;
        }
      }
    }
    /* s, T and u(rho, s) are continuous in rho across table cells. */
    for (double x = p.isen_x0 + 0.3 * p.isen_dx; x < p.isen_x0 + 20 * p.isen_dx; x += p.isen_dx) {
      const double xn = p.isen_x0 + std::round((x - p.isen_x0) / p.isen_dx) * p.isen_dx;
      const double sv = p.C_V * std::log(300.);
      const double a = til_internal_energy_from_entropy_d(&p, std::exp(xn - 1e-12), sv);
      const double b = til_internal_energy_from_entropy_d(&p, std::exp(xn + 1e-12), sv);
      EXPECT_LE(rel_err(a, b), 1e-9);
    }
  }
}

TEST_F(Tillotson, FiniteForExtremeInput) {
  const float xs[] = {0.f, 1e-38f, 1e-30f, 1e-10f, 1e-3f, 1.f, 7.8f, 1e3f, 1e10f, 1e20f, 1e30f,
                      FLT_MAX, -1.f, -1e20f, -FLT_MAX, FLT_MIN, 1e-45f};
  for (const Swift &s : swift_materials) {
    const Til_params &p = til(s.id);
    for (float a : xs)
      for (float b : xs) {
        const float r[] = {
            Til_internal_energy_from_entropy(a, b, &p),
            Til_pressure_from_entropy(a, b, &p),
            Til_entropy_from_pressure(a, b, &p),
            Til_soundspeed_from_entropy(a, b, &p),
            Til_entropy_from_internal_energy(a, b, &p),
            Til_pressure_from_internal_energy(a, b, &p),
            Til_internal_energy_from_pressure(a, b, &p),
            Til_soundspeed_from_internal_energy(a, b, &p),
            Til_soundspeed_from_pressure(a, b, &p),
            Til_temperature_from_internal_energy(a, b, &p),
            Til_pressure_from_density_and_temperature(a, b, &p),
            Til_density_from_pressure_and_temperature(a, b, &p),
            Til_density_from_pressure_and_internal_energy(a, b, p.rho_0, p.rho_0, &p),
            Til_density_from_pressure_and_internal_energy(a, b, a, 1.f, &p),
        };
        for (size_t k = 0; k < sizeof r / sizeof r[0]; ++k)
          EXPECT_TRUE(std::isfinite(r[k])) << s.name << " kernel " << k << " (" << a << ", " << b
                                           << ") -> " << r[k];
        EXPECT_GT(r[3], 0.f);
        EXPECT_GT(r[7], 0.f);
        EXPECT_GT(r[8], 0.f);
        EXPECT_GE(r[9], 0.f);
      }
  }
}

}  // namespace
