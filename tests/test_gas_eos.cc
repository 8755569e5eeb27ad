/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: the configured module's formulas against independent
 * double-precision computations, round trips, and gamma's powers.
 *
 * Tolerances are float rounding budgets: each kernel is a handful of float
 * operations, each within half an ulp (FLT_EPSILON/2), and powf/cbrtf/sqrtf
 * within one ulp; 8 FLT_EPSILON (1e-6) covers the longest chain (a power, a
 * product, a division and a sqrt) with margin, and is still 1000x below any
 * formula error a test could miss. */
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "eos/functions.hpp"
#include "eos/units.hpp"
#include "test_util.hpp"

using eoskit::test::flt_eps;
using eoskit::test::rel_err;

namespace {

constexpr double g = hydro_gamma_d;
constexpr double mu = 0.6;
constexpr double tol = 8 * flt_eps;

/* Internal units: cgs, so every SI conversion is a real factor. */
const char *params_yaml =
    "InternalUnitSystem:\n"
    "  UnitMass_in_cgs: 1\n  UnitLength_in_cgs: 1\n  UnitVelocity_in_cgs: 1\n"
    "  UnitCurrent_in_cgs: 1\n  UnitTemp_in_cgs: 1\n"
    "EoS:\n  mean_molecular_weight: 0.6\n"
    "  isothermal_internal_energy: 20.26784\n";

#define CALL(fn, a, b) eoskit::eos_call<fn>(a, b, 0)

class GasEos : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const int ids[1] = {0};
    ASSERT_EQ(eoskit::test::init_from_yaml(params_yaml, ids, 1), EOS_SUCCESS)
        << eos_last_error_message();
  }
  static void TearDownTestSuite() { eos_clean(); }

  /* States spanning 16 decades in density and 14 in energy. */
  static std::vector<std::pair<float, float>> states() {
    std::vector<std::pair<float, float>> s;
    for (double lr = -8; lr <= 8; lr += 0.5)
      for (double lu = -4; lu <= 10; lu += 0.5)
        s.emplace_back(float(std::pow(10., lr)), float(std::pow(10., lu)));
    return s;
  }
};

/* Temperature per internal energy in internal (cgs) units: (g-1) mu m_p / k_B. */
double T_per_u() {
  return (g - 1.) * mu * 1.67262192369e-24 / 1.380649e-16;
}

#if defined(EOS_IDEAL_GAS) || defined(EOS_PLANETARY)

TEST_F(GasEos, FormulasFromInternalEnergy) {
  for (auto [rho, u] : states()) {
    const double r = rho, e = u;
    EXPECT_LE(rel_err(CALL(gas_pressure_from_internal_energy, rho, u), (g - 1) * e * r), tol);
    EXPECT_LE(rel_err(CALL(gas_soundspeed_from_internal_energy, rho, u),
                      std::sqrt(g * (g - 1) * e)), tol);
    EXPECT_LE(rel_err(CALL(gas_temperature_from_internal_energy, rho, u), T_per_u() * e), tol);
#if defined(EOS_IDEAL_GAS)
    EXPECT_LE(rel_err(CALL(gas_entropy_from_internal_energy, rho, u),
                      (g - 1) * e * std::pow(r, 1 - g)), tol)
        << rho << " " << u;
#endif
  }
}

TEST_F(GasEos, FormulasFromPressure) {
  for (auto [rho, u] : states()) {
    const double r = rho;
    const float P = float((g - 1) * double(u) * r);
    EXPECT_LE(rel_err(CALL(gas_internal_energy_from_pressure, rho, P), P / ((g - 1) * r)), tol);
    EXPECT_LE(rel_err(CALL(gas_soundspeed_from_pressure, rho, P), std::sqrt(g * P / r)), tol);
#if defined(EOS_IDEAL_GAS)
    EXPECT_LE(rel_err(CALL(gas_entropy_from_pressure, rho, P), P * std::pow(r, -g)), tol);
#endif
  }
}

TEST_F(GasEos, TemperatureFormulas) {
  for (auto [rho, u] : states()) {
    const double r = rho, T = T_per_u() * double(u);
    const float Tf = float(T);
    const double P = r * 1.380649e-16 * double(Tf) / (mu * 1.67262192369e-24);
    EXPECT_LE(rel_err(CALL(gas_pressure_from_density_and_temperature, rho, Tf), P), tol);
    EXPECT_LE(rel_err(CALL(gas_density_from_pressure_and_temperature, float(P), Tf), r), tol);
  }
}

