/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit reference formulas and transcriptions of SWIFT's planetary methods,
 * written independently of eoskit's kernels; shared by the tests
 * (test_table_families, test_swift_compat) and the accuracy and error
 * benchmarks (never part of the library).
 *
 *  - ref_P<T>():            SWIFT's Tillotson P(rho, u) in precision T (double or
 *                           long double), with the term magnitudes for error
 *                           budgets.  The reference for finite differences and
 *                           the cold-curve integration.
 *  - swift_til_cs<F>():     SWIFT's blended Til_soundspeed_from_internal_energy,
 *                           in F = float (what SWIFT computes) or double.
 *  - SwiftTil:              SWIFT's float Til_pressure_from_internal_energy, its
 *                           cold curve (set_Til_u_cold: 10^4 nodes, each 10^4
 *                           float Euler steps from rho_0; compute_fast_u_cold:
 *                           linear interpolation) and its bisection
 *                           Til_density_from_pressure_and_temperature (200
 *                           iterations at most, tolerance 0.001 rho_min).
 *                           Also its Til_temperature_from_internal_energy and,
 *                           as a cost model, the same bisection for rho(P, u).
 *  - swift_hm80_lookup():   SWIFT's float hm80.h P(rho, u) (and T by the same
 *                           method), on a prepared log table.
 *  - SwiftSesame, SwiftHm80: SWIFT's table preparation and bilinear-in-log
 *                           P(rho, u), in double on SWIFT's float log tables.
 *  - swift_hm80_cs():       SWIFT's HM80_soundspeed_from_internal_energy in float,
 *                           from its bulk modulus, gamma, P floor and P(rho, u).
 * SWIFT's Tillotson cold curve is built in SI (before SWIFT converts units), so
 * the benchmark runs eoskit with SI internal units too. */
#ifndef EOSKIT_REFERENCE_SWIFT_REFERENCE_HPP
#define EOSKIT_REFERENCE_SWIFT_REFERENCE_HPP

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <vector>

#include "equation_of_state.h"
#include "tables/table_reader.hpp"

