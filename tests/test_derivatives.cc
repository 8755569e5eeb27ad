/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit tests: u(rho, T) and the derivatives of the C API
 *   gas_dP_drho_from_internal_energy              dP/drho|_u
 *   gas_dP_du_from_internal_energy                dP/du|_rho
 *   gas_gruneisen_parameter_from_internal_energy  Gamma = (1/rho) dP/du|_rho
 *   gas_bulk_modulus_from_internal_energy         K_s = rho c_s^2
 *   gas_specific_heat_from_internal_energy        c_v = du/dT|_rho
 * for every family of the configured EoS.
 *
 * Consistency with P and T (tolerance kFdTolerance relative, plus the
 * rounding noise of the differences):
 *  - ideal gas: second-order one-sided differences of P and T (of the
 *    side whose formula branch holds the state: one of the two sides);
 *  - Tillotson: the same differences of SWIFT's P in double (til_P_d, the
 *    formula behind every kernel but the float P, which equals it to
 *    1.1 FLT_EPSILON of its terms, doc/tillotson.md);
 *  - tables: at the centre of a table cell, centred differences of ln P
 *    and ln T in ln rho and ln u within the cell (ln P and ln T are linear
 *    there, so the difference has no truncation error); the resampled grid
 *    (linear in rho and u in a cell): the same in rho and u.
 * Gamma is dP/du / rho and K_s is rho c_s^2 to float rounding; closed
 * forms are checked where they exist (ideal gas, synthetic ideal-gas
 * tables); NaN inputs give NaN (ideal gas, Tillotson) or what the family's
 * P kernel gives (tables: they share its policy). */
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <random>
#include <string>
#include <vector>

#include "adiabatic_index.h"
#include "eos.h"
#include "eos/module.hpp"
#include "equation_of_state.h"
#include "test_util.hpp"

