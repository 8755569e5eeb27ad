/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit accuracy benchmark (planetary build): prints figures, no pass/fail.
 *
 *   eoskit_bench_accuracy [--tables DIR] [--tsv FILE]
 *
 * Sections (doc/benchmarks-accuracy.md explains each and holds the output of
 * one run):
 *   1  Tillotson c_s vs finite differences of the thermodynamic c^2, and
 *      SWIFT's blended c_s on the same grid, per region.
 *   2  Tillotson cold curve vs a long double RK4 integration, and SWIFT's
 *      10^8-step float Euler table; build times.
 *   3  Inverses rho(P, T) and rho(P, u) (Tillotson, SESAME-style), and SWIFT's
 *      bisection rho(P, T) on the same states.
 *   4  Round trips for every loaded material, 1e5 random in-table states.
 *   5  Table P(rho, u) vs SWIFT's bilinear-in-log method.
 *   6  ns per call of P, c_s, T.
 * Internal units are SI (no parameter file), as SWIFT's Tillotson cold curve
 * is built in SI.  Every table is printed and also written to the TSV file
 * (default ./benchmarks-accuracy.tsv). */
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <sys/stat.h>
#include <thread>
#include <vector>

#include "eos.h"
#include "equation_of_state.h"
#include "equation_of_state/planetary/registry.hpp"
#include "eval_counts.hpp"
#include "swift_reference.hpp"
#include "tables/table_reader.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/* ----------------------------------------------------------- output ---- */

std::ofstream tsv;

std::string fmt(const char *f, double x) {
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}
std::string e1(double x) { return fmt("%.1e", x); }
std::string pct(double x) { return fmt("%.2f", 100. * x); }
std::string num(long x) { return std::to_string(x); }

struct Table {
  std::string id, title;
  std::vector<std::string> cols;
  std::vector<std::vector<std::string>> rows;
  Table(std::string i, std::string t, std::vector<std::string> c)
      : id(std::move(i)), title(std::move(t)), cols(std::move(c)) {}
  void add(std::vector<std::string> r) { rows.push_back(std::move(r)); }
  void print() const {
    std::vector<size_t> w(cols.size());
    for (size_t k = 0; k < cols.size(); ++k) w[k] = cols[k].size();
    for (const auto &r : rows)
      for (size_t k = 0; k < r.size() && k < w.size(); ++k) w[k] = std::max(w[k], r[k].size());
    std::printf("\n[%s] %s\n", id.c_str(), title.c_str());
    auto line = [&](const std::vector<std::string> &r) {
      for (size_t k = 0; k < r.size(); ++k)
        std::printf(k == 0 ? "%-*s" : "  %*s", (int)w[k], r[k].c_str());
      std::printf("\n");
    };
    line(cols);
    for (const auto &r : rows) line(r);
    std::fflush(stdout);
    tsv << "# [" << id << "] " << title << "\nsection";
    for (const auto &c : cols) tsv << "\t" << c;
    tsv << "\n";
    for (const auto &r : rows) {
      tsv << id;
      for (const auto &c : r) tsv << "\t" << c;
      tsv << "\n";
    }
    tsv.flush();
  }
};

/* Order statistics of a sample (sorted on first use). */
struct Dist {
  std::vector<double> v;
  bool sorted = false;
  void add(double x) {
    v.push_back(x);
    sorted = false;
  }
  void sort() {
    if (!sorted) std::sort(v.begin(), v.end());
    sorted = true;
  }
  double q(double f) {
    if (v.empty()) return NAN;
    sort();
    return v[(size_t)std::min((double)v.size() - 1, std::floor(f * (v.size() - 1) + 0.5))];
  }
  double median() { return q(0.5); }
  double max() { return q(1.); }
  size_t n() const { return v.size(); }
  double frac_le(double x) {
    if (v.empty()) return NAN;
    sort();
    return (double)(std::upper_bound(v.begin(), v.end(), x) - v.begin()) / v.size();
  }
};

double rel(double got, double want) {
  if (got == want) return 0.;
  return std::fabs(got - want) / std::fmax(std::fabs(want), 1e-300);
}

/* ---------------------------------------------------------- materials -- */

const int til_ids[] = {100, 101, 102, 103, 104};
const int hm80_ids[] = {200, 201, 202};
const int sesame_ids[] = {300, 301, 302, 303, 305, 306, 307};