namespace swiftref {

/* ------------------------------------------------------------------------ */
/* Tillotson: parameters as numbers (from the loaded material, so that the
 * formulas, not the float rounding of the parameters, are compared).        */

struct TilNum {
  double rho_0, a, b, A, B, u_0, u_iv, u_cv, alpha, beta, eta_min, eta_zero, P_min, C_V;
};

inline TilNum til_num(const Til_params &p) {
  return {p.rho_0, p.a,     p.b,    p.A,       p.B,        p.u_0,   p.u_iv,
          p.u_cv,  p.alpha, p.beta, p.eta_min, p.eta_zero, p.P_min, p.C_V};
}

/* SWIFT's P(rho, u) in precision T; raw (no P_min floor) on request; the sum
 * of the term magnitudes goes to *scale. */
template <class T>
T ref_P(const TilNum &m, T rho, T u, bool floor = true, T *scale = nullptr) {
  const T eta = rho / (T)m.rho_0, mu = eta - 1, nu = 1 / eta - 1;
  const T w = u / ((T)m.u_0 * eta * eta) + 1;
  T Pc = ((T)m.a + (T)m.b / w) * rho * u + (T)m.A * mu + (T)m.B * mu * mu;
  T f = 1;
  if (eta < (T)m.eta_zero)
    f = 0;
  else if (eta < (T)m.eta_min)
    f = (eta - (T)m.eta_zero) / ((T)m.eta_min - (T)m.eta_zero);
  Pc *= f;
  using std::exp;
  using std::fabs;
  const T Eb = exp(-(T)m.beta * nu), Ea = exp(-(T)m.alpha * nu * nu);
  const T Pe = (T)m.a * rho * u + ((T)m.b * rho * u / w + (T)m.A * mu * Eb) * Ea;
  T P, sc;
  const T sc_c = (((T)m.a + (T)m.b) * rho * u + (T)m.A * (1 + eta) + (T)m.B * mu * mu);
  const T sc_e = (T)m.a * rho * u +
                 ((T)m.b * rho * u + (T)m.A * fabs(mu) * Eb * (1 + (T)m.beta * fabs(nu)) +
                  (T)m.A * eta) *
                     Ea * (1 + (T)m.alpha * nu * nu);
  if (1 < eta || u < (T)m.u_iv) {
    P = Pc;
    sc = sc_c;
  } else if (eta < 1 && (T)m.u_cv < u) {
    P = Pe;
    sc = sc_e;
  } else {
    P = ((u - (T)m.u_iv) * Pe + ((T)m.u_cv - u) * Pc) / ((T)m.u_cv - (T)m.u_iv);
    sc = sc_c + sc_e;
  }
  if (scale) *scale = sc;
  if (floor && P < (T)m.P_min) P = (T)m.P_min;
  return P;
}

/* The thermodynamic c^2 = dP/drho|_u + P/rho^2 dP/du|_rho by fourth-order
 * central differences in double (5 points, steps h_rho = 1e-4 rho,
 * h_u = 1e-4 max(u, 1e-3 u_0)); *scale: |dP/drho| + |P/rho^2 dP/du|. */
inline double fd_c2(const TilNum &m, double rho, double u, double *scale) {
  const double hr = 1e-4 * rho, hu = 1e-4 * std::fmax(u, 1e-3 * m.u_0);
  auto d = [](auto f, double h) {
    return (8 * (f(h) - f(-h)) - (f(2 * h) - f(-2 * h))) / (12 * h);
  };
  const double P = ref_P<double>(m, rho, u);
  const double Pr = d([&](double h) { return ref_P<double>(m, rho + h, u); }, hr);
  const double Pu = d([&](double h) { return ref_P<double>(m, rho, u + h); }, hu);
  *scale = std::fabs(Pr) + std::fabs(P / (rho * rho) * Pu);
  return Pr + P / (rho * rho) * Pu;
}

/* Is (rho, u) within a relative band of a branch boundary of P (eta = 1,
 * eta_min, eta_zero, u = u_iv, u_cv) or of the P_min floor? */
inline bool near_boundary(const TilNum &m, double rho, double u, double band) {
  const double eta = rho / m.rho_0;
  auto near = [&](double x, double x0) { return x0 > 0 && std::fabs(x - x0) <= band * x0; };
  if (near(eta, 1.) || near(eta, m.eta_min) || near(eta, m.eta_zero) || near(u, m.u_iv) ||
      near(u, m.u_cv))
    return true;
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (int sr = -1; sr <= 1; sr += 2)
    for (int su = -1; su <= 1; su += 2) {
      const double P = ref_P<double>(m, rho * (1 + sr * band), u * (1 + su * band), false);
      lo = std::fmin(lo, P);
      hi = std::fmax(hi, P);
    }
  return lo <= m.P_min * 1.0000001 + 1e-300 && hi >= m.P_min * 0.9999999;
}

enum TilRegion { region_cold = 0, region_hot, region_hybrid, region_taper };

inline TilRegion til_region(const TilNum &m, double rho, double u) {
  const double eta = rho / m.rho_0;
  if (eta > m.eta_zero && eta < m.eta_min) return region_taper;
  if (1 < eta || u < m.u_iv) return region_cold;
  if (eta < 1 && m.u_cv < u) return region_hot;
  return region_hybrid;
}

/* SWIFT's Til_soundspeed_from_internal_energy, operation for operation, in
 * precision F (float: what SWIFT computes). */
template <class F>
F swift_til_cs(const Til_params &p, F density, F u) {
  using std::exp;
  const F rho_0 = p.rho_0, a = p.a, b = p.b, A = p.A, B = p.B, u_0 = p.u_0;
  const F u_iv = p.u_iv, u_cv = p.u_cv, alpha = p.alpha, beta = p.beta;
  const F eta_min = p.eta_min, eta_zero = p.eta_zero;
  const F rho_0_inv = F(1) / rho_0;
  const F eta = density * rho_0_inv;
  const F rho_inv = F(1) / density;
  const F eta_sq = eta * eta;
  const F mu = eta - F(1);
  const F nu = F(1) / eta - F(1);
  const F w = u / (u_0 * eta_sq) + F(1);
  const F w_inv = F(1) / w;
  const F w_inv_sq = w_inv * w_inv;
  const F exp_beta = exp(-beta * nu);
  const F exp_alpha = exp(-alpha * nu * nu);
  F P_c, P_e, c_sq_c, c_sq_e, c_sq;
  P_c = (a + b * w_inv) * density * u + A * mu + B * mu * mu;
  if (eta < eta_zero) {
    P_c = F(0);
  } else if (eta < eta_min) {
    P_c *= (eta - eta_zero) / (eta_min - eta_zero);
  }
  c_sq_c = P_c * rho_inv * (F(1) + a + b * w_inv) +
           b * (w - F(1)) * w_inv_sq * (F(2) * u - P_c * rho_inv) +
           rho_inv * (A + B * (eta_sq - F(1)));
  P_e = a * density * u + (b * density * u * w_inv + A * mu * exp_beta) * exp_alpha;
  c_sq_e = P_e * rho_inv * (F(1) + a + b * w_inv * exp_alpha) +
           (b * density * u * w_inv_sq / eta_sq *
                (rho_inv / u_0 * (F(2) * u - P_e * rho_inv) + F(2) * alpha * nu * w * rho_0_inv) +
            A * rho_0_inv * (F(1) + mu / eta_sq * (beta + F(2) * alpha * nu - eta)) * exp_beta) *
               exp_alpha;
  if ((F(1) < eta) || (u < u_iv)) {
    c_sq = c_sq_c;
  } else if ((eta < F(1)) && (u_cv < u)) {
    c_sq = c_sq_e;
  } else {
    c_sq = ((u - u_iv) * c_sq_e + (u_cv - u) * c_sq_c) / (u_cv - u_iv);
  }
  c_sq = std::max(c_sq, A * rho_0_inv);
  return std::sqrt(c_sq);
}

/* SWIFT's float Tillotson functions for one material (SI, as SWIFT builds its
 * cold curve before converting units). */
struct SwiftTil {
  float rho_0, a, b, A, B, u_0, u_iv, u_cv, alpha, beta, eta_min, eta_zero, P_min, C_V;
  float rho_cold_min, rho_cold_max, rho_min, rho_max;
  std::vector<float> A1_u_cold; /* set_Til_u_cold */

