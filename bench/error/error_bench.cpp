/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit run-time-against-error benchmark (bench/error, issue 5).
 *
 *   eoskit_error_bench [--tables DIR] [--tsv FILE] [--repeats N] [--n N]
 *
 * For each family, function (P, c_s, T from (rho, u)) and method: ns per call
 * and the relative error against a reference, printed and written as a TSV
 * (bench/error/plot_error.py makes one PNG per family from it).
 *
 * Analytic families (reference: the double formula / the library's double
 * helpers):
 *   - ideal gas (material 0): the float kernels against P = (gamma-1) rho u,
 *     c = sqrt(gamma (gamma-1) u), T = (gamma-1) mu m_p u / k_B in double.
 *   - Tillotson (100-104): the library's float P (SWIFT's formula) against
 *     til_P_d(); c_s (double inside, rounded) against til_soundspeed_d();
 *     T against til_temperature_d(); SWIFT's float formulas from
 *     reference/swift_reference.hpp (P, the blended c_s, T from SWIFT's Euler
 *     cold curve) on the same states for comparison.
 * Tables (reference: the half-resolution test):
 *   - the library's prepared table (eos_init) is subsampled at every other
 *     node in both axes (nodes 0, 2, 4, ...) into a table of the same
 *     struct; the library's kernels run on it unchanged (their direct cell
 *     search), so the "bilinear" error is the library's own scheme.  The
 *     half table is validated against the full one: every kept node
 *     reproduces the library's full-table value.
 *   - the dropped nodes (odd rho or odd T/u index, inside the half table's
 *     range) are evaluated at (rho_i, u_ij) and compared with the table's
 *     own values as read (P, c, T; for HM80 c_s, which has no column, the
 *     thermodynamic c_s of central differences of the full table).
 *   - the higher-order scheme of this benchmark: Steffen's monotone cubic
 *     (M. Steffen 1990, A&A 239, 443) in log u along the rows (slopes
 *     precomputed per node), linear in log rho, of log P, log c and log T;
 *     for HM80 c_s the thermodynamic c_s of that interpolant.  It uses the
 *     library's cell (the O(1) maps on the full table) and falls back to the
 *     library's bilinear result where SWIFT's special rules apply
 *     (extrapolation, the below-minimum rule, floored entries).
 *   - nodes whose stencil touches a table defect (doc/tables.md; same
 *     criteria as inspect_*() per node) are excluded and counted.
 *   - the optional resampled mode (EoS:table_resample_cells_per_octave) at
 *     4-32 cells per octave: the half table resampled, at the same nodes.
 * Timing: per-thread CPU time, median of --repeats runs over --n random
 * in-table states (in cache), every method of a (material, function)
 * interleaved round-robin in the same run. */
#include <time.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "equation_of_state.h"
#include "equation_of_state/planetary/builders.hpp"
#include "equation_of_state/planetary/registry.hpp"
#include "swift_reference.hpp"
#include "tables/table_reader.hpp"

namespace {

double cpu_ns() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e9 + t.tv_nsec;
}

double median_of(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

volatile float g_sink;

struct Inputs {
  std::vector<float> rho, u;
};

using Loop = std::function<float(const Inputs &)>;

template <class F>
Loop loop(F f) {
  return [f](const Inputs &in) {
    float s = 0;
    const size_t n = in.rho.size();
    for (size_t k = 0; k < n; ++k) s += f(in.rho[k], in.u[k]);
    return s;
  };
}

/* ns per call of every loop, median of `repeats` runs, round-robin. */
std::vector<double> time_all(const std::vector<Loop> &fs, const Inputs &in, int repeats) {
  std::vector<std::vector<double>> t(fs.size());
  for (int r = 0; r < repeats; ++r)
    for (size_t m = 0; m < fs.size(); ++m) {
      const double t0 = cpu_ns();
      g_sink = fs[m](in);
      t[m].push_back((cpu_ns() - t0) / in.rho.size());
    }
  std::vector<double> out;
  for (auto &v : t) out.push_back(median_of(v));
  return out;
}

struct Stats {
  long n = 0;
  double med = NAN, p95 = NAN, p99 = NAN, max = NAN;
};

Stats stats_of(std::vector<double> e) {
  Stats s;
  s.n = (long)e.size();
  if (e.empty()) return s;
  std::sort(e.begin(), e.end());
  s.med = e[e.size() / 2];
  s.p95 = e[std::min(e.size() - 1, (size_t)(0.95 * e.size()))];
  s.p99 = e[std::min(e.size() - 1, (size_t)(0.99 * e.size()))];
  s.max = e.back();
  return s;
}

double rel(double x, double ref) { return std::fabs(x - ref) / std::fabs(ref); }

struct Row {
  std::string family, material;
  int id;
  std::string func, method, reference;
  double ns;
  Stats e;
  long excluded;
};
std::vector<Row> g_rows;

void add_row(const std::string &fam, const std::string &mat, int id, const std::string &func,
             const std::string &method, const std::string &ref, double ns, const Stats &e,
             long excluded) {
  g_rows.push_back({fam, mat, id, func, method, ref, ns, e, excluded});
  std::printf("  %-4d %-10s %-4s %-24s %8.1f ns  n=%-7ld med %.2e  p95 %.2e  p99 %.2e  max %.2e  "
              "excl %ld\n",
              id, mat.c_str(), func.c_str(), method.c_str(), ns, e.n, e.med, e.p95, e.p99, e.max,
              excluded);
}

/* ------------------------------------------------------------------------ */
/* Analytic families.                                                        */

void bench_ideal_gas(size_t n, int repeats, size_t n_err) {
  const idg_params *p = &eos_planetary_material(0)->p.idg;
  const double gcand[] = {5. / 3., 7. / 5., 4. / 3., 2.};
  double gamma = gcand[0];
  for (double g : gcand)
    if (std::fabs(g - (double)hydro_gamma) < std::fabs(gamma - (double)hydro_gamma)) gamma = g;
  const double k_B = 1.380649e-23, m_p = 1.67262192369e-27;
  const double Tper = (gamma - 1) * (double)p->thermal.mean_molecular_weight * m_p / k_B;
  auto P_f = [p](float r, float u) { return idg_pressure_from_internal_energy(r, u, p); };
  auto c_f = [p](float r, float u) { return idg_soundspeed_from_internal_energy(r, u, p); };
  auto T_f = [p](float r, float u) { return idg_temperature_from_internal_energy(r, u, p); };
  auto P_d = [gamma](double r, double u) { return (gamma - 1) * r * u; };
  auto c_d = [gamma](double, double u) { return std::sqrt(gamma * (gamma - 1) * u); };
  auto T_d = [Tper](double, double u) { return Tper * u; };
  std::mt19937 g(1);
  std::uniform_real_distribution<double> U(0, 1);
  auto make = [&](size_t m) {
    Inputs in;
    for (size_t k = 0; k < m; ++k) {
      in.rho.push_back((float)std::exp(std::log(1e-3) + U(g) * std::log(1e6)));
      in.u.push_back((float)std::exp(std::log(1e2) + U(g) * std::log(1e6)));
    }
    return in;
  };
  const Inputs tin = make(n), ein = make(n_err);
  std::printf("\n== ideal gas (material 0, gamma %.4f): float kernels vs the double formula ==\n",
              gamma);
  auto one = [&](const char *fn, auto ff, auto fd) {
    const auto t = time_all({loop(ff), loop([fd](float r, float u) { return (float)fd(r, u); })},
                            tin, repeats);
    std::vector<double> e;
    for (size_t k = 0; k < ein.rho.size(); ++k)
      e.push_back(rel(ff(ein.rho[k], ein.u[k]), fd(ein.rho[k], ein.u[k])));
    add_row("ideal_gas", "ideal_gas", 0, fn, "float kernel (library)", "double formula", t[0],
            stats_of(e), 0);
    add_row("ideal_gas", "ideal_gas", 0, fn, "double formula (ref)", "double formula", t[1],
            stats_of({}), 0);
  };
  one("P", P_f, P_d);
  one("c_s", c_f, c_d);
  one("T", T_f, T_d);
}

/* Names and standard table files come from the registry (materials.def). */
const char *mat_name(int id) {
  const auto *e = eoskit::planetary::find_material(id);
  return e ? e->symbol : "?";
}
const char *table_file(int id) {
  const auto *e = eoskit::planetary::find_material(id);
  return e ? e->table_file : "";
}

/* Tillotson states as the speed benchmark: 0.5 - 5 rho_0 (log), u from
 * 0.01 u_iv to 3 u_cv (log): cold, hybrid and hot states mixed. */
Inputs til_inputs(const Til_params &m, size_t n, unsigned seed) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<float> U(0, 1);
  Inputs in;
  for (size_t k = 0; k < n; ++k) {
    in.rho.push_back(m.rho_0 * std::exp(std::log(0.5f) + U(g) * std::log(10.f)));
    in.u.push_back(0.01f * m.u_iv * std::exp(U(g) * std::log(300.f * m.u_cv / m.u_iv)));
  }
  return in;
}