std::vector<int> all_ids() {
  std::vector<int> v(std::begin(til_ids), std::end(til_ids));
  v.insert(v.end(), std::begin(hm80_ids), std::end(hm80_ids));
  v.insert(v.end(), std::begin(sesame_ids), std::end(sesame_ids));
  return v;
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

eos_planetary_material_id mid(int id) { return (eos_planetary_material_id)id; }
const eos_material &mat(int id) { return *eos_planetary_material(id); }
const Til_params &til(int id) { return mat(id).p.Til; }

int init_materials(const std::vector<int> &ids, const std::string &dir) {
  eos_init_options o{};
  o.parameter_file = nullptr; /* SI internal units */
  o.table_directory = dir.c_str();
  o.material_ids = ids.data();
  o.num_material_ids = ids.size();
  return eos_init_with_options(&o);
}

/* A random in-table state (rho, u) of a loaded material (float, SI).
 *  Tillotson: rho log-uniform on [rho_min, rho_max] (1 - 1e5 kg/m^3),
 *             u = u_cold(rho) + C_V T with T log-uniform on [1, 1e6] K.
 *  HM80:      log-uniform on the table's rho and u ranges.
 *  SESAME:    rho log-uniform on the table's density range (without the
 *             rho = 0 placeholder), u log-uniform between the largest first
 *             and smallest last u (T > 0 entries) of the two rows around rho. */
struct State {
  float rho, u;
};
State sample_state(int id, std::mt19937_64 &rng) {
  std::uniform_real_distribution<double> U(0., 1.);
  const eos_material &m = mat(id);
  for (;;) {
    if (m.family == eos_family_Til) {
      const Til_params &p = m.p.Til;
      const float rho = (float)std::exp(std::log(p.rho_min) +
                                        U(rng) * (std::log(p.rho_max) - std::log(p.rho_min)));
      const double T = std::exp(U(rng) * std::log(1e6));
      const float u = (float)(til_u_cold_d(&p, rho) + (double)p.C_V * T);
      if (u > 0.f) return {rho, u};
    } else if (m.family == eos_family_HM80) {
      const HM80_params &t = m.p.HM80;
      const double lr = t.log_rho_min + U(rng) * (t.num_rho - 1) * (double)t.log_rho_step;
      const double lu = t.log_u_min + U(rng) * (t.num_u - 1) * (double)t.log_u_step;
      return {(float)std::exp(lr), (float)std::exp(lu)};
    } else {
      const SESAME_params &t = m.p.SESAME;
      const double lr = t.log_rho[1] + U(rng) * (t.log_rho[t.num_rho - 1] - t.log_rho[1]);
      int i = 0;
      while (i + 2 < t.num_rho && t.log_rho[i + 1] <= lr) ++i;
      const int nT = t.num_T;
      const double lo = std::max(t.log_u[i * nT + 1], t.log_u[(i + 1) * nT + 1]);
      const double hi = std::min(t.log_u[i * nT + nT - 1], t.log_u[(i + 1) * nT + nT - 1]);
      if (!(hi > lo)) continue;
      const double lu = lo + U(rng) * (hi - lo);
      return {(float)std::exp(lr), (float)std::exp(lu)};
    }
  }
}

/* Runs f(k) for k in [0, n) on two threads (the kernels are pure). */
void parallel_for(long n, const std::function<void(long)> &f) {
  const int nt = 2;
  std::vector<std::thread> th;
  for (int t = 0; t < nt; ++t)
    th.emplace_back([&, t] {
      for (long k = t; k < n; k += nt) f(k);
    });
  for (auto &x : th) x.join();
}

/* ns per call of fn over the states (scalar loop, states in cache; the
 * in-order double accumulation keeps the loop scalar); best of `tries`. */
template <class Fn>
double ns_per_call(Fn fn, const std::vector<float> &a, const std::vector<float> &b, int reps,
                   int tries = 5) {
  double best = HUGE_VAL;
  static volatile double sink;
  for (int rep = 0; rep < tries; ++rep) {
    double acc = 0;
    const auto t0 = Clock::now();
    for (int r = 0; r < reps; ++r)
      for (size_t k = 0; k < a.size(); ++k) acc += fn(a[k], b[k]);
    const double s = seconds_since(t0);
    sink = acc;
    best = std::min(best, 1e9 * s / ((double)reps * a.size()));
  }
  (void)sink;
  return best;
}

/* ---------------------------------------------------- 1: sound speed --- */

void section_soundspeed() {
  Table t("1", "Tillotson c_s: relative error vs 4th-order finite differences (double) of "
               "c^2 = dP/drho|_u + P/rho^2 dP/du|_rho; eoskit vs SWIFT's blended formula (float)",
          {"material", "region", "n", "eoskit_median", "eoskit_p95", "eoskit_max",
           "eoskit<=1e-4", "SWIFT_median", "SWIFT_p95", "SWIFT_max", "SWIFT_double_median"});
  Table tb("1b", "Tillotson c_s grid: states left out of table 1 (band = 3e-4 relative around "
                 "eta = 1, eta_min, eta_zero, u = u_iv, u_cv and the P_min floor crossing)",
           {"material", "grid_states", "in_band", "floored", "floored_not_c_s_min",
            "unresolved_c2<1e-8_scale", "compared"});
  const char *rn[4] = {"cold", "hot", "hybrid", "taper"};
  for (int id : til_ids) {
    const Til_params &p = til(id);
    const swiftref::TilNum m = swiftref::til_num(p);
    std::vector<double> etas, us;
    for (double le = std::log(0.3); le <= std::log(30.); le += 0.007) etas.push_back(std::exp(le));
    if (m.eta_min > m.eta_zero)
      for (int k = 0; k <= 200; ++k) etas.push_back(m.eta_zero + (m.eta_min - m.eta_zero) * k / 200.);
    for (double e = 0.9; e < 1.1; e += 0.001) etas.push_back(e);
    for (double lu = std::log(1e-3 * m.u_iv); lu <= std::log(20 * m.u_cv); lu += 0.015)
      us.push_back(std::exp(lu));
    for (int k = 0; k <= 250; ++k) us.push_back(m.u_iv + (m.u_cv - m.u_iv) * k / 250.);
    us.push_back(0.);
    Dist ours[4], sw[4], swd[4];
    long band = 0, floored = 0, mismatch = 0, unresolved = 0, total = 0;
    const double c_min = p.c_s_min;
    for (double e : etas)
      for (double uu : us) {
        ++total;
        const float rf = (float)(e * m.rho_0), uf = (float)uu;
        const double rho = rf, u = uf;
        if (swiftref::near_boundary(m, rho, u, 3e-4)) {
          ++band;
          continue;
        }
        double scale;
        const double c2 = swiftref::fd_c2(m, rho, u, &scale);
        const double got = Til_soundspeed_from_internal_energy(rf, uf, &p);
        if (c2 <= c_min * c_min * 1.01) {
          ++floored;
          if (c2 < c_min * c_min * 0.99 && got != (float)c_min) ++mismatch;
          continue;
        }
        if (c2 < 1e-8 * scale) {
          ++unresolved;
          continue;
        }
        const double want = std::sqrt(c2);
        const int r = swiftref::til_region(m, rho, u);
        ours[r].add(rel(got, want));
        sw[r].add(rel(swiftref::swift_til_cs<float>(p, rf, uf), want));
        swd[r].add(rel(swiftref::swift_til_cs<double>(p, rho, u), want));
      }
    long compared = 0;
    for (int r = 0; r < 4; ++r) {
      if (ours[r].n() == 0) continue;
      compared += ours[r].n();
      t.add({mat_name(id), rn[r], num(ours[r].n()), e1(ours[r].median()), e1(ours[r].q(0.95)),
             e1(ours[r].max()), ours[r].max() <= 1e-4 ? "yes" : "NO", e1(sw[r].median()),
             e1(sw[r].q(0.95)), e1(sw[r].max()), e1(swd[r].median())});
    }
    tb.add({mat_name(id), num(total), num(band), num(floored), num(mismatch), num(unresolved),
            num(compared)});
  }
  t.print();
  tb.print();
}

/* ------------------------------------------------------ 2: cold curve -- */

/* u_cold at each target density by RK4 in long double in x = ln rho from
 * (rho_0, 0), step h (the last step to each target shortened). */
std::vector<long double> rk4_cold(const swiftref::TilNum &m, const std::vector<double> &rho,
                                  long double h) {
  using L = long double;
  std::vector<long double> out(rho.size());
  std::vector<size_t> idx(rho.size());
  for (size_t k = 0; k < idx.size(); ++k) idx[k] = k;
  std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return rho[a] < rho[b]; });
  auto f = [&](L x, L u) {
    const L r = std::exp(x);
    return swiftref::ref_P<L>(m, r, u) / r;
  };
  const L x0 = std::log((L)m.rho_0);
  for (int dir = 1; dir >= -1; dir -= 2) {
    L x = x0, u = 0;
    auto step_to = [&](L target) {
      while ((target - x) * dir > 0) {
        const L hh = (std::fabs(target - x) < h) ? target - x : dir * h;
        const L k1 = f(x, u), k2 = f(x + hh / 2, u + hh / 2 * k1),
                k3 = f(x + hh / 2, u + hh / 2 * k2), k4 = f(x + hh, u + hh * k3);
        u += hh / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        x += hh;
      }
    };
    if (dir > 0) {
      for (size_t k : idx)
        if (rho[k] >= m.rho_0) {
          step_to(std::log((L)rho[k]));
          out[k] = u;
        }
    } else {
      for (auto it = idx.rbegin(); it != idx.rend(); ++it)
        if (rho[*it] < m.rho_0) {
          step_to(std::log((L)rho[*it]));
          out[*it] = u;
        }
    }
  }
  return out;
}