  explicit SwiftTil(const Til_params &p)
      : rho_0(p.rho_0), a(p.a), b(p.b), A(p.A), B(p.B), u_0(p.u_0), u_iv(p.u_iv),
        u_cv(p.u_cv), alpha(p.alpha), beta(p.beta), eta_min(p.eta_min),
        eta_zero(p.eta_zero), P_min(p.P_min), C_V(p.C_V), rho_cold_min(p.rho_cold_min),
        rho_cold_max(p.rho_cold_max), rho_min(p.rho_min), rho_max(p.rho_max) {}

  /* Til_pressure_from_internal_energy. */
  float pressure(float density, float u) const {
    const float eta = density / rho_0;
    const float eta_sq = eta * eta;
    const float mu = eta - 1.f;
    const float nu = 1.f / eta - 1.f;
    const float w = u / (u_0 * eta_sq) + 1.f;
    const float w_inv = 1.f / w;
    float P_c, P_e, P;
    P_c = (a + b * w_inv) * density * u + A * mu + B * mu * mu;
    if (eta < eta_zero) {
      P_c = 0.f;
    } else if (eta < eta_min) {
      P_c *= (eta - eta_zero) / (eta_min - eta_zero);
    }
    P_e = a * density * u + (b * density * u * w_inv + A * mu * expf(-beta * nu)) *
                                expf(-alpha * nu * nu);
    if ((1.f < eta) || (u < u_iv)) {
      P = P_c;
    } else if ((eta < 1.f) && (u_cv < u)) {
      P = P_e;
    } else {
      P = ((u - u_iv) * P_e + (u_cv - u) * P_c) / (u_cv - u_iv);
    }
    if (P < P_min) P = P_min;
    return P;
  }