void bench_tillotson(int id, size_t n, int repeats, size_t n_err) {
  const Til_params *m = &eos_planetary_material(id)->p.Til;
  swiftref::SwiftTil sw(*m);
  sw.set_u_cold();
  const Inputs tin = til_inputs(*m, n, id), ein = til_inputs(*m, n_err, 1000 + id);
  const char *name = mat_name(id);
  /* P: relative error where |P_ref| >= 1e-6 A (the formula's natural
   * scale; P crosses 0 in tension, where a relative error means nothing). */
  {
    auto lib = [m](float r, float u) { return Til_pressure_from_internal_energy(r, u, m); };
    auto swp = [&sw](float r, float u) { return sw.pressure(r, u); };
    auto dbl = [m](float r, float u) { return (float)til_P_d(m, r, u, nullptr, nullptr); };
    const auto t = time_all({loop(lib), loop(swp), loop(dbl)}, tin, repeats);
    std::vector<double> el, es;
    long excl = 0;
    for (size_t k = 0; k < ein.rho.size(); ++k) {
      const double r = ein.rho[k], u = ein.u[k];
      const double ref = til_P_d(m, r, u, nullptr, nullptr);
      if (!(std::fabs(ref) >= 1e-6 * m->A)) {
        ++excl;
        continue;
      }
      el.push_back(rel(lib(r, u), ref));
      es.push_back(rel(swp(r, u), ref));
    }
    add_row("tillotson", name, id, "P", "float kernel (library)", "til_P_d", t[0], stats_of(el),
            excl);
    add_row("tillotson", name, id, "P", "SWIFT float formula", "til_P_d", t[1], stats_of(es),
            excl);
    add_row("tillotson", name, id, "P", "til_P_d double (ref)", "til_P_d", t[2], stats_of({}),
            0);
  }
  {
    auto lib = [m](float r, float u) { return Til_soundspeed_from_internal_energy(r, u, m); };
    auto swc = [m](float r, float u) { return swiftref::swift_til_cs<float>(*m, r, u); };
    auto dbl = [m](float r, float u) { return (float)til_soundspeed_d(m, r, u); };
    const auto t = time_all({loop(lib), loop(swc), loop(dbl)}, tin, repeats);
    /* States where c^2 <= c_s_min^2 (P on the P_min floor: c^2 = 0) are
     * excluded: there the library returns its floor c_s_min and SWIFT its
     * floor sqrt(A / rho_0); a relative error compares two policies. */
    std::vector<double> el, es;
    long excl = 0;
    for (size_t k = 0; k < ein.rho.size(); ++k) {
      const double ref = til_soundspeed_d(m, ein.rho[k], ein.u[k]);
      if (!(ref > m->c_s_min * (1 + 1e-9))) {
        ++excl;
        continue;
      }
      el.push_back(rel(lib(ein.rho[k], ein.u[k]), ref));
      es.push_back(rel(swc(ein.rho[k], ein.u[k]), ref));
    }
    add_row("tillotson", name, id, "c_s", "library (double, rounded)", "til_soundspeed_d", t[0],
            stats_of(el), excl);
    add_row("tillotson", name, id, "c_s", "SWIFT float formula", "til_soundspeed_d", t[1],
            stats_of(es), excl);
    add_row("tillotson", name, id, "c_s", "til_soundspeed_d (ref)", "til_soundspeed_d", t[2],
            stats_of({}), 0);
  }
  {
    auto lib = [m](float r, float u) { return Til_temperature_from_internal_energy(r, u, m); };
    auto swT = [&sw, m](float r, float u) {
      const float T = (u - sw.fast_u_cold(r)) / m->C_V;
      return T < 0.f ? 0.f : T;
    };
    auto dbl = [m](float r, float u) { return (float)til_temperature_d(m, r, u); };
    const auto t = time_all({loop(lib), loop(swT), loop(dbl)}, tin, repeats);
    std::vector<double> el, es;
    long excl = 0;
    for (size_t k = 0; k < ein.rho.size(); ++k) {
      const double ref = til_temperature_d(m, ein.rho[k], ein.u[k]);
      if (!(ref > 1e-3)) { /* below or on the cold curve: T = 0 */
        ++excl;
        continue;
      }
      el.push_back(rel(lib(ein.rho[k], ein.u[k]), ref));
      es.push_back(rel(swT(ein.rho[k], ein.u[k]), ref));
    }
    add_row("tillotson", name, id, "T", "library (double, rounded)", "til_temperature_d", t[0],
            stats_of(el), excl);
    add_row("tillotson", name, id, "T", "SWIFT float formula", "til_temperature_d", t[1],
            stats_of(es), excl);
    add_row("tillotson", name, id, "T", "til_temperature_d (ref)", "til_temperature_d", t[2],
            stats_of({}), 0);
  }
}