std::map<int, swiftref::SwiftTil> swift_til; /* SWIFT's cold tables, built in section 2 */
std::map<int, double> load_ms;             /* eos_init of one material alone */

void section_cold_curve() {
  Table t("2", "Tillotson u_cold(rho) on 100 - 1e5 kg/m^3 vs long double RK4 (step 2e-5 in "
               "ln rho): relative error where |u_cold| >= 1e-6 A/rho_0; build times",
          {"material", "n_points", "eoskit_median", "eoskit_max", "eoskit_max_abs/(A/rho_0)",
           "SWIFT_median", "SWIFT_max", "SWIFT_max_abs/(A/rho_0)", "SWIFT_nodes_median",
           "SWIFT_nodes_max", "eoskit_max_|u|>=1e-3A/rho_0", "SWIFT_max_|u|>=1e-3A/rho_0",
           "ref_self_check", "eoskit_cold_ms", "eoskit_material_ms",
           "SWIFT_build_s"});
  const std::vector<float> nodes = swiftref::SwiftTil::node_densities();
  for (int id : til_ids) {
    const Til_params &p = til(id);
    const swiftref::TilNum m = swiftref::til_num(p);
    swiftref::SwiftTil sw(p);
    const auto t0 = Clock::now();
    sw.set_u_cold(); /* 10^4 nodes x 10^4 float Euler steps */
    const double swift_s = seconds_since(t0);
    /* Evaluation points: 2000 log-spaced floats, then every 10th SWIFT node. */
    const int n_pts = 2000;
    std::vector<double> rho;
    for (int k = 0; k < n_pts; ++k)
      rho.push_back((float)std::exp(std::log(100.) + (std::log(1e5) - std::log(100.)) * k / (n_pts - 1)));
    for (size_t i = 0; i < nodes.size(); i += 10) rho.push_back(nodes[i]);
    const auto ref = rk4_cold(m, rho, 2e-5L);
    const auto ref2 = rk4_cold(m, rho, 4e-5L);
    const double scale = m.A / m.rho_0, tiny = 1e-6 * scale;
    Dist ours, swf, swn;
    double ours_big = 0, sw_big = 0;
    double ours_abs = 0, sw_abs = 0, self = 0;
    long n_cmp = 0;
    for (size_t k = 0; k < rho.size(); ++k) {
      const double r = (double)ref[k];
      if (std::fabs(r) >= tiny) self = std::max(self, (double)std::fabs((ref2[k] - ref[k]) / ref[k]));
      if ((int)k < n_pts) {
        const double a = til_u_cold_d(&p, rho[k]);
        const double b = sw.fast_u_cold((float)rho[k]);
        ours_abs = std::max(ours_abs, std::fabs(a - r) / scale);
        sw_abs = std::max(sw_abs, std::fabs(b - r) / scale);
        if (std::fabs(r) >= tiny) {
          ++n_cmp;
          ours.add(rel(a, r));
          swf.add(rel(b, r));
          if (std::fabs(r) >= 1e-3 * scale) {
            ours_big = std::max(ours_big, rel(a, r));
            sw_big = std::max(sw_big, rel(b, r));
          }
        }
      } else if (std::fabs(r) >= tiny) {
        swn.add(rel(sw.A1_u_cold[(k - n_pts) * 10], r));
      }
    }
    t.add({mat_name(id), num(n_cmp), e1(ours.median()), e1(ours.max()), e1(ours_abs),
           e1(swf.median()), e1(swf.max()), e1(sw_abs), e1(swn.median()), e1(swn.max()), e1(ours_big), e1(sw_big), e1(self),
           fmt("%.3f", p.build_ms_cold_curve), fmt("%.1f", load_ms[id]), fmt("%.2f", swift_s)});
    swift_til.emplace(id, std::move(sw));
  }
  t.print();
}