  /* compute_u_cold: N float Euler steps from rho_0 to density. */
  float compute_u_cold(float density) const {
    const int N = 10000;
    const float drho = (density - rho_0) / N;
    float x = rho_0;
    float u_cold = 1e-9;
    for (int i = 0; i < N; i++) {
      x += drho;
      u_cold += pressure(x, u_cold) * drho / (x * x);
    }
    return u_cold;
  }

  /* The density of SWIFT's node i (its float accumulation rho += drho). */
  static std::vector<float> node_densities() {
    const int N = 10000;
    std::vector<float> r(N);
    float rho = 100.f;
    const float drho = (100000.f - 100.f) / (N - 1);
    for (int i = 0; i < N; i++) {
      r[i] = rho;
      rho += drho;
    }
    return r;
  }

  /* set_Til_u_cold: 10^4 nodes on SWIFT's hard-coded 100 - 1e5 kg/m^3. */
  void set_u_cold() {
    const int N = 10000;
    const float rho_min_c = 100.f, rho_max_c = 100000.f;
    A1_u_cold.assign(N, 0.f);
    float rho = rho_min_c;
    const float drho = (rho_max_c - rho_min_c) / (N - 1);
    for (int i = 0; i < N; i++) {
      A1_u_cold[i] = compute_u_cold(rho);
      rho += drho;
    }
  }

  /* compute_fast_u_cold. */
  float fast_u_cold(float density) const {
    const int N = 10000;
    const float rmin = rho_cold_min, rmax = rho_cold_max;
    const float drho = (rmax - rmin) / (N - 1);
    const int ia = (int)((density - rmin) / drho), ib = ia + 1;
    float u_cold;
    if (ia >= 0 && ia < (N - 1)) {
      u_cold = A1_u_cold[ia];
      u_cold += ((A1_u_cold[ib] - A1_u_cold[ia]) / drho) * (density - rmin - ia * drho);
    } else if (density < rmin) {
      u_cold = A1_u_cold[0];
    } else {
      u_cold = A1_u_cold[N - 1];
      u_cold += ((A1_u_cold[N - 1] - A1_u_cold[N - 2]) / drho) * (density - rmax);
    }
    return u_cold;
  }

  /* Til_temperature_from_internal_energy: T = (u - u_cold(rho)) / C_V with
   * compute_fast_u_cold, floored at 0. */
  float temperature(float density, float u) const {
    const float u_cold = fast_u_cold(density);
    float T = (u - u_cold) / C_V;
    if (T < 0.f) T = 0.f;
    return T;
  }

  /* Til_pressure_from_temperature. */
  float pressure_from_temperature(float density, float T) const {
    const float u = fast_u_cold(density) + C_V * T;
    return pressure(density, u);
  }

  /* Til_density_from_pressure_and_temperature; *iterations: bisection steps
   * (cap 200); *error: SWIFT would call error() (P above P(rho_max, T)). */
  float density_from_pressure_and_temperature(float P, float T, int *iterations,
                                              bool *error) const {
    float r_min = rho_min;
    float r_max = rho_max;
    float rho_mid = (r_min + r_max) / 2.f;
    float Pmin, Pmid, Pmax;
    float P_des;
    const float tolerance = 0.001 * r_min;
    int counter = 0;
    const int max_counter = 200;
    float f0, f2;
    *error = false;
    if (P <= P_min) {
      P_des = P_min;
    } else {
      P_des = P;
    }
    Pmin = pressure_from_temperature(r_min, T);
    Pmid = pressure_from_temperature(rho_mid, T);
    Pmax = pressure_from_temperature(r_max, T);
    if (P_des < Pmin) P_des = Pmin;
    if (P_des >= Pmin && P_des <= Pmax) {
      while ((r_max - r_min) > tolerance && counter < max_counter) {
        Pmin = pressure_from_temperature(r_min, T);
        Pmid = pressure_from_temperature(rho_mid, T);
        Pmax = pressure_from_temperature(r_max, T);
        f0 = P_des - Pmin;
        f2 = P_des - Pmid;
        if ((f0 * f2) > 0) {
          r_min = rho_mid;
        } else {
          r_max = rho_mid;
        }
        rho_mid = (r_min + r_max) / 2.f;
        counter += 1;
      }
    } else {
      *error = true;
      *iterations = counter;
      return 0.f;
    }
    (void)Pmax;
    *iterations = counter;
    return rho_mid;
  }