/* ------------------------------------------------------------------------ */
/* Steffen's monotone cubic: slopes at the knots of one row.                 */

void steffen_slopes(const float *x, const float *y, int n, float *d) {
  auto sec = [&](int j) -> double {
    const double h = (double)x[j + 1] - x[j];
    return h > 0 ? ((double)y[j + 1] - y[j]) / h : 0.;
  };
  auto sgn = [](double v) { return (v > 0) - (v < 0); };
  if (n < 2) {
    if (n == 1) d[0] = 0;
    return;
  }
  d[0] = (float)sec(0);
  d[n - 1] = (float)sec(n - 2);
  for (int j = 1; j < n - 1; ++j) {
    const double h0 = (double)x[j] - x[j - 1], h1 = (double)x[j + 1] - x[j];
    const double s0 = sec(j - 1), s1 = sec(j);
    if (!(h0 > 0) || !(h1 > 0)) {
      d[j] = 0;
      continue;
    }
    const double p = (s0 * h1 + s1 * h0) / (h0 + h1);
    d[j] = (float)((sgn(s0) + sgn(s1)) *
                   std::min(std::min(std::fabs(s0), std::fabs(s1)), 0.5 * std::fabs(p)));
  }
}

/* Cubic Hermite on [x0, x0 + h] at fraction t, and its derivative in x. */
inline float herm(float y0, float d0, float y1, float d1, float h, float t) {
  const float t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * y0 + (t3 - 2 * t2 + t) * h * d0 + (-2 * t3 + 3 * t2) * y1 +
         (t3 - t2) * h * d1;
}
inline float herm_dx(float y0, float d0, float y1, float d1, float h, float t) {
  const float t2 = t * t;
  return ((6 * t2 - 6 * t) * (y0 - y1)) / h + (3 * t2 - 4 * t + 1) * d0 + (3 * t2 - 2 * t) * d1;
}

/* ------------------------------------------------------------------------ */
/* SESAME-style.                                                             */

/* A table in the library's struct with owned arrays (half or full). */
struct SesameOwned {
  std::vector<float> log_rho, log_T, log_u, P, log_P, c, s, log_c;
  SESAME_params p{};
  /* Steffen slopes (d/d log u) of log P, log c, log T at every node. */
  std::vector<float> dP, dc, dT;
  void finish(const SESAME_params &lib) {
    p = SESAME_params{};
    p.num_rho = (int)log_rho.size();
    p.num_T = (int)log_T.size();
    p.log_rho = log_rho.data();
    p.log_T = log_T.data();
    p.log_u = log_u.data();
    p.P = P.data();
    p.log_P = log_P.data();
    p.c = c.data();
    p.s = s.data();
    p.P_tiny = lib.P_tiny;
    p.c_tiny = lib.c_tiny;
    p.log_u_lo = lib.log_u_lo;
    p.log_u_hi = lib.log_u_hi;
    p.log_rho_lo = log_rho.front();
    p.log_rho_hi = log_rho.back();
    slopes();
  }
  void slopes() {
    const int nr = p.num_rho, nT = p.num_T;
    dP.resize((size_t)nr * nT);
    dc.resize(dP.size());
    dT.resize(dP.size());
    std::vector<float> lc(nT);
    for (int i = 0; i < nr; ++i) {
      const size_t r = (size_t)i * nT;
      for (int j = 0; j < nT; ++j) lc[j] = c[r + j] > 0 ? logf(c[r + j]) : logf(p.c_tiny);
      steffen_slopes(&log_u[r], &log_P[r], nT, &dP[r]);
      steffen_slopes(&log_u[r], lc.data(), nT, &dc[r]);
      steffen_slopes(&log_u[r], log_T.data(), nT, &dT[r]);
    }
  }
};

/* A view of the library's prepared table plus the Steffen slopes. */
struct SesameCubic {
  const SESAME_params *m;
  const float *dP, *dc, *dT;
};

/* In-cell test: no SWIFT special rule applies to the cell. */
inline bool cell_plain(const sesame_cell &c) {
  return c.o1 == 0 && c.o2 == 0 && c.w >= 0.f && c.w <= 1.f && c.f1 >= 0.f && c.f1 <= 1.f &&
         c.f2 >= 0.f && c.f2 <= 1.f;
}

inline float row_cubic(const float *lu, const float *v, const float *d, int j, float f) {
  return herm(v[j], d[j], v[j + 1], d[j + 1], lu[j + 1] - lu[j], f);
}

template <bool kMap>
inline void locate(const SESAME_params *m, float lr, float lu, sesame_cell *c) {
  if (kMap)
    sesame_locate(m, lr, lu, c);
  else
    sesame_locate_direct(m, lr, lu, c);
}

template <bool kMap>
float cubic_P(const SesameCubic &t, float rho, float u) {
  const SESAME_params *m = t.m;
  if (!(u > 0.f) || !(rho > 0.f)) return 0.f;
  sesame_cell c;
  locate<kMap>(m, sesame_log_input(rho), sesame_log_input(u), &c);
  const int nT = m->num_T;
  const size_t r1 = (size_t)c.i_rho * nT, r2 = r1 + nT;
  if (!cell_plain(c) || m->P[r1 + c.j1] > m->P[r1 + c.j1 + 1] ||
      m->P[r2 + c.j2] > m->P[r2 + c.j2 + 1])
    return sesame_exp(sesame_log_P_cell(m, &c, 1));
  const float a = row_cubic(m->log_u + r1, m->log_P + r1, t.dP + r1, c.j1, c.f1);
  const float b = row_cubic(m->log_u + r2, m->log_P + r2, t.dP + r2, c.j2, c.f2);
  return sesame_exp(a + c.w * (b - a));
}

template <bool kMap>
float cubic_c(const SesameCubic &t, float rho, float u) {
  const SESAME_params *m = t.m;
  if (!(u > 0.f) || !(rho > 0.f)) return m->c_tiny;
  sesame_cell c;
  locate<kMap>(m, sesame_log_input(rho), sesame_log_input(u), &c);
  const int nT = m->num_T;
  const size_t k1 = (size_t)c.i_rho * nT + c.j1, k2 = (size_t)(c.i_rho + 1) * nT + c.j2;
  const float *cc = m->c;
  if (!cell_plain(c) || !(cc[k1] > 0.f) || !(cc[k1 + 1] > 0.f) || !(cc[k2] > 0.f) ||
      !(cc[k2 + 1] > 0.f) || cc[k1] > cc[k1 + 1] || cc[k2] > cc[k2 + 1])
    return sesame_c_cell(m, &c, 1);
  const float *lu1 = m->log_u + k1, *lu2 = m->log_u + k2;
  const float a = herm(logf(cc[k1]), t.dc[k1], logf(cc[k1 + 1]), t.dc[k1 + 1], lu1[1] - lu1[0],
                       c.f1);
  const float b = herm(logf(cc[k2]), t.dc[k2], logf(cc[k2 + 1]), t.dc[k2 + 1], lu2[1] - lu2[0],
                       c.f2);
  const float r = sesame_exp(a + c.w * (b - a));
  return r > m->c_tiny ? r : m->c_tiny;
}