namespace {

using eoskit::test::rel_err;

constexpr double kFdTolerance = 1e-4;
constexpr double kNoiseUlp = 4;
/* Relative steps of the one-sided differences: about the cube root of the
 * precision (float, double). */
constexpr double kStepFloat = 1. / 4096, kStepDouble = 1. / 131072;

using Derivatives = eoskit::test::CleanEos;

#if defined(EOS_PLANETARY)
#define CALL(fn, a, b, id) fn(a, b, (enum eos_planetary_material_id)(id))
#else
#define CALL(fn, a, b, id) ((void)(id), fn(a, b))
#endif

double ulp(double x, double eps) { return std::fabs(x) * eps + 1e-300; }

/* f'(x0) from x0, x1 = x0 + s h, x2 = x0 + 2 s h (s = +1 forward, -1
 * backward; float or double x), second order, and the bound on its
 * rounding noise (kNoiseUlp ulp of each f, at precision eps). */
template <class X, class F>
void one_sided(F f, X x0, int s, double eps, double *d, double *noise) {
  const double step = eps > 1e-10 ? kStepFloat : kStepDouble;
  const X x1 = X(x0 * (1. + s * step)), x2 = X(x0 * (1. + 2 * s * step));
  const double h1 = double(x1) - x0, h2 = double(x2) - x1;
  const double f0 = f(x0), f1 = f(x1), f2 = f(x2);
  const double c0 = -(2 * h1 + h2) / (h1 * (h1 + h2)), c1 = (h1 + h2) / (h1 * h2),
               c2 = -h1 / (h2 * (h1 + h2));
  *d = c0 * f0 + c1 * f1 + c2 * f2;
  *noise = kNoiseUlp * (std::fabs(c0) * ulp(f0, eps) + std::fabs(c1) * ulp(f1, eps) +
                        std::fabs(c2) * ulp(f2, eps));
}

/* The relative excess of |d - f'| over the noise, the better of the two
 * one-sided differences. */
template <class X, class F>
double excess_one_sided(double d, F f, X x, double eps) {
  double best = HUGE_VAL;
  for (int s : {1, -1}) {
    double fd, noise;
    one_sided(f, x, s, eps, &fd, &noise);
    best = std::min(best, std::max(0., std::fabs(d - fd) - noise) /
                              std::max({std::fabs(d), std::fabs(fd), 1e-300}));
  }
  return best;
}

/* The relative excess of |g - (f(x + h) - f(x - h)) / 2h| over the noise
 * of the difference, for a float f whose rounding error is noise(value). */
template <class F, class N>
double excess_centred(double g, F f, double x, double h, N noise) {
  const double fp = f(x + h), fm = f(x - h);
  const double fd = (fp - fm) / (2 * h);
  const double nz = (noise(fp) + noise(fm)) / (2 * h);
  return std::max(0., std::fabs(g - fd) - nz) / std::max({std::fabs(g), std::fabs(fd), 1e-300});
}

struct Worst {
  double P_rho = 0, P_u = 0, cv = 0, gamma = 0, K = 0;
  long n = 0, bad = 0;
  /* Adds the three relative excesses of one state; false if one is out. */
  bool add(double e_rho, double e_u, double e_cv) {
    ++n;
    P_rho = std::max(P_rho, e_rho);
    P_u = std::max(P_u, e_u);
    cv = std::max(cv, e_cv);
    return e_rho <= kFdTolerance && e_u <= kFdTolerance && e_cv <= kFdTolerance;
  }
};

/* The new functions of material id at (rho, u). */
struct Derivs {
  double P, P_rho, P_u, G, K, cv, c, T;
  Derivs(int id, float rho, float u) {
    P = CALL(gas_pressure_from_internal_energy, rho, u, id);
    P_rho = CALL(gas_dP_drho_from_internal_energy, rho, u, id);
    P_u = CALL(gas_dP_du_from_internal_energy, rho, u, id);
    G = CALL(gas_gruneisen_parameter_from_internal_energy, rho, u, id);
    K = CALL(gas_bulk_modulus_from_internal_energy, rho, u, id);
    cv = CALL(gas_specific_heat_from_internal_energy, rho, u, id);
    c = CALL(gas_soundspeed_from_internal_energy, rho, u, id);
    T = CALL(gas_temperature_from_internal_energy, rho, u, id);
  }
};

/* Gamma = dP/du / rho and K_s = rho c_s^2, to float rounding. */
bool identities(int id, float rho, float u, const Derivs &v, Worst &w) {
  const double eG = v.G == v.P_u / rho ? 0. : std::fabs(v.G - v.P_u / rho) / std::fabs(v.G);
  const double eK = rel_err(v.K, double(rho) * v.c * v.c);
  w.gamma = std::max(w.gamma, eG);
  w.K = std::max(w.K, eK);
  const bool ok = eG < 4 * FLT_EPSILON && eK < 4 * FLT_EPSILON;
  if (!ok && w.bad++ < 5)
    ADD_FAILURE() << "material " << id << " at rho " << rho << ", u " << u << ": Gamma " << v.G
                  << ", dP/du / rho " << v.P_u / rho << ", K_s " << v.K << ", rho c_s^2 "
                  << double(rho) * v.c * v.c;
  return ok;
}

void fail_state(int id, float rho, float u, const Derivs &v, Worst &w, const char *how) {
  if (w.bad++ < 5)
    ADD_FAILURE() << "material " << id << " at rho " << rho << ", u " << u << " (" << how
                  << "): P " << v.P << ", dP/drho " << v.P_rho << ", dP/du " << v.P_u << ", T "
                  << v.T << ", c_v " << v.cv;
}

/* Analytic families: one-sided differences of P(rho, u) (given, float or
 * double) and of the float T. */
template <class X, class PF>
void check_analytic(int id, float rho, float u, PF P, double eps, Worst &w, bool check_cv = true) {
  const Derivs v(id, rho, u);
  identities(id, rho, u, v, w);
  const double e_rho = excess_one_sided(v.P_rho, [&](X r) { return P(r, X(u)); }, X(rho), eps);
  const double e_u = excess_one_sided(v.P_u, [&](X e) { return P(X(rho), e); }, X(u), eps);
  const double e_cv =
      check_cv ? excess_one_sided(1. / v.cv,
                                  [&](float e) {
                                    return double(CALL(gas_temperature_from_internal_energy, rho, e, id));
                                  },
                                  u, FLT_EPSILON)
               : 0.;
  if (!w.add(e_rho, e_u, e_cv)) fail_state(id, rho, u, v, w, "one-sided differences");
}

#if defined(EOS_PLANETARY)
/* Log-interpolated tables at (x, y) = (ln rho, ln u), the centre of a cell
 * of half-widths hx, hy: centred differences of ln P and ln T, whose float
 * noise is about (|ln f| + 4) FLT_EPSILON plus the input's log rounding. */
void check_log_cell(int id, double x, double y, double hx, double hy, Worst &w) {
  const float rho = float(std::exp(x)), u = float(std::exp(y));
  const Derivs v(id, rho, u);
  identities(id, rho, u, v, w);
  if (!(v.P > 0.f) || !(v.T > 0.f)) return;
  auto lnP = [&](double xr, double yu) {
    return std::log(double(CALL(gas_pressure_from_internal_energy, float(std::exp(xr)),
                                float(std::exp(yu)), id)));
  };
  auto lnT = [&](double yu) {
    return std::log(double(CALL(gas_temperature_from_internal_energy, rho, float(std::exp(yu)), id)));
  };
  const double s_rho = v.P_rho * rho / v.P, s_u = v.P_u * u / v.P, s_T = u / (v.cv * v.T);
  auto noise_x = [&](double f) { return (std::fabs(f) + std::fabs(s_rho * x) + 4) * 2 * FLT_EPSILON; };
  auto noise_y = [&](double f) { return (std::fabs(f) + std::fabs(s_u * y) + 4) * 2 * FLT_EPSILON; };
  auto noise_T = [&](double f) { return (std::fabs(f) + std::fabs(s_T * y) + 4) * 2 * FLT_EPSILON; };
  const double e_rho = excess_centred(s_rho, [&](double xr) { return lnP(xr, y); }, x, hx, noise_x);
  const double e_u = excess_centred(s_u, [&](double yu) { return lnP(x, yu); }, y, hy, noise_y);
  const double e_cv = excess_centred(s_T, lnT, y, hy, noise_T);
  if (!w.add(e_rho, e_u, e_cv)) fail_state(id, rho, u, v, w, "centred differences in the cell");
}

/* The resampled grid at the centre (rho, u) of a cell of half-widths hr,
 * hu: P and T are linear in rho and in u there. */
void check_linear_cell(int id, float rho, float u, double hr, double hu, Worst &w) {
  /* Only cells inside the table: beyond its edge the kernels leave the grid. */
  for (int k = -1; k <= 1; k += 2)
    if (gas_out_of_table_from_internal_energy(float(rho + k * hr), u, (enum eos_planetary_material_id)id) ||
        gas_out_of_table_from_internal_energy(rho, float(u + k * hu), (enum eos_planetary_material_id)id))
      return;
  const Derivs v(id, rho, u);
  identities(id, rho, u, v, w);
  auto noise = [](double f) { return kNoiseUlp * ulp(f, FLT_EPSILON); };
  auto P_rho = [&](double r) { return double(CALL(gas_pressure_from_internal_energy, float(r), u, id)); };
  auto P_u = [&](double e) { return double(CALL(gas_pressure_from_internal_energy, rho, float(e), id)); };
  auto T_u = [&](double e) { return double(CALL(gas_temperature_from_internal_energy, rho, float(e), id)); };
  const double e_rho = excess_centred(v.P_rho, P_rho, rho, hr, noise);
  const double e_u = excess_centred(v.P_u, P_u, u, hu, noise);
  const double e_cv = excess_centred(1. / v.cv, T_u, u, hu, noise);
  if (!w.add(e_rho, e_u, e_cv)) fail_state(id, rho, u, v, w, "resampled cell");
}

/* Centres of n random cells of an HM80 table: check(x, y, hx, hy) with
 * x = ln rho, y = ln u and quarter-cell steps. */
template <class Check>
void hm80_cells(const HM80_params &m, int n, unsigned seed, Check check) {
  std::mt19937 g(seed);
  for (int k = 0; k < n; ++k) {
    const int i = int(g() % unsigned(m.num_rho - 1)), j = int(g() % unsigned(m.num_u - 1));
    check(m.log_rho_min + (i + 0.5) * double(m.log_rho_step),
          m.log_u_min + (j + 0.5) * double(m.log_u_step), 0.25 * m.log_rho_step,
          0.25 * m.log_u_step);
  }
}

/* Centres of n random cells of a SESAME-style table: an interior density
 * interval, and in ln u an interval between consecutive knots of its two
 * rows (the interpolant's kinks in u), inside both rows' ranges. */
template <class Check>
void sesame_cells(const SESAME_params &m, int n, unsigned seed, Check check) {
  std::mt19937 g(seed);
  const int nT = m.num_T;
  for (int k = 0, tries = 0; k < n && tries < 100 * n; ++tries) {
    const int i = 1 + int(g() % unsigned(m.num_rho - 3));
    const float *r1 = m.log_u + i * nT, *r2 = r1 + nT;
    std::vector<double> knots(r1 + 1, r1 + nT);
    knots.insert(knots.end(), r2 + 1, r2 + nT);
    std::sort(knots.begin(), knots.end());
    const double lo = std::max(r1[1], r2[1]), hi = std::min(r1[nT - 1], r2[nT - 1]);
    const size_t j = g() % (knots.size() - 1);
    const double a = knots[j], b = knots[j + 1];
    if (!(a >= lo && b <= hi && b - a > 1e-3)) continue;
    const double x0 = m.log_rho[i], x1 = m.log_rho[i + 1];
    if (!(x1 - x0 > 1e-3)) continue;
    check(0.5 * (x0 + x1), 0.5 * (a + b), 0.25 * (x1 - x0), 0.25 * (b - a));
    ++k;
  }
}

float from_bits(uint32_t b) {
  float x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

/* Centres of n random cells of the resampled grid: check(rho, u, hr, hu). */
template <class Check>
void resampled_cells(const SESAME_params &m, int n, unsigned seed, Check check) {
  std::mt19937 g(seed);
  const uint32_t ni = m.rs_rho_nb >> m.rs_shift, nj = m.rs_u_nb >> m.rs_shift;
  const uint32_t half = uint32_t(1) << (m.rs_shift - 1);
  for (int k = 0; k < n; ++k) {
    const uint32_t i = g() % ni, j = g() % nj;
    const uint32_t br = m.rs_rho_b0 + (i << m.rs_shift), bu = m.rs_u_b0 + (j << m.rs_shift);
    const float r0 = from_bits(br), r1 = from_bits(br + 2 * half);
    const float u0 = from_bits(bu), u1 = from_bits(bu + 2 * half);
    check(from_bits(br + half), from_bits(bu + half), 0.25 * (double(r1) - r0),
          0.25 * (double(u1) - u0));
  }
}
#endif

void report(const char *what, const Worst &w) {
  std::printf(
      "[ derivs ] %-28s %6ld states: excess over noise, worst of the better side: dP/drho "
      "%.1e, dP/du %.1e, 1/c_v %.1e; Gamma %.1e, K_s %.1e\n",
      what, w.n, w.P_rho, w.P_u, w.cv, w.gamma, w.K);
  EXPECT_EQ(w.bad, 0) << what;
}

/* rho, u log-uniform in [rho_lo, rho_hi] x [u_lo, u_hi]. */
template <class Check>
void random_states(unsigned seed, double rho_lo, double rho_hi, double u_lo, double u_hi, int n,
                   Check check) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> U(0, 1);
  for (int k = 0; k < n; ++k) {
    const float rho = float(rho_lo * std::pow(rho_hi / rho_lo, U(g)));
    const float u = float(u_lo * std::pow(u_hi / u_lo, U(g)));
    check(rho, u);
  }
}

#if defined(EOS_PLANETARY)
/* The new functions of material id for NaN in either input: NaN if the
 * family propagates NaN itself (ideal gas, Tillotson), else NaN exactly
 * where P gives NaN (the tables share their P kernel's policy), a finite
 * number otherwise. */
void expect_nan_policy(int id, bool propagates) {
  const float others[] = {1.f, 1e3f, 0.f, -1.f, FLT_MAX, INFINITY, -INFINITY};
  for (float x : others)
    for (int side = 0; side < 2; ++side) {
      const float a = side ? x : NAN, b = side ? NAN : x;
      const bool P_nan = propagates || std::isnan(CALL(gas_pressure_from_internal_energy, a, b, id));
      const float r[] = {CALL(gas_dP_drho_from_internal_energy, a, b, id),
                         CALL(gas_dP_du_from_internal_energy, a, b, id),
                         CALL(gas_gruneisen_parameter_from_internal_energy, a, b, id),
                         CALL(gas_bulk_modulus_from_internal_energy, a, b, id),
                         CALL(gas_specific_heat_from_internal_energy, a, b, id)};
      for (float v : r)
        EXPECT_TRUE(P_nan ? std::isnan(v) : std::isfinite(v))
            << "material " << id << " at (" << a << ", " << b << "): " << v;
      const bool PT_nan =
          propagates || std::isnan(CALL(gas_pressure_from_density_and_temperature, a, b, id));
      const float uT = CALL(gas_internal_energy_from_density_and_temperature, a, b, id);
      EXPECT_TRUE(PT_nan ? std::isnan(uT) : std::isfinite(uT))
          << "material " << id << " u(rho, T) at (" << a << ", " << b << "): " << uT;
    }
}

/* Finite, and the signs physics gives, for every pair of special values. */
void expect_finite_for_specials(int id) {
  const float v[] = {0.f, -0.f, FLT_MIN, 1e-30f, 1.f, 1e3f, 1e10f, 1e30f, FLT_MAX, INFINITY,
                     -1.f, -FLT_MAX, -INFINITY};
  for (float a : v)
    for (float b : v) {
      const float r[] = {CALL(gas_dP_drho_from_internal_energy, a, b, id),
                         CALL(gas_dP_du_from_internal_energy, a, b, id),
                         CALL(gas_gruneisen_parameter_from_internal_energy, a, b, id),
                         CALL(gas_bulk_modulus_from_internal_energy, a, b, id),
                         CALL(gas_specific_heat_from_internal_energy, a, b, id),
                         CALL(gas_internal_energy_from_density_and_temperature, a, b, id)};
      const char *names[] = {"dP/drho", "dP/du", "Gamma", "K_s", "c_v", "u(rho,T)"};
      for (int k = 0; k < 6; ++k)
        EXPECT_TRUE(std::isfinite(r[k])) << names[k] << ", material " << id << " (" << a << ", " << b << "): " << r[k];
      EXPECT_GE(r[3], 0.f) << "K_s, material " << id << " (" << a << ", " << b << ")";
      EXPECT_GE(r[4], 0.f) << "c_v, material " << id << " (" << a << ", " << b << ")";
    }
}

#endif /* EOS_PLANETARY */

#if !defined(EOS_PLANETARY)

TEST_F(Derivatives, GasClosedFormsAndDifferences) {
#if defined(EOS_ISOTHERMAL_GAS)
  ASSERT_EQ(eoskit::test::init_from_yaml("EoS:\n  isothermal_internal_energy: 3\n"), EOS_SUCCESS)
      << eos_last_error_message();
  const float u_iso = 3.f;
#else
  ASSERT_EQ(eos_init(nullptr), EOS_SUCCESS) << eos_last_error_message();
#endif
  const float cv = eos.idg.internal_energy_per_temperature;
  auto gas_P = [](float r, float e) { return double(gas_pressure_from_internal_energy(r, e)); };
  Worst w;
  random_states(5, 1e-3, 1e3, 1e-1, 1e9, 2000, [&](float rho, float u) {
#if defined(EOS_ISOTHERMAL_GAS)
    EXPECT_EQ(gas_dP_drho_from_internal_energy(rho, u), hydro_gamma_minus_one * u_iso);
    EXPECT_EQ(gas_dP_du_from_internal_energy(rho, u), 0.f);
    EXPECT_EQ(gas_gruneisen_parameter_from_internal_energy(rho, u), 0.f);
    EXPECT_EQ(gas_internal_energy_from_density_and_temperature(rho, u), u_iso);
    check_analytic<float>(0, rho, u, gas_P, FLT_EPSILON, w, /* T does not depend on u */ false);
#else
    EXPECT_EQ(gas_dP_drho_from_internal_energy(rho, u), hydro_gamma_minus_one * u);
    EXPECT_EQ(gas_dP_du_from_internal_energy(rho, u), hydro_gamma_minus_one * rho);
    EXPECT_EQ(gas_gruneisen_parameter_from_internal_energy(rho, u), hydro_gamma_minus_one);
    EXPECT_LT(rel_err(gas_bulk_modulus_from_internal_energy(rho, u),
                      hydro_gamma_d * (hydro_gamma_d - 1) * rho * u), 4 * FLT_EPSILON);
    const float T = gas_temperature_from_internal_energy(rho, u);
    EXPECT_LT(rel_err(gas_internal_energy_from_density_and_temperature(rho, T), u), 4 * FLT_EPSILON);
    check_analytic<float>(0, rho, u, gas_P, FLT_EPSILON, w);
#endif
    EXPECT_EQ(gas_specific_heat_from_internal_energy(rho, u), cv);
  });
  report(EOSKIT_EOS_NAME, w);
  for (float x : {1.f, 0.f, INFINITY}) {
    EXPECT_TRUE(std::isnan(gas_dP_drho_from_internal_energy(NAN, x)));
    EXPECT_TRUE(std::isnan(gas_dP_du_from_internal_energy(x, NAN)));
    EXPECT_TRUE(std::isnan(gas_gruneisen_parameter_from_internal_energy(NAN, x)));
    EXPECT_TRUE(std::isnan(gas_specific_heat_from_internal_energy(x, NAN)));
  }
}

#else /* planetary */

int init_ids(const std::string &yaml, std::vector<int> ids, const std::string &dir = "") {
  eoskit::test::TempFile f(yaml);
  eos_init_options o{};
  o.parameter_file = f.c_str();
  o.table_directory = dir.empty() ? nullptr : dir.c_str();
  o.material_ids = ids.data();
  o.num_material_ids = ids.size();
  return eos_init_with_options(&o);
}

TEST_F(Derivatives, IdealGasAndTillotson) {
  ASSERT_EQ(init_ids("EoS: {}\n", {0, 100, 101, 102, 103, 104}), EOS_SUCCESS)
      << eos_last_error_message();
  {
    Worst w;
    random_states(1, 1e-3, 1e3, 1e-1, 1e9, 2000, [&](float rho, float u) {
      EXPECT_EQ(gas_dP_drho_from_internal_energy(rho, u, eos_planetary_id_idg_def),
                hydro_gamma_minus_one * u);
      EXPECT_EQ(gas_gruneisen_parameter_from_internal_energy(rho, u, eos_planetary_id_idg_def),
                hydro_gamma_minus_one);
      check_analytic<float>(0, rho, u, [](float r, float e) {
        return double(gas_pressure_from_internal_energy(r, e, eos_planetary_id_idg_def));
      }, FLT_EPSILON, w);
    });
    report("ideal gas (0)", w);
  }
  for (int id : {100, 101, 102, 103, 104}) {
    const Til_params &m = eos_planetary_material(id)->p.Til;
    Worst w;
    long thermo = 0;
    random_states(10 + id, 0.5 * m.rho_0, 5. * m.rho_0, 0.01 * m.u_iv, 3. * m.u_cv, 3000,
                  [&](float rho, float u) {
      const auto mid = (enum eos_planetary_material_id)id;
      /* Below the cold curve T is floored at 0 (c_v stays C_V). */
      const bool warm = gas_temperature_from_internal_energy(rho, u * (1.f - 3.f * float(kStepFloat)), mid) > 0.f;
      check_analytic<double>(id, rho, u, [&](double r, double e) {
        return til_P_d(&m, r, e, nullptr, nullptr);
      }, DBL_EPSILON, w, warm);
      /* c_s^2 = dP/drho + P / rho^2 dP/du, where c_s is above its floor. */
      const double P = gas_pressure_from_internal_energy(rho, u, mid);
      const double K = gas_bulk_modulus_from_internal_energy(rho, u, mid);
      const double K_thermo = rho * (gas_dP_drho_from_internal_energy(rho, u, mid) +
                                     P / (double(rho) * rho) * gas_dP_du_from_internal_energy(rho, u, mid));
      if (K > 1.01 * rho * m.c_s_min * m.c_s_min) {
        EXPECT_LT(rel_err(K, K_thermo), 1e-5) << id << " " << rho << " " << u;
        ++thermo;
      }
      /* u(rho, T) is the u that P(rho, T) evaluates P at. */
      const float T = gas_temperature_from_internal_energy(rho, u, mid);
      const float uT = gas_internal_energy_from_density_and_temperature(rho, T, mid);
      EXPECT_EQ(gas_pressure_from_density_and_temperature(rho, T, mid),
                gas_pressure_from_internal_energy(rho, uT, mid));
      if (T > 0.f) {
        EXPECT_LT(rel_err(uT, u), 1e-5) << id << " " << rho << " " << u;
      }
    });
    EXPECT_GT(thermo, 1000);
    report(("Tillotson " + std::to_string(id)).c_str(), w);
    expect_nan_policy(id, true);
  }
  expect_nan_policy(0, true);
}

/* Synthetic ideal-gas tables (u = c_v T, P = (g - 1) rho u): log P is
 * linear in (log rho, log u), so the interpolants' derivatives are the
 * closed forms. */
constexpr double kG = 5. / 3., kCv = 1e4;

std::string hm80_ideal_gas(double lr0, double lr1, double lu0, double lu1, int n) {
  std::ostringstream o;
  o.precision(10);
  o << std::scientific;
  for (int k = 0; k < 11; ++k) o << "# synthetic ideal-gas HM80 table\n";
  o << 20230710 << "\n" << lr0 << " " << lr1 << " " << n << " " << lu0 << " " << lu1 << " " << n << "\n";
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double rho = std::exp(lr0 + (lr1 - lr0) * i / (n - 1));
        const double u = std::exp(lu0 + (lu1 - lu0) * j / (n - 1));
        o << (pass == 0 ? (kG - 1) * rho * u : u / kCv) << " ";
      }
      o << "\n";
    }
  return o.str();
}