/* ------------------------------------------------------- 3: inverses --- */

void section_inverses() {
  const int n = 20000;
  Table ta("3a", "Tillotson rho(P, T), eoskit: states rho log-uniform 100 - 1e5 kg/m^3, T "
                 "log-uniform 1 - 1e5 K; double = til_density_from_pressure_and_temperature_d "
                 "on the double P, float = the public float kernels (P(rho,T) then rho(P,T))",
           {"material", "states", "on_P_floor", "d_exact<=1e-6_%", "d_other_root_%", "d_fail_%",
            "d_evals_mean", "d_evals_max", "f<=1e-6_%", "f<=1e-6_%_rho>16384", "f_median",
            "f_p99", "f_max", "f_other_root_%", "f_bit_exact_%_rho>16384", "ns_per_call_f"});
  Table tb("3b", "Tillotson rho(P, T), SWIFT's bisection (float, SWIFT's P(rho,T) with its "
                 "Euler cold table) on the same states",
           {"material", "states", "<=1e-6_%", "<=1e-6_%_rho<=16384", "<=1e-6_%_rho>16384",
            "bit_exact_%_rho>16384", "median", "p99", "max", "other_root_%", "error()_%",
            "iters_mean", "at_cap_200_%", "ns_per_call"});
  Table tc("3c", "Tillotson rho(P, u), eoskit: same densities, u = u_cold(rho) + C_V T, "
                 "rho_ref = 1.03 rho; double and float as in 3a",
           {"material", "states", "on_P_floor", "d_exact<=1e-6_%", "d_other_root_%", "d_fail_%",
            "d_evals_mean", "d_evals_max", "f<=1e-6_%", "f_median", "f_p99", "f_max",
            "f_other_root_%", "ns_per_call_f"});
  for (int id : til_ids) {
    const Til_params &p = til(id);
    const swiftref::SwiftTil &sw = swift_til.at(id);
    std::mt19937_64 rng(1000 + id);
    std::uniform_real_distribution<double> U(0., 1.);
    std::vector<float> rs, Ts, us;
    for (int k = 0; k < n; ++k) {
      rs.push_back((float)std::exp(std::log(100.) + U(rng) * (std::log(1e5) - std::log(100.))));
      Ts.push_back((float)std::exp(U(rng) * std::log(1e5)));
    }
    for (int k = 0; k < n; ++k) us.push_back((float)(til_u_cold_d(&p, rs[k]) + (double)p.C_V * Ts[k]));
    /* 3a and 3b */
    long floor_ex = 0, d_ex = 0, d_oth = 0, d_fail = 0, f_oth = 0, s_oth = 0, s_err = 0, cap = 0;
    long f_hi_n = 0, f_hi_ok = 0, s_hi_n = 0, s_hi_ok = 0, s_lo_n = 0, s_lo_ok = 0, used = 0;
    long f_hi_bit = 0, s_hi_bit = 0;
    double ev_sum = 0, it_sum = 0;
    long ev_max = 0;
    Dist fe, se;
    std::vector<float> Pf_list, Tf_list, Ps_list;
    for (int k = 0; k < n; ++k) {
      const float rf = rs[k], Tf = Ts[k];
      const double rho = rf, T = Tf;
      const double u = til_u_cold_d(&p, rho) + (double)p.C_V * T;
      const double P = til_P_d(&p, rho, u, nullptr, nullptr);
      const float Pf = Til_pressure_from_density_and_temperature(rf, Tf, &p);
      const float Ps = sw.pressure_from_temperature(rf, Tf);
      if (!(P > p.P_min * (1 + 1e-6)) || !(Pf > p.P_min) || !(Ps > p.P_min)) {
        ++floor_ex;
        continue;
      }
      ++used;
      const bench::Counted c = bench::count_til_rho_PT(&p, P, T);
      ev_sum += c.evaluations;
      ev_max = std::max(ev_max, c.evaluations);
      if (rel(c.result, rho) <= 1e-6)
        ++d_ex;
      else if (rel(til_P_d(&p, c.result, til_u_cold_d(&p, c.result) + (double)p.C_V * T, nullptr,
                           nullptr),
                   P) <= 1e-6)
        ++d_oth;
      else
        ++d_fail;
      const float r2 = Til_density_from_pressure_and_temperature(Pf, Tf, &p);
      const double ef = rel(r2, rho);
      fe.add(ef);
      if (ef > 1e-6 && rel(Til_pressure_from_density_and_temperature(r2, Tf, &p), Pf) <= 1e-5) ++f_oth;
      if (rho > 16384) {
        ++f_hi_n;
        f_hi_ok += ef <= 1e-6;
        f_hi_bit += r2 == rf;
      }
      int it;
      bool err;
      const float r3 = sw.density_from_pressure_and_temperature(Ps, Tf, &it, &err);
      const double es = err ? 1. : rel(r3, rho);
      se.add(es);
      s_err += err;
      it_sum += it;
      cap += it >= 200;
      if (!err && es > 1e-6 && rel(sw.pressure_from_temperature(r3, Tf), Ps) <= 1e-5) ++s_oth;
      if (rho > 16384) {
        ++s_hi_n;
        s_hi_ok += es <= 1e-6;
        s_hi_bit += !err && r3 == rf;
      } else {
        ++s_lo_n;
        s_lo_ok += es <= 1e-6;
      }
      Pf_list.push_back(Pf);
      Tf_list.push_back(Tf);
      Ps_list.push_back(Ps);
    }
    const double ns_f = ns_per_call(
        [&](float P, float T) { return Til_density_from_pressure_and_temperature(P, T, &p); },
        Pf_list, Tf_list, 1);
    const double ns_s = ns_per_call(
        [&](float P, float T) {
          int it;
          bool err;
          return sw.density_from_pressure_and_temperature(P, T, &it, &err);
        },
        Ps_list, Tf_list, 1);
    const double N = (double)used;
    ta.add({mat_name(id), num(used), num(floor_ex), pct(d_ex / N), pct(d_oth / N), pct(d_fail / N),
            fmt("%.1f", ev_sum / N), num(ev_max), pct(fe.frac_le(1e-6)),
            pct(f_hi_n ? (double)f_hi_ok / f_hi_n : NAN), e1(fe.median()), e1(fe.q(0.99)),
            e1(fe.max()), pct(f_oth / N), pct(f_hi_n ? (double)f_hi_bit / f_hi_n : NAN),
            fmt("%.0f", ns_f)});
    tb.add({mat_name(id), num(used), pct(se.frac_le(1e-6)),
            pct(s_lo_n ? (double)s_lo_ok / s_lo_n : NAN), pct(s_hi_n ? (double)s_hi_ok / s_hi_n : NAN),
            pct(s_hi_n ? (double)s_hi_bit / s_hi_n : NAN), e1(se.median()), e1(se.q(0.99)), e1(se.max()), pct(s_oth / N), pct(s_err / N),
            fmt("%.1f", it_sum / N), pct(cap / N), fmt("%.0f", ns_s)});
    /* 3c: rho(P, u) */
    floor_ex = d_ex = d_oth = d_fail = f_oth = used = 0;
    ev_sum = 0;
    ev_max = 0;
    Dist fu;
    std::vector<float> Pl, ul, rl;
    for (int k = 0; k < n; ++k) {
      const float rf = rs[k], uf = us[k];
      const double rho = rf, u = uf;
      const double P = til_P_d(&p, rho, u, nullptr, nullptr);
      const float Pf = Til_pressure_from_internal_energy(rf, uf, &p);
      if (!(P > p.P_min * (1 + 1e-6)) || !(Pf > p.P_min)) {
        ++floor_ex;
        continue;
      }
      ++used;
      const bench::Counted c = bench::count_til_rho_Pu(&p, P, u, 1.03 * rho);
      ev_sum += c.evaluations;
      ev_max = std::max(ev_max, c.evaluations);
      if (rel(c.result, rho) <= 1e-6)
        ++d_ex;
      else if (c.result > 0 && rel(til_P_d(&p, c.result, u, nullptr, nullptr), P) <= 1e-6)
        ++d_oth;
      else
        ++d_fail;
      const float r2 = Til_density_from_pressure_and_internal_energy(Pf, uf, 1.03f * rf, -1.f, &p);
      const double ef = rel(r2, rho);
      fu.add(ef);
      if (ef > 1e-6 && r2 > 0 && rel(Til_pressure_from_internal_energy(r2, uf, &p), Pf) <= 1e-5) ++f_oth;
      Pl.push_back(Pf);
      ul.push_back(uf);
      rl.push_back(1.03f * rf);
    }
    size_t kk = 0;
    const double ns_u = ns_per_call(
        [&](float P, float u) {
          const float r = Til_density_from_pressure_and_internal_energy(P, u, rl[kk], -1.f, &p);
          kk = kk + 1 == rl.size() ? 0 : kk + 1;
          return r;
        },
        Pl, ul, 1);
    const double N2 = (double)used;
    tc.add({mat_name(id), num(used), num(floor_ex), pct(d_ex / N2), pct(d_oth / N2),
            pct(d_fail / N2), fmt("%.1f", ev_sum / N2), num(ev_max), pct(fu.frac_le(1e-6)),
            e1(fu.median()), e1(fu.q(0.99)), e1(fu.max()), pct(f_oth / N2), fmt("%.0f", ns_u)});
  }
  ta.print();
  tb.print();
  tc.print();

  Table td("3d", "SESAME-style rho(P, T) and rho(P, u) (float kernels; the solvers work in "
                 "double on the float interpolant): random in-table states (2000 for rho(P,u), "
                 "500 for rho(P,T)); P(rho,T) with T = T(rho,u); rho_ref = 1.03 rho; other "
                 "root: error > 1e-4 but P reproduced to 1e-5",
           {"material", "inverse", "states", "<=1e-6_%", "<=1e-5_%", "<=1e-4_%", "median", "p99",
            "max", "other_root_%", "fail_%", "evals_mean", "evals_max", "ns_per_call"});
  for (int id : sesame_ids) {
    const SESAME_params &t = mat(id).p.SESAME;
    std::mt19937_64 rng(2000 + id);
    std::vector<State> st;
    for (int k = 0; k < 2000; ++k) st.push_back(sample_state(id, rng));
    for (int which = 0; which < 2; ++which) {
      Dist e;
      long oth = 0, fail = 0, used = 0, ev_max = 0;
      double ev_sum = 0, secs = 0;
      const size_t n_states = which == 0 ? 500 : st.size();
      for (size_t k = 0; k < n_states; ++k) {
        const State &s = st[k];
        float P, b;
        if (which == 0) {
          b = gas_temperature_from_internal_energy(s.rho, s.u, mid(id));
          P = gas_pressure_from_density_and_temperature(s.rho, b, mid(id));
        } else {
          b = s.u;
          P = gas_pressure_from_internal_energy(s.rho, s.u, mid(id));
        }
        if (!(P > 0.f) || !(b > 0.f)) continue;
        ++used;
        const bench::Counted c = which == 0 ? bench::count_sesame_rho_PT(&t, P, b)
                                            : bench::count_sesame_rho_Pu(&t, P, b, 1.03f * s.rho);
        ev_sum += c.evaluations;
        ev_max = std::max(ev_max, c.evaluations);
        const auto t0 = Clock::now();
        const float r2 = which == 0
                             ? gas_density_from_pressure_and_temperature(P, b, mid(id))
                             : gas_density_from_pressure_and_internal_energy(P, b, 1.03f * s.rho,
                                                                             -1.f, mid(id));
        secs += seconds_since(t0);
        const double er = rel(r2, s.rho);
        e.add(er);
        if (er > 1e-4) {
          const float P2 = r2 > 0 ? (which == 0
                                         ? gas_pressure_from_density_and_temperature(r2, b, mid(id))
                                         : gas_pressure_from_internal_energy(r2, b, mid(id)))
                                  : -1.f;
          if (P2 > 0 && rel(P2, P) <= 1e-5)
            ++oth;
          else
            ++fail;
        }
      }
      const double N = (double)used;
      td.add({mat_name(id), which == 0 ? "rho(P,T)" : "rho(P,u)", num(used), pct(e.frac_le(1e-6)),
              pct(e.frac_le(1e-5)), pct(e.frac_le(1e-4)), e1(e.median()), e1(e.q(0.99)),
              e1(e.max()), pct(oth / N), pct(fail / N), fmt("%.1f", ev_sum / N), num(ev_max),
              fmt("%.0f", 1e9 * secs / N)});
    }
  }
  td.print();
}