template <bool kMap>
float cubic_T(const SesameCubic &t, float rho, float u) {
  const SESAME_params *m = t.m;
  if (!(u > 0.f) || !(rho > 0.f)) return 0.f;
  const float lr = sesame_log_input(rho), lu = sesame_log_input(u);
  sesame_cell c;
  locate<kMap>(m, lr, lu, &c);
  const int nT = m->num_T;
  const size_t r1 = (size_t)c.i_rho * nT, r2 = r1 + nT;
  float a, b;
  if (c.o1 == 0)
    a = row_cubic(m->log_u + r1, m->log_T, t.dT + r1, c.j1, c.f1);
  else
    a = sesame_row_log_T(m, c.i_rho, c.j1, c.o1, c.f1, lu);
  if (c.o2 == 0)
    b = row_cubic(m->log_u + r2, m->log_T, t.dT + r2, c.j2, c.f2);
  else
    b = sesame_row_log_T(m, c.i_rho + 1, c.j2, c.o2, c.f2, lu);
  return sesame_exp(a + c.w * (b - a));
}

/* Per-node defect flags of a raw SESAME table (inspect_sesame_table's
 * criteria, per node). */
struct NodeFlags {
  std::vector<char> P, c, u;
};

NodeFlags sesame_flags(const eoskit::tables::SesameTable &t) {
  const int nr = t.num_rho, nT = t.num_T;
  NodeFlags f;
  f.P.assign((size_t)nr * nT, 0);
  f.c = f.P;
  f.u = f.P;
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j < nT; ++j) {
      const size_t k = (size_t)i * nT + j;
      const double P = t.P[k], u = t.u[k], c = t.c[k];
      bool bp = !std::isfinite(P) || !(P > 0) || P > eoskit::tables::kImplausiblePressure;
      if (!bp && j > 0 && j + 1 < nT) {
        const double a = t.P[k - 1], b = t.P[k + 1];
        const double K = eoskit::tables::kIsolatedJumpFactor;
        if (a > 0 && b > 0) bp = (P > K * a && P > K * b) || (K * P < a && K * P < b);
      }
      const bool bu = !std::isfinite(u) || !(u > 0) || (j > 0 && !(u > t.u[k - 1])) ||
                      (j + 1 < nT && !(t.u[k + 1] > u)) || t.rho[i] == 0 || t.T[j] == 0;
      const bool bc = !std::isfinite(c) || !(c > 0) || (j > 0 && c < t.c[k - 1]);
      f.P[k] = bp;
      f.c[k] = bc;
      f.u[k] = bu;
    }
  return f;
}

Inputs sesame_inputs(const SESAME_params &m, size_t n, unsigned seed) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<float> U(0, 1);
  Inputs in;
  /* Skip the placeholder row/column (rho = 0, T = 0 replaced by 1e-5 x). */
  const int i0 = m.log_rho[1] - m.log_rho[0] > 5 ? 1 : 0;
  const int j0 = m.log_T[1] - m.log_T[0] > 5 ? 1 : 0;
  while (in.rho.size() < n) {
    const int i = i0 + g() % (m.num_rho - 1 - i0), j = j0 + g() % (m.num_T - 1 - j0);
    const float w = U(g), f = U(g);
    const float lr = m.log_rho[i] + w * (m.log_rho[i + 1] - m.log_rho[i]);
    const float *r1 = m.log_u + (size_t)i * m.num_T, *r2 = r1 + m.num_T;
    const float lu = (1 - w) * (r1[j] + f * (r1[j + 1] - r1[j])) +
                     w * (r2[j] + f * (r2[j + 1] - r2[j]));
    in.rho.push_back(std::exp(lr));
    in.u.push_back(std::exp(lu));
  }
  return in;
}

/* The resampled mode against the exact kernels (O(1) path) of the same
 * table, at 200000 random in-table states: its own error, tails included.
 * "unbounded" interpolates every cell of the grid (tolerance inf: the mode
 * before cells were checked); "bounded" is the library's default, which
 * falls back to the exact path in the cells where the grid misses the exact
 * kernels by more than kResampleTolerance at its test points.  s is compared
 * relative to max(|s|, 1e-3 max |s| of the table) (s crosses 0). */
void resampled_vs_exact(const SESAME_params *lib, const std::string &name, int id) {
  const Inputs in = sesame_inputs(*lib, 200000, 1000 + id);
  double s_scale = 0;
  for (int k = 0; k < lib->num_rho * lib->num_T; ++k) s_scale = std::max(s_scale, std::fabs((double)lib->s[k]));
  s_scale *= 1e-3;
  for (int cpo : {4, 8, 16, 32})
    for (const double tol : {(double)INFINITY, eoskit::planetary::kResampleTolerance}) {
      eoskit::planetary::SesameResampled rs;
      SESAME_params r = *lib;
      if (!eoskit::planetary::resample_sesame(r, cpo, rs, tol)) {
        std::printf("  resampled %d/octave: too many nodes, skipped\n", cpo);
        break;
      }
      std::vector<double> e[4];
      for (size_t k = 0; k < in.rho.size(); ++k) {
        const float rho = in.rho[k], u = in.u[k];
        e[0].push_back(rel(SESAME_pressure_from_internal_energy(rho, u, &r),
                           SESAME_pressure_from_internal_energy(rho, u, lib)));
        e[1].push_back(rel(SESAME_soundspeed_from_internal_energy(rho, u, &r),
                           SESAME_soundspeed_from_internal_energy(rho, u, lib)));
        e[2].push_back(rel(SESAME_temperature_from_internal_energy(rho, u, &r),
                           SESAME_temperature_from_internal_energy(rho, u, lib)));
        const double s0 = SESAME_entropy_from_internal_energy(rho, u, lib);
        e[3].push_back(std::fabs(SESAME_entropy_from_internal_energy(rho, u, &r) - s0) /
                       std::max(std::fabs(s0), s_scale));
      }
      const std::string method = "resampled " + std::to_string(cpo) + "/octave" +
                                 (std::isinf(tol) ? ", unbounded" : ", bounded");
      const char *fn[4] = {"P", "c_s", "T", "s"};
      for (int q = 0; q < 4; ++q)
        add_row("sesame", name, id, fn[q], method, "exact O(1) kernel", NAN, stats_of(e[q]), 0);
      std::printf("  resampled %d/octave%s: %.2f %% of the cells use the exact path\n", cpo,
                  std::isinf(tol) ? " unbounded" : " bounded", 100. * rs.exact_fraction);
    }
}