  /* rho(P, u) by SWIFT's bisection loop of density_from_pressure_and_temperature
   * (three P evaluations per step, cap 200, tolerance 0.001 rho_min) on
   * P(rho, u) over [rho_min, rho_max]: the cost model of SWIFT's inverses for
   * the speed benchmark (SWIFT's own Til rho(P, u) was not available to
   * transcribe); 0 if P is outside [P(rho_min, u), P(rho_max, u)]. */
  float density_from_pressure_and_internal_energy(float P, float u, int *iterations) const {
    float r_min = rho_min, r_max = rho_max, rho_mid = (r_min + r_max) / 2.f;
    const float tolerance = 0.001 * r_min;
    const float P_des = P <= P_min ? P_min : P;
    int counter = 0;
    float Pmin = pressure(r_min, u), Pmax = pressure(r_max, u);
    if (!(P_des >= Pmin && P_des <= Pmax)) {
      *iterations = 0;
      return 0.f;
    }
    while ((r_max - r_min) > tolerance && counter < 200) {
      Pmin = pressure(r_min, u);
      const float Pmid = pressure(rho_mid, u);
      Pmax = pressure(r_max, u);
      if ((P_des - Pmin) * (P_des - Pmid) > 0)
        r_min = rho_mid;
      else
        r_max = rho_mid;
      rho_mid = (r_min + r_max) / 2.f;
      counter += 1;
    }
    (void)Pmax;
    *iterations = counter;
    return rho_mid;
  }
};

/* SWIFT's hm80.h lookup in float on a prepared log table t (log P for
 * HM80_pressure_from_internal_energy; the same method on log T for T):
 * idx = floor((log x - log x_min) / step), -1 -> 0, >= n - 1 -> n - 2,
 * bilinear in (log rho, log u), expf; 0 for u <= 0. */
inline float swift_hm80_lookup(const HM80_params &m, const float *t, float density, float u) {
  if (u <= 0.f) return 0.f;
  const float log_rho = logf(density), log_u = logf(u);
  int idx_rho = (int)floor((log_rho - m.log_rho_min) * m.inv_log_rho_step);
  int idx_u = (int)floor((log_u - m.log_u_min) * m.inv_log_u_step);
  if (idx_rho <= -1)
    idx_rho = 0;
  else if (idx_rho >= m.num_rho - 1)
    idx_rho = m.num_rho - 2;
  if (idx_u <= -1)
    idx_u = 0;
  else if (idx_u >= m.num_u - 1)
    idx_u = m.num_u - 2;
  const float intp_rho = (log_rho - m.log_rho_min - idx_rho * m.log_rho_step) * m.inv_log_rho_step;
  const float intp_u = (log_u - m.log_u_min - idx_u * m.log_u_step) * m.inv_log_u_step;
  const float L1 = t[idx_rho * m.num_u + idx_u], L2 = t[idx_rho * m.num_u + idx_u + 1];
  const float L3 = t[(idx_rho + 1) * m.num_u + idx_u], L4 = t[(idx_rho + 1) * m.num_u + idx_u + 1];
  const float L = (1.f - intp_rho) * ((1.f - intp_u) * L1 + intp_u * L2) +
                  intp_rho * ((1.f - intp_u) * L3 + intp_u * L4);
  return expf(L);
}

/* ------------------------------------------------------------------------ */
/* SWIFT's sesame.h preparation and P(rho, u), in double on SWIFT's float log
 * tables (the table values rounded to float, as SWIFT's fscanf("%f")).      */

struct SwiftSesame {
  int nr = 0, nT = 0;
  std::vector<double> lrho, lu, P;
  std::vector<char> flagged_P, flagged_u_row; /* entries eoskit repairs */
  double P_tiny = 0;