/* ---------------------------------------------------- 4: round trips --- */

void section_round_trips() {
  const long n = 100000;
  Table t("4", "Round trips, float kernels, 1e5 random in-table states per material "
               "(relative error; rho->P->rho is rho -> P(rho,u) -> rho(P,u) with rho_ref = 1.03 "
               "rho; T->u->T is T -> P(rho,T) -> u(rho,P) -> T(rho,u)). p99 and worst are over "
               "the states whose inverse is unique; nonuniq = error > 1e-5 but the forward "
               "function reproduces its value to 1e-5 from the answer (P on its floor, flat or "
               "falling P(u), several roots)",
          {"material", "u->P->u_p99", "u->P->u_worst", "nonuniq_%", "u->s->u_p99",
           "u->s->u_worst", "nonuniq_%", "T->u->T_p99", "T->u->T_worst", "nonuniq_%",
           "rho->P->rho_p99", "rho->P->rho_worst", "nonuniq_%", "seconds"});
  auto same = [](double a, double b) { return std::fabs(a - b) <= 1e-5 * std::fmax(std::fabs(b), 1e-30); };
  for (int id : all_ids()) {
    std::mt19937_64 rng(3000 + id);
    std::vector<State> st(n);
    for (long k = 0; k < n; ++k) st[k] = sample_state(id, rng);
    std::vector<double> e[4];
    std::vector<char> nonuniq[4];
    for (int j = 0; j < 4; ++j) {
      e[j].assign(n, -1.);
      nonuniq[j].assign(n, 0);
    }
    const auto t0 = Clock::now();
    const auto m = mid(id);
    parallel_for(n, [&](long k) {
      const float rho = st[k].rho, u = st[k].u;
      const float P = gas_pressure_from_internal_energy(rho, u, m);
      const float u1 = gas_internal_energy_from_pressure(rho, P, m);
      e[0][k] = rel(u1, u);
      nonuniq[0][k] = e[0][k] > 1e-5 && same(gas_pressure_from_internal_energy(rho, u1, m), P);
      const float s = gas_entropy_from_internal_energy(rho, u, m);
      const float u2 = gas_internal_energy_from_entropy(rho, s, m);
      e[1][k] = rel(u2, u);
      nonuniq[1][k] =
          e[1][k] > 1e-5 && std::fabs(gas_entropy_from_internal_energy(rho, u2, m) - s) <=
                                1e-5 * std::fmax(std::fabs(s), 1.f);
      const float T = gas_temperature_from_internal_energy(rho, u, m);
      if (T > 0.f) {
        const float PT = gas_pressure_from_density_and_temperature(rho, T, m);
        const float u3 = gas_internal_energy_from_pressure(rho, PT, m);
        e[2][k] = rel(gas_temperature_from_internal_energy(rho, u3, m), T);
        nonuniq[2][k] = e[2][k] > 1e-5 && same(gas_pressure_from_internal_energy(rho, u3, m), PT);
      }
      if (P > 0.f) {
        const float r4 = gas_density_from_pressure_and_internal_energy(P, u, 1.03f * rho, -1.f, m);
        e[3][k] = rel(r4, rho);
        nonuniq[3][k] =
            e[3][k] > 1e-5 && r4 > 0.f && same(gas_pressure_from_internal_energy(r4, u, m), P);
      }
    });
    const double secs = seconds_since(t0);
    std::vector<std::string> row{mat_name(id)};
    for (int j = 0; j < 4; ++j) {
      Dist d;
      long nu = 0, tot = 0;
      for (long k = 0; k < n; ++k) {
        if (e[j][k] < 0) continue;
        ++tot;
        if (nonuniq[j][k])
          ++nu;
        else
          d.add(e[j][k]);
      }
      row.push_back(e1(d.q(0.99)));
      row.push_back(e1(d.max()));
      row.push_back(pct(tot ? (double)nu / tot : NAN));
    }
    row.push_back(fmt("%.1f", secs));
    t.add(row);
  }
  t.print();
}