void bench_sesame(int id, const std::string &dir, size_t n, int repeats) {
  const SESAME_params *lib = &eos_planetary_material(id)->p.SESAME;
  const auto raw = eoskit::tables::read_sesame_table(dir + "/" + table_file(id), 0);
  const auto defects = eoskit::tables::inspect_sesame_table(raw);
  const NodeFlags fl = sesame_flags(raw);
  const int nr = lib->num_rho, nT = lib->num_T;
  const char *name = mat_name(id);
  std::printf("\n-- %d %s %dx%d: %s\n", id, name, nr, nT, defects.summary().c_str());

  /* Full-resolution slopes on the library's own arrays (timing). */
  SesameOwned full;
  full.log_rho.assign(lib->log_rho, lib->log_rho + nr);
  full.log_T.assign(lib->log_T, lib->log_T + nT);
  const size_t N = (size_t)nr * nT;
  full.log_u.assign(lib->log_u, lib->log_u + N);
  full.P.assign(lib->P, lib->P + N);
  full.log_P.assign(lib->log_P, lib->log_P + N);
  full.c.assign(lib->c, lib->c + N);
  full.s.assign(lib->s, lib->s + N);
  full.finish(*lib);
  const SesameCubic cub_full{lib, full.dP.data(), full.dc.data(), full.dT.data()};

  /* Half table: nodes 0, 2, 4, ... of the library's prepared arrays. */
  SesameOwned half;
  const int hr = (nr + 1) / 2, hT = (nT + 1) / 2;
  for (int i = 0; i < hr; ++i) half.log_rho.push_back(lib->log_rho[2 * i]);
  for (int j = 0; j < hT; ++j) half.log_T.push_back(lib->log_T[2 * j]);
  for (int i = 0; i < hr; ++i)
    for (int j = 0; j < hT; ++j) {
      const size_t k = (size_t)(2 * i) * nT + 2 * j;
      half.log_u.push_back(lib->log_u[k]);
      half.P.push_back(lib->P[k]);
      half.log_P.push_back(lib->log_P[k]);
      half.c.push_back(lib->c[k]);
      half.s.push_back(lib->s[k]);
    }
  half.finish(*lib);
  const SesameCubic cub_half{&half.p, half.dP.data(), half.dc.data(), half.dT.data()};

  /* Validation 1: the half table reproduces the library at its own nodes. */
  long val_n = 0, val_bad = 0;
  for (int i = 1; i < hr - 1; ++i)
    for (int j = 1; j < hT - 1; ++j) {
      const float rho = std::exp(half.log_rho[i]), u = std::exp(half.log_u[(size_t)i * hT + j]);
      const float a = SESAME_pressure_from_internal_energy(rho, u, lib);
      const float b = SESAME_pressure_from_internal_energy_direct(rho, u, &half.p);
      ++val_n;
      if (!(std::fabs(a - b) <= 1e-5f * std::fabs(a))) ++val_bad;
    }
  /* Validation 2: the cubic scheme's bilinear fallback and the library's
   * O(1) kernel agree on the full table (same cells), and direct = O(1). */
  const Inputs tin = sesame_inputs(*lib, n, id);
  long dir_diff = 0;
  for (size_t k = 0; k < tin.rho.size(); ++k)
    if (SESAME_pressure_from_internal_energy(tin.rho[k], tin.u[k], lib) !=
        SESAME_pressure_from_internal_energy_direct(tin.rho[k], tin.u[k], lib))
      ++dir_diff;
  std::printf("  validation: half table at its own interior nodes vs library full table: "
              "%ld of %ld differ by > 1e-5; direct vs O(1) P on %zu states: %ld differ\n",
              val_bad, val_n, tin.rho.size(), dir_diff);

  /* Half-resolution test at the dropped nodes inside the half range. */
  std::vector<double> eP[2], ec[2], eT[2];
  long exP = 0, exc = 0, exT = 0, n_nodes = 0;
  struct Node {
    float rho, u;
    double P0, c0, T0;
    bool bp, bc, bt;
  };
  std::vector<Node> nodes;
  const int i_max = 2 * (hr - 1), j_max = 2 * (hT - 1);
  for (int i = 1; i <= i_max; ++i)
    for (int j = 1; j <= j_max; ++j) {
      if (i % 2 == 0 && j % 2 == 0) continue;
      ++n_nodes;
      const size_t k = (size_t)i * nT + j;
      const float rho = (float)raw.rho[i], u = (float)raw.u[k];
      /* Stencil: the half table's cell of (rho, u), i.e. knots j1 of row
       * i_rho and j2 of row i_rho + 1 (the rows are in u, so j1 != j2 in
       * general), and one knot either side (the cubic's slopes). */
      sesame_cell cell;
      sesame_locate_direct(&half.p, sesame_log_input(rho), sesame_log_input(u), &cell);
      bool bp = fl.P[k] || fl.u[k], bc = fl.c[k] || fl.u[k], bt = fl.u[k];
      for (int a = 0; a <= 1; ++a) {
        const int jj = a ? cell.j2 : cell.j1;
        for (int b = std::max(0, jj - 1); b <= std::min(hT - 1, jj + 2); ++b) {
          const size_t kk = (size_t)(2 * (cell.i_rho + a)) * nT + 2 * b;
          bp = bp || fl.P[kk] || fl.u[kk];
          bc = bc || fl.c[kk] || fl.u[kk];
          bt = bt || fl.u[kk];
        }
      }
      const double P0 = raw.P[k], c0 = raw.c[k], T0 = raw.T[j];
      nodes.push_back({rho, u, P0, c0, T0, bp, bc, bt});
      if (bp) {
        ++exP;
      } else {
        eP[0].push_back(rel(SESAME_pressure_from_internal_energy_direct(rho, u, &half.p), P0));
        eP[1].push_back(rel(cubic_P<false>(cub_half, rho, u), P0));
      }
      if (bc) {
        ++exc;
      } else {
        ec[0].push_back(rel(SESAME_soundspeed_from_internal_energy_direct(rho, u, &half.p), c0));
        ec[1].push_back(rel(cubic_c<false>(cub_half, rho, u), c0));
      }
      if (bt) {
        ++exT;
      } else {
        eT[0].push_back(rel(swiftref::sesame_T_direct(rho, u, &half.p), T0));
        eT[1].push_back(rel(cubic_T<false>(cub_half, rho, u), T0));
      }
    }
  std::printf("  half-resolution test: %ld dropped nodes; excluded (defective stencil): "
              "P %ld, c_s %ld, T %ld\n",
              n_nodes, exP, exc, exT);

  auto emit = [&](const char *fn, const std::vector<double> &t, const std::vector<double> *e,
                  long ex) {
    const std::string ref = "half-resolution test";
    add_row("sesame", name, id, fn, "direct (binary search)", ref, t[0], stats_of(e[0]), ex);
    add_row("sesame", name, id, fn, "O(1) maps (library)", ref, t[1], stats_of(e[0]), ex);
    add_row("sesame", name, id, fn, "Steffen cubic-u x lin-rho", ref, t[2], stats_of(e[1]), ex);
  };
  {
    auto d = [lib](float r, float u) { return SESAME_pressure_from_internal_energy_direct(r, u, lib); };
    auto o = [lib](float r, float u) { return SESAME_pressure_from_internal_energy(r, u, lib); };
    auto c = [cub_full](float r, float u) { return cubic_P<true>(cub_full, r, u); };
    emit("P", time_all({loop(d), loop(o), loop(c)}, tin, repeats), eP, exP);
  }
  {
    auto d = [lib](float r, float u) { return SESAME_soundspeed_from_internal_energy_direct(r, u, lib); };
    auto o = [lib](float r, float u) { return SESAME_soundspeed_from_internal_energy(r, u, lib); };
    auto c = [cub_full](float r, float u) { return cubic_c<true>(cub_full, r, u); };
    emit("c_s", time_all({loop(d), loop(o), loop(c)}, tin, repeats), ec, exc);
  }
  {
    auto d = [lib](float r, float u) { return swiftref::sesame_T_direct(r, u, lib); };
    auto o = [lib](float r, float u) { return SESAME_temperature_from_internal_energy(r, u, lib); };
    auto c = [cub_full](float r, float u) { return cubic_T<true>(cub_full, r, u); };
    emit("T", time_all({loop(d), loop(o), loop(c)}, tin, repeats), eT, exT);
  }

  /* The optional resampled mode: the half table resampled, at the dropped
   * nodes (its error includes the half table's own); timed on the full
   * table resampled the same way, against the O(1) kernel. */
  for (int cpo : {4, 8, 16, 32}) {
    eoskit::planetary::SesameResampled rh, rf;
    SESAME_params hp = half.p, fp = *lib;
    if (!eoskit::planetary::resample_sesame(hp, cpo, rh) ||
        !eoskit::planetary::resample_sesame(fp, cpo, rf)) {
      std::printf("  resampled %d/octave: too many nodes, skipped\n", cpo);
      continue;
    }
    std::vector<double> rP, rc, rT;
    for (const Node &nd : nodes) {
      if (!nd.bp) rP.push_back(rel(SESAME_pressure_from_internal_energy(nd.rho, nd.u, &hp), nd.P0));
      if (!nd.bc) rc.push_back(rel(SESAME_soundspeed_from_internal_energy(nd.rho, nd.u, &hp), nd.c0));
      if (!nd.bt) rT.push_back(rel(SESAME_temperature_from_internal_energy(nd.rho, nd.u, &hp), nd.T0));
    }
    const std::string method = "resampled " + std::to_string(cpo) + "/octave";
    const std::string ref = "half-resolution test";
    const SESAME_params *f = &fp;
    auto P = [f](float r, float u) { return SESAME_pressure_from_internal_energy(r, u, f); };
    auto c = [f](float r, float u) { return SESAME_soundspeed_from_internal_energy(r, u, f); };
    auto T = [f](float r, float u) { return SESAME_temperature_from_internal_energy(r, u, f); };
    const auto t = time_all({loop(P), loop(c), loop(T)}, tin, repeats);
    add_row("sesame", name, id, "P", method, ref, t[0], stats_of(rP), exP);
    add_row("sesame", name, id, "c_s", method, ref, t[1], stats_of(rc), exc);
    add_row("sesame", name, id, "T", method, ref, t[2], stats_of(rT), exT);
    std::printf("  resampled %d/octave: %zu x %zu nodes (%.1f MB)\n", cpo, rf.n_rho, rf.n_u,
                16e-6 * rf.n_rho * rf.n_u);
  }
  resampled_vs_exact(lib, name, id);
}