  explicit SwiftSesame(const eoskit::tables::SesameTable &t) : nr(t.num_rho), nT(t.num_T) {
    std::vector<float> rho(nr), u(t.u.size()), p(t.P.size());
    for (int i = 0; i < nr; ++i) rho[i] = (float)t.rho[i];
    if (rho[0] == 0) rho[0] = (float)(rho[1] * 1e-5);
    for (size_t k = 0; k < u.size(); ++k) {
      u[k] = (float)t.u[k];
      p[k] = (float)t.P[k];
    }
    flagged_P.assign(u.size(), 0);
    flagged_u_row.assign(nr, 0);
    for (int i = 0; i < nr; ++i)
      for (int j = 0; j < nT; ++j) {
        const size_t k = (size_t)i * nT + j;
        const double v = t.P[k];
        bool f = !std::isfinite(v) || v > 1e30;
        if (!f && j > 0 && j + 1 < nT) {
          const double a = t.P[k - 1], b = t.P[k + 1];
          if (a > 0 && b > 0 && v > 0)
            f = (v > 1e6 * a && v > 1e6 * b) || (1e6 * v < a && 1e6 * v < b);
        }
        flagged_P[k] = f;
        if (!std::isfinite(t.u[k])) flagged_u_row[i] = 1;
      }
    float u_tiny = FLT_MAX, Pt = FLT_MAX;
    for (int i = 0; i < nr; ++i)
      for (int j = nT - 1; j > 0; --j) {
        const size_t k = (size_t)i * nT + j;
        if (u[k] < u[k - 1]) u[k - 1] = u[k];
        if (u[k] < u_tiny && u[k] > 0) u_tiny = u[k];
        if (p[k] < Pt && p[k] > 0) Pt = p[k];
      }
    u_tiny *= 1e-3f;
    Pt *= 1e-3f;
    P_tiny = Pt;
    lrho.resize(nr);
    lu.resize(u.size());
    P.resize(u.size());
    for (int i = 0; i < nr; ++i) lrho[i] = logf(rho[i]);
    for (size_t k = 0; k < u.size(); ++k) {
      lu[k] = logf(u[k] <= 0 ? u_tiny : u[k]);
      P[k] = p[k] <= 0 ? Pt : p[k];
    }
  }

  static int find(double x, const double *a, int n) {
    int lo = 0, hi = n;
    while (hi - lo > 1) {
      const int mid = (hi + lo) / 2;
      if (a[mid] <= x)
        lo = mid;
      else
        hi = mid;
    }
    if (x < a[0]) return -1;
    if (a[n - 1] <= x) return n;
    return lo;
  }
  static int clampi(int i, int n) { return i <= -1 ? 0 : (i >= n ? n - 2 : i); }