/* ------------------------------------------- 5: tables vs SWIFT's P ---- */

template <class Ref>
std::vector<std::string> compare_table(int id, const Ref &ref, double lr_lo, double lr_hi,
                                       double lu_lo, double lu_hi) {
  std::mt19937_64 rng(4000 + id);
  std::uniform_real_distribution<double> ur(lr_lo - 0.5, lr_hi + 0.5), uu(lu_lo - 0.5, lu_hi + 0.5);
  long skipped = 0, knife = 0, beyond = 0;
  double worst_ratio = 0;
  Dist in, out;
  for (int k = 0; k < 100000; ++k) {
    const float rho = (float)std::exp(ur(rng)), u = (float)std::exp(uu(rng));
    bool touched, inside;
    double budget;
    const double want = ref.pressure(rho, u, &touched, &inside, &budget);
    if (touched || !std::isfinite(want) || want > 1e37) {
      ++skipped;
      continue;
    }
    const double got = gas_pressure_from_internal_energy(rho, u, mid(id));
    if (budget == HUGE_VAL) {
      ++knife;
      continue;
    }
    const double e = want == 0 ? std::fabs(got) : rel(got, want);
    (inside ? in : out).add(e);
    if (want > 0 && got > 0) {
      const double dl = std::fabs(std::log(got / want));
      worst_ratio = std::max(worst_ratio, dl / (budget + 1e-6));
      beyond += dl > budget + 1e-6;
    }
  }
  return {mat_name(id), num(in.n()), e1(in.median()), e1(in.q(0.999)), e1(in.max()),
          num(out.n()), e1(out.median()), e1(out.max()), num(skipped), num(knife), num(beyond),
          fmt("%.2f", worst_ratio)};
}