/* ------------------------------------------------------------------------ */
/* HM80.                                                                     */

struct Hm80Owned {
  std::vector<float> log_P, log_T, dP, dT;
  HM80_params p{};
};

/* Steffen slopes (per grid step in log u) along every row. */
void hm80_slopes(const HM80_params &m, const float *v, std::vector<float> &d) {
  d.resize((size_t)m.num_rho * m.num_u);
  std::vector<float> x(m.num_u);
  for (int j = 0; j < m.num_u; ++j) x[j] = (float)j;
  for (int i = 0; i < m.num_rho; ++i)
    steffen_slopes(x.data(), v + (size_t)i * m.num_u, m.num_u, &d[(size_t)i * m.num_u]);
}

struct Hm80Cubic {
  const HM80_params *m;
  const float *dP, *dT;
};

inline bool hm80_plain(const hm80_cell &c) {
  return c.fr >= 0.f && c.fr <= 1.f && c.fu >= 0.f && c.fu <= 1.f;
}

/* log P (or log T) of the cubic-u x linear-rho scheme; *dx, *dy: its
 * derivatives per unit log rho and log u (for c_s). */
inline float hm80_cubic_eval(const HM80_params *m, const float *v, const float *d,
                             const hm80_cell &c, float *dx, float *dy) {
  const size_t k = (size_t)c.i * m->num_u + c.j, k2 = k + m->num_u;
  const float a = herm(v[k], d[k], v[k + 1], d[k + 1], 1.f, c.fu);
  const float b = herm(v[k2], d[k2], v[k2 + 1], d[k2 + 1], 1.f, c.fu);
  if (dx) {
    *dx = (b - a) * m->inv_log_rho_step;
    *dy = ((1.f - c.fr) * herm_dx(v[k], d[k], v[k + 1], d[k + 1], 1.f, c.fu) +
           c.fr * herm_dx(v[k2], d[k2], v[k2 + 1], d[k2 + 1], 1.f, c.fu)) *
          m->inv_log_u_step;
  }
  return a + c.fr * (b - a);
}

float hm80_cubic_P(const Hm80Cubic &t, float rho, float u) {
  const HM80_params *m = t.m;
  if (!(u > 0.f) || !(rho > 0.f)) return 0.f;
  hm80_cell c;
  hm80_locate(m, hm80_clamp_log(hm80_log_input(rho)), hm80_clamp_log(hm80_log_input(u)), &c);
  if (!hm80_plain(c)) return hm80_exp(hm80_bilinear(m->log_P, m->num_u, &c));
  return hm80_exp(hm80_cubic_eval(m, m->log_P, t.dP, c, nullptr, nullptr));
}