std::string sesame_ideal_gas() {
  std::vector<double> rho = {0}, T = {0};
  for (int i = 0; i < 40; ++i) rho.push_back(std::pow(10., -3 + 7. * i / 39));
  for (int j = 0; j < 36; ++j) T.push_back(std::pow(10., 1 + 4. * j / 35));
  return eoskit::test::sesame_table_text("synthetic ideal-gas table", 20240101, rho, T,
                                         [&](size_t i, size_t j) {
    const double u = kCv * T[j];
    return std::array<double, 4>{u, (kG - 1) * rho[i] * u, std::sqrt(kG * (kG - 1) * u),
                                 kCv * std::log(T[j]) - (kG - 1) * kCv * std::log(rho[i] + 1e-300)};
  });
}

TEST_F(Derivatives, SyntheticIdealGasTables) {
  eoskit::test::TempFile hm(hm80_ideal_gas(-6.9, 9.2, 9.2, 20.7, 60), ".txt");
  eoskit::test::TempFile ses(sesame_ideal_gas(), ".txt");
  for (int cpo : {0, 16}) {
    eos_clean();
    ASSERT_EQ(init_ids("EoS:\n  planetary_HM80_rock_table_file: " + hm.path() +
                           "\n  planetary_custom_0_table_file: " + ses.path() +
                           "\n  table_resample_cells_per_octave: " + std::to_string(cpo) + "\n",
                       {202, 900}),
              EOS_SUCCESS)
        << eos_last_error_message();
    for (int id : {202, 900}) {
      const auto mid = (enum eos_planetary_material_id)id;
      Worst w;
      double closed = 0;
      const double lr0 = id == 202 ? -6.8 : std::log(2e-3), lr1 = id == 202 ? 9.1 : std::log(5e3);
      const SESAME_params *rs = id == 900 && cpo ? &eos_planetary_material(id)->p.SESAME : nullptr;
      random_states(id + cpo, std::exp(lr0), std::exp(lr1), kCv * 20, kCv * 5e4, 3000,
                    [&](float rho, float u) {
        identities(id, rho, u, Derivs(id, rho, u), w);
        closed = std::max({closed, rel_err(gas_dP_drho_from_internal_energy(rho, u, mid), (kG - 1) * u),
                           rel_err(gas_dP_du_from_internal_energy(rho, u, mid), (kG - 1) * rho),
                           rel_err(gas_gruneisen_parameter_from_internal_energy(rho, u, mid), kG - 1),
                           rel_err(gas_specific_heat_from_internal_energy(rho, u, mid), kCv)});
        if (cpo) return; /* u(rho, T) inverts the exact T, not the grid's */
        const float T = gas_temperature_from_internal_energy(rho, u, mid);
        const float uT = gas_internal_energy_from_density_and_temperature(rho, T, mid);
        EXPECT_LT(rel_err(uT, u), 1e-5) << id << " " << rho << " " << u;
        EXPECT_LT(rel_err(gas_pressure_from_density_and_temperature(rho, T, mid),
                          gas_pressure_from_internal_energy(rho, uT, mid)), 1e-5);
      });
      auto log_cell = [&](double x, double y, double hx, double hy) { check_log_cell(id, x, y, hx, hy, w); };
      if (rs)
        resampled_cells(*rs, 2000, id, [&](float rho, float u, double hr, double hu) {
          /* Cells where the grid missed the exact kernel take the exact
           * path (rs_exact): P is SWIFT's log-bilinear interpolant there,
           * not linear in the cell, and is checked by sesame_cells below. */
          int k;
          float tr, tu;
          if (sesame_rs_cell(rs, rho, u, &k, &tr, &tu) &&
              (rs->rs_exact[k] & (SESAME_RS_EXACT_P | SESAME_RS_EXACT_T)))
            return;
          check_linear_cell(id, rho, u, hr, hu, w);
        });
      if (rs) sesame_cells(*rs, 2000, id, log_cell);
      else if (id == 202)
        hm80_cells(eos_planetary_material(id)->p.HM80, 2000, id, log_cell);
      else
        sesame_cells(eos_planetary_material(id)->p.SESAME, 2000, id, log_cell);
      /* The resampled grid interpolates P, T linearly in (rho, u): its
       * derivatives are those of that interpolant, off the closed forms by
       * its interpolation error. */
      EXPECT_LT(closed, cpo ? 3e-2 : 1e-4) << id;
      char what[64];
      std::snprintf(what, sizeof what, "synthetic %s %d%s", id == 202 ? "HM80" : "SESAME", id,
                    cpo ? ", resampled" : "");
      std::printf("[ derivs ] %s: closed forms to %.1e\n", what, closed);
      report(what, w);
      expect_nan_policy(id, false);
      expect_finite_for_specials(id);
    }
  }
}