void section_tables(const std::string &dir) {
  Table t("5", "Table P(rho, u): eoskit vs a double transcription of SWIFT's bilinear-in-log "
               "method on SWIFT's float tables; 1e5 random points (log-uniform over the table "
               "and 0.5 e-folds beyond), relative difference",
          {"material", "in_cell_n", "in_median", "in_p99.9", "in_max", "extrap_n",
           "extrap_median", "extrap_max", "skipped_repaired", "knife_edge", "beyond_budget",
           "max_|dlnP|/budget"});
  for (int id : hm80_ids) {
    const auto tab = eoskit::tables::read_hm80_table(dir + "/" + table_file(id), 0);
    const swiftref::SwiftHm80 ref(tab);
    t.add(compare_table(id, ref, tab.log_rho_min, tab.log_rho_max, tab.log_u_min, tab.log_u_max));
  }
  for (int id : sesame_ids) {
    const auto tab = eoskit::tables::read_sesame_table(dir + "/" + table_file(id), 0);
    const swiftref::SwiftSesame ref(tab);
    double lu_lo = 1e300, lu_hi = -1e300;
    for (double v : tab.u)
      if (v > 0 && std::isfinite(v)) {
        lu_lo = std::min(lu_lo, std::log(v));
        lu_hi = std::max(lu_hi, std::log(v));
      }
    const double lr_lo = std::log(tab.rho[0] > 0 ? tab.rho[0] : tab.rho[1]);
    t.add(compare_table(id, ref, lr_lo, std::log(tab.rho.back()), lu_lo, lu_hi));
  }
  t.print();
}