float hm80_cubic_T(const Hm80Cubic &t, float rho, float u) {
  const HM80_params *m = t.m;
  if (!(u > 0.f) || !(rho > 0.f)) return 0.f;
  hm80_cell c;
  hm80_locate(m, hm80_clamp_log(hm80_log_input(rho)), hm80_clamp_log(hm80_log_input(u)), &c);
  if (!hm80_plain(c)) return hm80_exp(hm80_bilinear(m->log_T, m->num_u, &c));
  return hm80_exp(hm80_cubic_eval(m, m->log_T, t.dT, c, nullptr, nullptr));
}

/* c_s of the cubic interpolant, floored as the library's kernel. */
float hm80_cubic_c(const Hm80Cubic &t, float rho, float u) {
  const HM80_params *m = t.m;
  if (!(u > 0.f) || !(rho > 0.f)) return m->c_min;
  hm80_cell c;
  hm80_locate(m, hm80_clamp_log(logf(rho)), hm80_clamp_log(logf(u)), &c);
  if (!hm80_plain(c)) return HM80_soundspeed_from_internal_energy(rho, u, m);
  float dx, dy;
  const float L = hm80_cubic_eval(m, m->log_P, t.dP, c, &dx, &dy);
  const float P = hm80_exp(L), P_rho = P / rho;
  float c2 = P_rho * (dx + P_rho / u * dy);
  if (!(c2 > P_rho)) c2 = P_rho;
  const float cs = sqrtf(c2);
  return cs > m->c_min ? cs : m->c_min;
}

Inputs hm80_inputs(const HM80_params &m, size_t n, unsigned seed) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<float> U(0, 1);
  Inputs in;
  for (size_t k = 0; k < n; ++k) {
    in.rho.push_back(std::exp(m.log_rho_min + U(g) * (m.num_rho - 1) * m.log_rho_step));
    in.u.push_back(std::exp(m.log_u_min + U(g) * (m.num_u - 1) * m.log_u_step));
  }
  return in;
}

void bench_hm80(int id, const std::string &dir, size_t n, int repeats) {
  const HM80_params *lib = &eos_planetary_material(id)->p.HM80;
  const auto raw = eoskit::tables::read_hm80_table(dir + "/" + table_file(id), 0);
  const auto defects = eoskit::tables::inspect_hm80_table(raw);
  const int nr = lib->num_rho, nu = lib->num_u;
  const char *name = mat_name(id);
  std::printf("\n-- %d %s %dx%d: %s\n", id, name, nr, nu, defects.summary().c_str());

  /* Per-node defects (inspect_hm80_table's criteria, per node). */
  std::vector<char> bP((size_t)nr * nu, 0), bT(bP.size(), 0);
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j < nu; ++j) {
      const size_t k = (size_t)i * nu + j;
      const double P = raw.P[k], T = raw.T[k];
      bool b = !std::isfinite(P) || !(P > 0) || P > eoskit::tables::kImplausiblePressure;
      b = b || (j > 0 && P < raw.P[k - 1]) || (j + 1 < nu && raw.P[k + 1] < P);
      bP[k] = b;
      bT[k] = !std::isfinite(T) || !(T > 0) || (j > 0 && T < raw.T[k - 1]) ||
              (j + 1 < nu && raw.T[k + 1] < T);
    }

  Hm80Owned full;
  hm80_slopes(*lib, lib->log_P, full.dP);
  hm80_slopes(*lib, lib->log_T, full.dT);
  const Hm80Cubic cub_full{lib, full.dP.data(), full.dT.data()};

  Hm80Owned half;
  const int hr = (nr + 1) / 2, hu = (nu + 1) / 2;
  for (int i = 0; i < hr; ++i)
    for (int j = 0; j < hu; ++j) {
      const size_t k = (size_t)(2 * i) * nu + 2 * j;
      half.log_P.push_back(lib->log_P[k]);
      half.log_T.push_back(lib->log_T[k]);
    }
  half.p = *lib;
  half.p.num_rho = hr;
  half.p.num_u = hu;
  half.p.log_rho_step = 2 * lib->log_rho_step;
  half.p.inv_log_rho_step = 1.f / half.p.log_rho_step;
  half.p.log_u_step = 2 * lib->log_u_step;
  half.p.inv_log_u_step = 1.f / half.p.log_u_step;
  half.p.log_P = half.log_P.data();
  half.p.log_T = half.log_T.data();
  half.p.num_s = 0;
  half.p.isen_log_u = nullptr;
  half.p.isen_s = nullptr;
  hm80_slopes(half.p, half.p.log_P, half.dP);
  hm80_slopes(half.p, half.p.log_T, half.dT);
  const Hm80Cubic cub_half{&half.p, half.dP.data(), half.dT.data()};

  /* True c_s at a node: thermodynamic, central differences of the full
   * table's log P (one-sided at the edges are not used: interior only). */
  auto c_true = [&](int i, int j) {
    const size_t k = (size_t)i * nu + j;
    const double h_r = raw.log_rho_step, h_u = raw.log_u_step;
    const double Lx = (std::log(raw.P[k + nu]) - std::log(raw.P[k - nu])) / (2 * h_r);
    const double Ly = (std::log(raw.P[k + 1]) - std::log(raw.P[k - 1])) / (2 * h_u);
    const double rho = std::exp(raw.log_rho_min + i * h_r), u = std::exp(raw.log_u_min + j * h_u);
    const double Pr = raw.P[k] / rho;
    double c2 = Pr * (Lx + Pr / u * Ly);
    if (!(c2 > Pr)) c2 = Pr;
    return std::sqrt(c2);
  };

  std::vector<double> eP[2], ec[2], eT[2];
  long exP = 0, exc = 0, exT = 0, n_nodes = 0;
  struct Node {
    float rho, u;
    double P0, c0, T0;
    bool bp, bc, bt;
  };
  std::vector<Node> nodes;
  const int i_max = 2 * (hr - 1), j_max = 2 * (hu - 1);
  for (int i = 1; i <= i_max; ++i)
    for (int j = 1; j <= j_max; ++j) {
      if (i % 2 == 0 && j % 2 == 0) continue;
      ++n_nodes;
      const size_t k = (size_t)i * nu + j;
      const int ih = std::min(i / 2, hr - 2), jh = std::min(j / 2, hu - 2);
      bool p = bP[k], t = bT[k];
      for (int a = ih; a <= ih + 1; ++a)
        for (int b = std::max(0, jh - 1); b <= std::min(hu - 1, jh + 2); ++b) {
          const size_t kk = (size_t)(2 * a) * nu + 2 * b;
          p = p || bP[kk];
          t = t || bT[kk];
        }
      /* c_true's differences read the four neighbours in the full table. */
      bool c = p || i + 1 >= nr || j + 1 >= nu || bP[k - 1] || bP[k + 1] || bP[k - nu] ||
               bP[k + nu];
      const float rho = std::exp(raw.log_rho_min + i * raw.log_rho_step);
      const float u = std::exp(raw.log_u_min + j * raw.log_u_step);
      if (p) {
        ++exP;
      } else {
        eP[0].push_back(rel(HM80_pressure_from_internal_energy(rho, u, &half.p), raw.P[k]));
        eP[1].push_back(rel(hm80_cubic_P(cub_half, rho, u), raw.P[k]));
      }
      if (c) {
        ++exc;
      } else {
        const double c0 = c_true(i, j);
        ec[0].push_back(rel(HM80_soundspeed_from_internal_energy(rho, u, &half.p), c0));
        ec[1].push_back(rel(hm80_cubic_c(cub_half, rho, u), c0));
      }
      if (t) {
        ++exT;
      } else {
        eT[0].push_back(rel(HM80_temperature_from_internal_energy(rho, u, &half.p), raw.T[k]));
        eT[1].push_back(rel(hm80_cubic_T(cub_half, rho, u), raw.T[k]));
      }
    }
  /* Validation: the half table at its own interior nodes = the library. */
  long val_n = 0, val_bad = 0;
  for (int i = 1; i < hr - 1; ++i)
    for (int j = 1; j < hu - 1; ++j) {
      const float rho = std::exp(raw.log_rho_min + 2 * i * raw.log_rho_step);
      const float u = std::exp(raw.log_u_min + 2 * j * raw.log_u_step);
      const float a = HM80_pressure_from_internal_energy(rho, u, lib);
      const float b = HM80_pressure_from_internal_energy(rho, u, &half.p);
      ++val_n;
      if (!(std::fabs(a - b) <= 1e-4f * std::fabs(a))) ++val_bad;
    }
  std::printf("  validation: half table at its own interior nodes vs library full table: "
              "%ld of %ld differ by > 1e-4\n",
              val_bad, val_n);
  std::printf("  half-resolution test: %ld dropped nodes; excluded (defective stencil): "
              "P %ld, c_s %ld, T %ld\n",
              n_nodes, exP, exc, exT);

  const Inputs tin = hm80_inputs(*lib, n, id);
  auto emit = [&](const char *fn, const std::vector<double> &t, const std::vector<double> *e,
                  long ex) {
    const std::string ref = "half-resolution test";
    add_row("hm80", name, id, fn, "O(1) bilinear (library)", ref, t[0], stats_of(e[0]), ex);
    add_row("hm80", name, id, fn, "Steffen cubic-u x lin-rho", ref, t[1], stats_of(e[1]), ex);
  };
  {
    auto o = [lib](float r, float u) { return HM80_pressure_from_internal_energy(r, u, lib); };
    auto c = [cub_full](float r, float u) { return hm80_cubic_P(cub_full, r, u); };
    emit("P", time_all({loop(o), loop(c)}, tin, repeats), eP, exP);
  }
  {
    auto o = [lib](float r, float u) { return HM80_soundspeed_from_internal_energy(r, u, lib); };
    auto c = [cub_full](float r, float u) { return hm80_cubic_c(cub_full, r, u); };
    emit("c_s", time_all({loop(o), loop(c)}, tin, repeats), ec, exc);
  }
  {
    auto o = [lib](float r, float u) { return HM80_temperature_from_internal_energy(r, u, lib); };
    auto c = [cub_full](float r, float u) { return hm80_cubic_T(cub_full, r, u); };
    emit("T", time_all({loop(o), loop(c)}, tin, repeats), eT, exT);
  }
}

}  // namespace