/* s = c_v [ln(T / 1 K) - (g-1) ln(rho / 1 kg m^-3)] in SI.  The logs cancel,
 * so the budget is absolute: eps times the size of the terms. */
TEST_F(GasEos, SpecificEntropyIsSackurTetrodeLike) {
  const double f_s = eos_internal_to_si(eos_quantity_specific_entropy);
  const double cv_si = 1.380649e-23 / ((g - 1) * mu * 1.67262192369e-27);
  for (auto [rho, u] : states()) {
    const double T = T_per_u() * double(u);   /* K (UnitTemp = 1 K) */
    const double rho_si = double(rho) * 1e3;  /* g/cm^3 -> kg/m^3 */
    const double want = cv_si * (std::log(T) - (g - 1) * std::log(rho_si));
    const double got = CALL(gas_specific_entropy_from_internal_energy, rho, u) * f_s;
    const double scale = cv_si * (std::fabs(std::log(T)) + std::fabs(std::log(rho_si)) + 10.);
    EXPECT_LE(std::fabs(got - want), 16 * flt_eps * scale) << rho << " " << u;
  }
}

TEST_F(GasEos, EntropyRoundTrips) {
  for (auto [rho, u] : states()) {
    const float A = CALL(gas_entropy_from_internal_energy, rho, u);
    const double P = (g - 1) * double(u) * rho, c = std::sqrt(g * (g - 1) * double(u));
#if defined(EOS_PLANETARY)
    /* u = c_v exp(s / c_v + ...): exp turns an absolute error of the
     * argument (|s / c_v| <~ 60 here) into a relative one. */
    const double t = 128 * flt_eps;
#else
    const double t = tol;
#endif
    EXPECT_LE(rel_err(CALL(gas_internal_energy_from_entropy, rho, A), u), t) << rho << " " << u;
    EXPECT_LE(rel_err(CALL(gas_pressure_from_entropy, rho, A), P), t);
    EXPECT_LE(rel_err(CALL(gas_soundspeed_from_entropy, rho, A), c), t);
    EXPECT_LE(rel_err(CALL(gas_entropy_from_pressure, rho, float(P)), A),
              std::fabs(A) > 1e-3 ? 1e-5 : 1.) << rho << " " << u;
  }
}

TEST_F(GasEos, PressureAndTemperatureRoundTrips) {
  for (auto [rho, u] : states()) {
    const float P = CALL(gas_pressure_from_internal_energy, rho, u);
    EXPECT_LE(rel_err(CALL(gas_internal_energy_from_pressure, rho, P), u), tol);
    const float T = CALL(gas_temperature_from_internal_energy, rho, u);
    EXPECT_LE(rel_err(CALL(gas_pressure_from_density_and_temperature, rho, T), P), tol);
    EXPECT_LE(rel_err(CALL(gas_density_from_pressure_and_temperature, P, T), rho), tol);
#if defined(EOS_PLANETARY)
    EXPECT_LE(rel_err(gas_density_from_pressure_and_internal_energy(P, u, 1.f, 2.f,
                                                                    eos_planetary_id_idg_def),
                      rho),
              tol);
#endif
  }
}

/* An adiabat: d u = (P / rho^2) d rho keeps A (or s) constant. */
TEST_F(GasEos, EntropyIsConstantAlongAnAdiabat) {
  double rho = 1., u = 1e3;
  const double A0 = CALL(gas_entropy_from_internal_energy, 1.f, 1e3f);
  const int n = 20000;
  const double drho = 9. / n;
  for (int i = 0; i < n; ++i) { /* RK2 on du/drho = (g-1) u / rho */
    const double k1 = (g - 1) * u / rho;
    const double k2 = (g - 1) * (u + 0.5 * drho * k1) / (rho + 0.5 * drho);
    u += drho * k2;
    rho += drho;
  }
  const double A1 = CALL(gas_entropy_from_internal_energy, float(rho), float(u));
  EXPECT_LE(std::fabs(A1 - A0), 1e-5 * std::fmax(std::fabs(A0), 1.));
}

#elif defined(EOS_ISOTHERMAL_GAS)