/* ------------------------------------------------------- 6: speed ------ */

void section_speed() {
  Table t("6", "ns per call (scalar loop, one material, 4096 random in-table states in cache, "
               "best of 5), for information",
          {"material", "P(rho,u)", "c_s(rho,u)", "T(rho,u)", "SWIFT_c_s_float"});
  for (int id : all_ids()) {
    std::mt19937_64 rng(5000 + id);
    std::vector<float> r, u;
    for (int k = 0; k < 4096; ++k) {
      const State s = sample_state(id, rng);
      r.push_back(s.rho);
      u.push_back(s.u);
    }
    const auto m = mid(id);
    const int reps = 200;
    const double a = ns_per_call([&](float x, float y) { return gas_pressure_from_internal_energy(x, y, m); }, r, u, reps);
    const double b = ns_per_call([&](float x, float y) { return gas_soundspeed_from_internal_energy(x, y, m); }, r, u, reps);
    const double c = ns_per_call([&](float x, float y) { return gas_temperature_from_internal_energy(x, y, m); }, r, u, reps);
    std::string sw = "-";
    if (mat(id).family == eos_family_Til) {
      const Til_params &p = til(id);
      sw = fmt("%.1f", ns_per_call([&](float x, float y) { return swiftref::swift_til_cs<float>(p, x, y); }, r, u, reps));
    }
    t.add({mat_name(id), fmt("%.1f", a), fmt("%.1f", b), fmt("%.1f", c), sw});
  }
  t.print();
}

bool is_dir(const std::string &p) {
  struct stat s;
  return stat(p.c_str(), &s) == 0 && S_ISDIR(s.st_mode);
}

}  // namespace

int main(int argc, char **argv) {
  std::string dir, tsv_path = "benchmarks-accuracy.tsv";
  if (const char *e = std::getenv("EOSKIT_TABLE_MIRROR")) dir = e;
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--tables") && k + 1 < argc)
      dir = argv[++k];
    else if (!std::strcmp(argv[k], "--tsv") && k + 1 < argc)
      tsv_path = argv[++k];
    else {
      std::fprintf(stderr, "usage: %s [--tables DIR] [--tsv FILE]\n", argv[0]);
      return 2;
    }
  }
  if (dir.empty()) dir = "../shared/eos_tables"; /* the mirror beside the source tree */
  if (!is_dir(dir)) {
    std::fprintf(stderr, "eoskit_bench_accuracy: table directory '%s' not found (--tables DIR "
                         "or EOSKIT_TABLE_MIRROR)\n", dir.c_str());
    return 1;
  }
  tsv.open(tsv_path);
  if (!tsv) {
    std::fprintf(stderr, "eoskit_bench_accuracy: cannot write '%s'\n", tsv_path.c_str());
    return 1;
  }
  const auto t_all = Clock::now();
  std::printf("eoskit accuracy benchmark (planetary), SI internal units, tables from %s\n",
              dir.c_str());
  std::printf("threads: 2 in section 4, 1 elsewhere; TSV: %s\n", tsv_path.c_str());
  /* Load time of each material alone, then everything together. */
  for (int id : all_ids()) {
    const auto t0 = Clock::now();
    if (init_materials({id}, dir) != EOS_SUCCESS) {
      std::fprintf(stderr, "eos_init failed for %d: %s\n", id, eos_last_error_message());
      return 1;
    }
    load_ms[id] = 1e3 * seconds_since(t0);
    eos_clean();
  }
  if (init_materials(all_ids(), dir) != EOS_SUCCESS) {
    std::fprintf(stderr, "eos_init failed: %s\n", eos_last_error_message());
    return 1;
  }
  struct {
    const char *name;
    std::function<void()> run;
  } sections[] = {
      {"1", section_soundspeed},     {"2", section_cold_curve}, {"3", section_inverses},
      {"4", section_round_trips},    {"5", [&] { section_tables(dir); }},
      {"6", section_speed},
  };
  for (auto &s : sections) {
    const auto t0 = Clock::now();
    s.run();
    std::printf("(section %s: %.1f s)\n", s.name, seconds_since(t0));
  }
  std::printf("\ntotal: %.1f s\n", seconds_since(t_all));
  eos_clean();
  return 0;
}