int main(int argc, char **argv) {
  std::string tables = "../shared/eos_tables", tsv = "benchmarks-error.tsv";
  int repeats = 15;
  size_t n = 4096, n_err = 200000;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--tables" && k + 1 < argc)
      tables = argv[++k];
    else if (a == "--tsv" && k + 1 < argc)
      tsv = argv[++k];
    else if (a == "--repeats" && k + 1 < argc)
      repeats = std::max(1, std::atoi(argv[++k]));
    else if (a == "--n" && k + 1 < argc)
      n = (size_t)std::max(256, std::atoi(argv[++k]));
    else {
      std::fprintf(stderr, "usage: %s [--tables DIR] [--tsv FILE] [--repeats N] [--n N]\n",
                   argv[0]);
      return a == "--help" ? 0 : 2;
    }
  }
  const std::vector<int> ids = {0, 100, 101, 102, 103, 104, 200, 201, 202,
                                300, 301, 302, 303, 305, 306, 307};
  eos_init_options o{};
  o.parameter_file = nullptr; /* SI internal units (the raw tables are SI) */
  o.table_directory = tables.c_str();
  o.material_ids = ids.data();
  o.num_material_ids = ids.size();
  if (eos_init_with_options(&o) != EOS_SUCCESS) {
    std::fprintf(stderr, "eos_init failed: %s\n", eos_last_error_message());
    return 1;
  }
  std::printf("eoskit run time against error: %zu in-cache random states per timing run, "
              "median of %d runs (per-thread CPU time, methods interleaved); SI units\n",
              n, repeats);
  std::printf("columns: ID material function method ns/call n(errors) median p95 max "
              "excluded\n");
  bench_ideal_gas(n, repeats, n_err);
  std::printf("\n== Tillotson: library float P / double c_s, T vs the double helpers; SWIFT's "
              "float formulas ==\n");
  for (int id : {100, 101, 102, 103, 104}) bench_tillotson(id, n, repeats, n_err);
  std::printf("\n== HM80: half-resolution test (every other node), library bilinear vs Steffen "
              "cubic ==\n");
  for (int id : {200, 201, 202}) bench_hm80(id, tables, n, repeats);
  std::printf("\n== SESAME-style: half-resolution test, direct / O(1) (same results) vs Steffen "
              "cubic ==\n");
  for (int id : {300, 301, 302, 303, 305, 306, 307}) bench_sesame(id, tables, n, repeats);
  eos_clean();

  FILE *f = std::fopen(tsv.c_str(), "w");
  if (!f) {
    std::fprintf(stderr, "cannot write %s\n", tsv.c_str());
    return 1;
  }
  std::fprintf(f, "family\tmaterial\tid\tfunction\tmethod\treference\tns_per_call\tn_err\t"
                  "err_median\terr_p95\terr_p99\terr_max\texcluded\n");
  for (const Row &r : g_rows)
    std::fprintf(f, "%s\t%s\t%d\t%s\t%s\t%s\t%.3f\t%ld\t%.4g\t%.4g\t%.4g\t%.4g\t%ld\n",
                 r.family.c_str(), r.material.c_str(), r.id, r.func.c_str(), r.method.c_str(),
                 r.reference.c_str(), r.ns, r.e.n, r.e.med, r.e.p95, r.e.p99, r.e.max,
                 r.excluded);
  std::fclose(f);
  std::printf("\nTSV: %s (%zu rows)\n", tsv.c_str(), g_rows.size());
  return 0;
}