TEST_F(Derivatives, MirroredTables) {
  EOSKIT_NEED_TABLES("HM80_HHe.txt", "HM80_ice.txt", "HM80_rock.txt", "SESAME_iron_2140.txt",
                     "SESAME_basalt_7530.txt", "SESAME_water_7154.txt", "SS08_water.txt",
                     "CMS19_H.txt", "CMS19_He.txt", "CD21_HHe.txt");
  const std::string dir = eoskit::test::table_dir();
  const std::vector<int> ids = {200, 201, 202, 300, 301, 302, 303, 305, 306, 307};
  ASSERT_EQ(init_ids("EoS: {}\n", ids, dir), EOS_SUCCESS) << eos_last_error_message();
  for (int id : ids) {
    const eoskit::MaterialDomain d = eoskit::module::describe(id).domain;
    Worst w;
    auto log_cell = [&](double x, double y, double hx, double hy) { check_log_cell(id, x, y, hx, hy, w); };
    const eos_material *m = eos_planetary_material(id);
    if (m->family == eos_family_HM80)
      hm80_cells(m->p.HM80, 1500, id, log_cell);
    else
      sesame_cells(m->p.SESAME, 1500, id, log_cell);
    random_states(id, d.trho_lo, d.trho_hi, d.tu_lo, d.tu_hi, 1500,
                  [&](float rho, float u) { identities(id, rho, u, Derivs(id, rho, u), w); });
    report(("table " + std::to_string(id)).c_str(), w);
    expect_nan_policy(id, false);
    expect_finite_for_specials(id);
  }
}

#endif /* EOS_PLANETARY */

}  // namespace