  /* P; *touched: the stencil holds an entry eoskit repairs; *inside: no
   * extrapolation; *budget: the float rounding SWIFT's single-precision
   * evaluation allows in ln P (HUGE_VAL at knife edges, where a fraction is
   * within its rounding of a cell edge and float and double may pick
   * different cells). */
  double pressure(double rho, double u, bool *touched, bool *inside, double *budget) const {
    *touched = false;
    *inside = true;
    *budget = 0;
    if (u <= 0) return 0;
    const double lr = std::log(rho), lx = std::log(u);
    const int i = clampi(find(lr, lrho.data(), nr), nr);
    const double *r1 = &lu[(size_t)i * nT], *r2 = r1 + nT;
    const int j1 = clampi(find(lx, r1, nT), nT), j2 = clampi(find(lx, r2, nT), nT);
    const double w = lrho[i + 1] != lrho[i] ? (lr - lrho[i]) / (lrho[i + 1] - lrho[i]) : 1;
    double f1 = r1[j1 + 1] != r1[j1] ? (lx - r1[j1]) / (r1[j1 + 1] - r1[j1]) : 1;
    double f2 = r2[j2 + 1] != r2[j2] ? (lx - r2[j2]) / (r2[j2 + 1] - r2[j2]) : 1;
    const double c1 = f1, c2 = f2;
    const size_t k1 = (size_t)i * nT + j1, k2 = (size_t)(i + 1) * nT + j2;
    *inside = w >= 0 && w <= 1 && f1 >= 0 && f1 <= 1 && f2 >= 0 && f2 <= 1;
    *touched = flagged_u_row[i] || flagged_u_row[i + 1] || flagged_P[k1] || flagged_P[k1 + 1] ||
               flagged_P[k2] || flagged_P[k2 + 1];
    double P1 = P[k1], P2 = P[k1 + 1], P3 = P[k2], P4 = P[k2 + 1];
    if (i > 0 && (f1 < 0 || f2 < 0 || P1 > P2 || P3 > P4)) f1 = f2 = 0;
    const int nn = (P1 <= 0) + (P2 <= 0) + (P3 <= 0) + (P4 <= 0);
    if (nn > 0) {
      if (nn > 2 || P_tiny == 0 || w < 0 || f1 < 0 || f2 < 0) return 0;
      if (P1 <= 0) P1 = P_tiny;
      if (P2 <= 0) P2 = P_tiny;
      if (P3 <= 0) P3 = P_tiny;
      if (P4 <= 0) P4 = P_tiny;
    }
    const double L1 = std::log(P1), L2 = std::log(P2), L3 = std::log(P3), L4 = std::log(P4);
    const double a = (1 - f1) * L1 + f1 * L2;
    const double b = (1 - f2) * L3 + f2 * L4;
    const double e = FLT_EPSILON;
    auto dfrac = [&](double x, double lo, double hi) {
      return hi != lo ? e * (std::fabs(x) + std::fabs(lo) + std::fabs(hi)) / std::fabs(hi - lo)
                      : 0.;
    };
    const double dw = dfrac(lr, lrho[i], lrho[i + 1]);
    const double d1 = f1 == 0 ? 0 : dfrac(lx, r1[j1], r1[j1 + 1]);
    const double d2 = f2 == 0 ? 0 : dfrac(lx, r2[j2], r2[j2 + 1]);
    *budget = 4 * (std::fabs(b - a) * (dw + e * std::fabs(w)) +
                   std::fabs(1 - w) * std::fabs(L2 - L1) * (d1 + e * std::fabs(f1)) +
                   std::fabs(w) * std::fabs(L4 - L3) * (d2 + e * std::fabs(f2)) +
                   e * (std::fabs(1 - w) * std::fabs(a) + std::fabs(w) * std::fabs(b) +
                        std::fabs(1 - w) *
                            (std::fabs(1 - f1) * std::fabs(L1) + std::fabs(f1) * std::fabs(L2)) +
                        std::fabs(w) *
                            (std::fabs(1 - f2) * std::fabs(L3) + std::fabs(f2) * std::fabs(L4))));
    auto edge = [](double f, double d) {
      return d > 0 && (std::fabs(f) <= d || std::fabs(1 - f) <= d);
    };
    const double e1 = r1[j1 + 1] != r1[j1] ? dfrac(lx, r1[j1], r1[j1 + 1]) : 0;
    const double e2 = r2[j2 + 1] != r2[j2] ? dfrac(lx, r2[j2], r2[j2 + 1]) : 0;
    if (edge(w, dw) || edge(c1, e1) || edge(c2, e2)) *budget = HUGE_VAL;
    return std::exp((1 - w) * a + w * b);
  }
};

/* SWIFT's hm80.h P(rho, u) in double (grid constants as SWIFT's floats). */
struct SwiftHm80 {
  int nr, nu;
  double lr_min, lr_step, lu_min, lu_step;
  std::vector<double> lP;
  std::vector<char> flagged;

  explicit SwiftHm80(const eoskit::tables::Hm80Table &t) : nr(t.num_rho), nu(t.num_u) {
    const float a = (float)t.log_rho_min, b = (float)t.log_rho_max;
    const float c = (float)t.log_u_min, d = (float)t.log_u_max;
    lr_min = a;
    lu_min = c;
    lr_step = (float)((b - a) / (nr - 1));
    lu_step = (float)((d - c) / (nu - 1));
    lP.resize(t.P.size());
    flagged.assign(t.P.size(), 0);
    for (size_t k = 0; k < t.P.size(); ++k) {
      lP[k] = logf((float)t.P[k]);
      flagged[k] = !(t.P[k] > 0) || !std::isfinite(t.P[k]) || t.P[k] > 1e30;
    }
  }