/* Whatever u, A or P is passed, the gas sits at u_iso. */
TEST_F(GasEos, EverythingFollowsTheIsothermalEnergy) {
  const double u_iso = 20.26784;
  EXPECT_FLOAT_EQ(eos.isothermal_internal_energy, float(u_iso));
  for (auto [rho, u] : states()) {
    const double r = rho, P = (g - 1) * u_iso * r, c = std::sqrt(g * (g - 1) * u_iso);
    const double A = (g - 1) * u_iso * std::pow(r, 1 - g);
    EXPECT_LE(rel_err(CALL(gas_pressure_from_internal_energy, rho, u), P), tol);
    EXPECT_LE(rel_err(CALL(gas_pressure_from_entropy, rho, u), P), tol);
    EXPECT_LE(rel_err(CALL(gas_soundspeed_from_internal_energy, rho, u), c), tol);
    EXPECT_LE(rel_err(CALL(gas_soundspeed_from_entropy, rho, u), c), tol);
    EXPECT_LE(rel_err(CALL(gas_soundspeed_from_pressure, rho, u), c), tol);
    EXPECT_LE(rel_err(CALL(gas_entropy_from_internal_energy, rho, u), A), tol);
    EXPECT_LE(rel_err(CALL(gas_entropy_from_pressure, rho, u), A), tol);
    EXPECT_FLOAT_EQ(CALL(gas_internal_energy_from_entropy, rho, u), float(u_iso));
    EXPECT_FLOAT_EQ(CALL(gas_internal_energy_from_pressure, rho, u), float(u_iso));
    EXPECT_LE(rel_err(CALL(gas_temperature_from_internal_energy, rho, u), T_per_u() * u_iso),
              tol);
    EXPECT_LE(rel_err(CALL(gas_pressure_from_density_and_temperature, rho, u), P), tol);
    EXPECT_LE(rel_err(CALL(gas_density_from_pressure_and_temperature, float(P), u), r), tol);
  }
}

#endif

/* gamma's powers against std::pow in double: at most a few ulps. */
TEST(AdiabaticIndex, PowersAreExact) {
  EXPECT_LE(rel_err(hydro_gamma, g), flt_eps);
  EXPECT_LE(rel_err(hydro_gamma_minus_one, g - 1), flt_eps);
  EXPECT_LE(rel_err(hydro_one_over_gamma_minus_one, 1 / (g - 1)), flt_eps);
  EXPECT_LE(rel_err(hydro_one_over_gamma, 1 / g), flt_eps);
  for (double lx = -30; lx <= 30; lx += 0.37) {
    const float x = float(std::pow(10., lx));
    const double xd = x;
    if (std::pow(xd, g) < 1e38 && std::pow(xd, g) > 1e-37) {
      EXPECT_LE(rel_err(pow_gamma(x), std::pow(xd, g)), 4 * flt_eps) << x;
      EXPECT_LE(rel_err(pow_minus_gamma(x), std::pow(xd, -g)), 4 * flt_eps) << x;
    }
    EXPECT_LE(rel_err(pow_gamma_minus_one(x), std::pow(xd, g - 1)), 4 * flt_eps) << x;
    EXPECT_LE(rel_err(pow_minus_gamma_minus_one(x), std::pow(xd, 1 - g)), 4 * flt_eps) << x;
    EXPECT_LE(rel_err(pow_one_over_gamma(x), std::pow(xd, 1 / g)), 4 * flt_eps) << x;
    if (std::pow(xd, 1 / (g - 1)) < 1e38 && std::pow(xd, 1 / (g - 1)) > 1e-37) {
      EXPECT_LE(rel_err(pow_one_over_gamma_minus_one(x), std::pow(xd, 1 / (g - 1))),
                4 * flt_eps)
          << x;
    }
  }
}

/* The unit conversion used throughout: cgs internal units. */
TEST_F(GasEos, UnitConversionFactors) {
  EXPECT_DOUBLE_EQ(eos_internal_to_si(eos_quantity_density), 1e3);
  EXPECT_DOUBLE_EQ(eos_internal_to_si(eos_quantity_specific_energy), 1e-4);
  EXPECT_DOUBLE_EQ(eos_internal_to_si(eos_quantity_pressure), 0.1);
  EXPECT_DOUBLE_EQ(eos_internal_to_si(eos_quantity_velocity), 1e-2);
  EXPECT_DOUBLE_EQ(eos_internal_to_si(eos_quantity_temperature), 1.);
  EXPECT_DOUBLE_EQ(eos_internal_to_si(eos_quantity_specific_entropy), 1e-4);
  EXPECT_DOUBLE_EQ(eos_internal_to_si(eos_quantity_time), 1.);
  EXPECT_DOUBLE_EQ(eos_internal_units()->UnitMass_in_cgs, 1.);
}

}  // namespace