  double pressure(double rho, double u, bool *touched, bool *inside, double *budget) const {
    *inside = true;
    *budget = 0;
    *touched = false;
    if (u <= 0) return 0;
    const double lr = std::log(rho), lx = std::log(u);
    int i = (int)std::floor((lr - lr_min) / lr_step), j = (int)std::floor((lx - lu_min) / lu_step);
    i = i <= -1 ? 0 : (i >= nr - 1 ? nr - 2 : i);
    j = j <= -1 ? 0 : (j >= nu - 1 ? nu - 2 : j);
    const double fr = (lr - lr_min - i * lr_step) / lr_step;
    const double fu = (lx - lu_min - j * lu_step) / lu_step;
    const size_t k = (size_t)i * nu + j;
    *inside = fr >= 0 && fr <= 1 && fu >= 0 && fu <= 1;
    *touched = flagged[k] || flagged[k + 1] || flagged[k + nu] || flagged[k + nu + 1];
    const double a = (1 - fu) * lP[k] + fu * lP[k + 1];
    const double b = (1 - fu) * lP[k + nu] + fu * lP[k + nu + 1];
    const double e = FLT_EPSILON;
    const double dr = e * (std::fabs(lr) + std::fabs(lr_min) + std::fabs(i * lr_step)) / lr_step;
    const double du = e * (std::fabs(lx) + std::fabs(lu_min) + std::fabs(j * lu_step)) / lu_step;
    const double dLu =
        std::max(std::fabs(lP[k + 1] - lP[k]), std::fabs(lP[k + nu + 1] - lP[k + nu]));
    *budget = 4 * (std::fabs(b - a) * (dr + e * std::fabs(fr)) + dLu * (du + e * std::fabs(fu)) +
                   e * (std::fabs(1 - fr) * std::fabs(a) + std::fabs(fr) * std::fabs(b) +
                        (std::fabs(1 - fr) + std::fabs(fr)) * (std::fabs(1 - fu) + std::fabs(fu)) *
                            std::max(std::fabs(a), std::fabs(b))));
    return std::exp((1 - fr) * a + fr * b);
  }
};

/* SWIFT's HM80_soundspeed_from_internal_energy, in float: sqrt(K / rho) for
 * a non-zero bulk modulus K (hm80.h: ice 2e9 Pa, rock 3.49e10 Pa), else
 * sqrt(gamma P / rho) with P = P(rho, u), or gamma P_min_for_c_min (H-He:
 * 1e3 Pa) where that is not positive.  Internal units throughout. */
inline float swift_hm80_cs(float bulk_mod, float P_min_for_c_min, float gamma, float P,
                           float density) {
  if (bulk_mod != 0) return std::sqrt(bulk_mod / density);
  float c = std::sqrt(gamma * P / density);
  if (c <= 0.f) c = std::sqrt(gamma * P_min_for_c_min / density);
  return c;
}

/* SESAME-style T(rho, u) on the cell SWIFT's binary searches find (the
 * direct method; eoskit's formula there: SWIFT has no _direct T kernel). */
inline float sesame_T_direct(float rho, float u, const SESAME_params *m) {
  if (!(u > 0.f) || !(rho > 0.f)) return 0.f;
  const float lu = sesame_log_input(u);
  sesame_cell c;
  sesame_locate_direct(m, sesame_log_input(rho), lu, &c);
  const float T1 = sesame_row_log_T(m, c.i_rho, c.j1, c.o1, c.f1, lu);
  const float T2 = sesame_row_log_T(m, c.i_rho + 1, c.j2, c.o2, c.f2, lu);
  return sesame_exp(T1 + c.w * (T2 - T1));
}

}  // namespace swiftref

#endif /* EOSKIT_REFERENCE_SWIFT_REFERENCE_HPP */
