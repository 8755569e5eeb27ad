/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the stress engine (see stress.hpp and doc/stress.md). */
#include "stress/stress.hpp"

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <ostream>
#include <sstream>
#include <thread>

#include "eos/functions.hpp"
#include "eos/module.hpp"

namespace eoskit::stress {

namespace {

using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

constexpr int kSamplesKept = 3;
constexpr long kShortRandom = 1000;      /* random points per function, short mode */
constexpr long kLongPerFamily = 10000000; /* random points per family, long mode */
constexpr long kShortRoundTrips = 500;
constexpr long kLongRoundTrips = 100000;

/* What each family documents (its OutputPolicy) and its domain come from
 * the module's description of the material (module::describe). */
using Policy = OutputPolicy;
using Domain = MaterialDomain;

/* ---- the functions --------------------------------------------------- */

struct Fn {
  const Function *f = nullptr;
  int index = -1;
};

int find_function(const char *name) {
  int i = 0;
  for (const auto &f : functions) {
    if (std::strcmp(f.name, name) == 0) return i;
    ++i;
  }
  return -1;
}

constexpr int kNumFunctions = int(sizeof(functions) / sizeof(functions[0]));

void arg_names(Inputs in, const char *&a, const char *&b) {
  switch (in) {
    case Inputs::rho_u: a = "rho"; b = "u"; return;
    case Inputs::rho_entropy: a = "rho"; b = EOSKIT_ENTROPY; return;
    case Inputs::rho_P: a = "rho"; b = "P"; return;
    case Inputs::rho_T: a = "rho"; b = "T"; return;
    case Inputs::P_T: a = "P"; b = "T"; return;
    case Inputs::P_u: a = "P"; b = "u"; return;
  }
  a = "a"; b = "b";
}

std::string fmt_g(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

/* ---- random numbers (deterministic per stream) ----------------------- */

struct Rng {
  std::uint64_t s;
  explicit Rng(std::uint64_t seed) : s(seed) {}
  std::uint64_t next() { /* splitmix64 */
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double log_uniform(double lo, double hi) {
    return std::exp(uniform(std::log(lo), std::log(hi)));
  }
};

std::uint64_t stream_seed(std::uint64_t seed, int mat, int fn, long chunk) {
  Rng r(seed ^ (std::uint64_t(mat) << 40) ^ (std::uint64_t(fn + 1) << 24) ^
        std::uint64_t(chunk));
  r.next();
  return r.next();
}

/* The special values of the probe grid: decades every 6 (short mode) or
 * every one (long mode) between 1e-30 and 1e30. */
std::vector<float> special_values(bool long_mode) {
  const float sub1 = std::ldexp(1.f, -140), sub2 = std::numeric_limits<float>::denorm_min();
  std::vector<float> v = {NAN, -INFINITY, -FLT_MAX, -1e30f, -1e10f, -1e3f, -1.f, -1e-10f,
                          -1e-30f, -FLT_MIN, -sub1, -0.f, 0.f, sub2, sub1, FLT_MIN, INFINITY,
                          FLT_MAX};
  for (int e = -30; e <= 30; e += long_mode ? 1 : 6) v.push_back(std::pow(10.f, float(e)));
  return v;
}

/* ---- counting ---------------------------------------------------------- */

bool finite_sample(const Sample &s) {
  return std::isfinite(s.a) && std::isfinite(s.b) && std::isfinite(s.hint);
}

struct Counter {
  long evals = 0;
  long count[k_num_kinds] = {};
  long count_finite[k_num_kinds] = {};
  std::vector<Sample> samples[k_num_kinds];
  /* Keeps kSamplesKept samples, preferring finite inputs. */
  void keep(int kind, const Sample &s) {
    auto &v = samples[kind];
    if (v.size() < kSamplesKept) {
      v.push_back(s);
      return;
    }
    if (!finite_sample(s)) return;
    for (auto &x : v)
      if (!finite_sample(x)) {
        x = s;
        return;
      }
  }
  void add(int kind, float a, float b, float out, float hint = 1.f) {
    ++count[kind];
    const Sample s{a, b, out, hint};
    if (finite_sample(s)) ++count_finite[kind];
    keep(kind, s);
  }
  void merge(const Counter &o) {
    evals += o.evals;
    for (int k = 0; k < k_num_kinds; ++k) {
      count[k] += o.count[k];
      count_finite[k] += o.count_finite[k];
      for (const auto &s : o.samples[k]) keep(k, s);
    }
  }
};

struct Ctx {
  int id = 0;
  Policy policy{};
  Domain d;
  /* Function indices by role (-1 where the build has none). */
  int P_u = -1, c_u = -1, T_u = -1, s_u = -1, u_s = -1, P_s = -1, u_P = -1, P_T = -1,
      rho_PT = -1, rho_Pu = -1, c_P = -1;
};

/* Evaluates function fi and classifies the result. */
float eval(const Ctx &ctx, int fi, float a, float b, float hint, Counter &c) {
  const Function &f = functions[fi];
  const float out = f.call(a, b, hint, ctx.id);
  ++c.evals;
  const bool finite_in = std::isfinite(a) && std::isfinite(b) &&
                         (f.inputs != Inputs::P_u || std::isfinite(hint));
  const bool nan_in = std::isnan(a) || std::isnan(b) ||
                      (f.inputs == Inputs::P_u && std::isnan(hint));
  const float h = f.inputs == Inputs::P_u ? hint : 1.f;
  /* NaN in, NaN out: the policy of every family. */
  if (nan_in) {
    if (!std::isnan(out)) c.add(k_nan_lost, a, b, out, h);
    return out;
  }
  const bool covered = finite_in || ctx.policy.finite_for_every_non_nan_input;
  /* rho(P, u) returns rho_sph unchanged where it has no root (documented). */
  if (f.inputs == Inputs::P_u && (out == hint || (std::isnan(out) && std::isnan(hint))))
    return out;
  if (!std::isfinite(out)) {
    if (covered)
      c.add(std::isnan(out) ? k_nan : k_inf, a, b, out, h);
    else
      c.add(k_undocumented, a, b, out, h);
    return out;
  }
  int bad = -1;
  switch (f.output) {
    case Output::c: if (!(out > 0.f)) bad = k_c_nonpos; break;
    case Output::P: if (out < 0.f) bad = k_P_neg; break;
    case Output::T: if (out < 0.f) bad = k_T_neg; break;
    case Output::rho: if (!(out > 0.f)) bad = k_rho_nonpos; break;
    default: break;
  }
  if (bad >= 0) {
    c.add(covered ? bad : k_undocumented, a, b, out, h);
    return out;
  }
  const Domain &d = ctx.d;
  /* Documented clamps of the inverses. */
  if (f.output == Output::rho && d.has_rho_clamp && covered) {
    bool in = out >= d.crho_lo * (1 - 1e-6) && out <= d.crho_hi * (1 + 1e-6);
    /* Tables: rho(P, u) searches within a factor 10 of rho_ref. */
    if (f.inputs == Inputs::P_u && d.rho_Pu_factor10)
      in = out >= hint / 10 * (1 - 1e-6) && out <= hint * 10 * (1 + 1e-6);
    if (!in) c.add(k_clamp, a, b, out, h);
  }
  if (f.output == Output::u && f.inputs == Inputs::rho_P && d.has_u_clamp && covered) {
    const bool in = out == 0.f || (out >= d.cu_lo * (1 - 1e-5) && out <= d.cu_hi * (1 + 1e-5));
    if (!in) c.add(k_clamp, a, b, out);
  }
  /* Finite probes outside the table. */
  if (finite_in && d.has_rho_table &&
      (f.inputs == Inputs::rho_u || f.inputs == Inputs::rho_entropy ||
       f.inputs == Inputs::rho_P || f.inputs == Inputs::rho_T)) {
    bool oot = !(a >= d.trho_lo && a <= d.trho_hi);
    if (f.inputs == Inputs::rho_u && d.has_u_table) oot = oot || !(b >= d.tu_lo && b <= d.tu_hi);
    if (oot) ++c.count[k_out_of_table];
  }
  return out;
}

/* Runs body(begin, end, counter_index) over [0, n) on `threads` threads. */
void parallel_for(long n, unsigned threads, const std::function<void(long, long, unsigned)> &body) {
  if (threads <= 1 || n < 64) {
    body(0, n, 0);
    return;
  }
  std::vector<std::thread> pool;
  std::atomic<long> next{0};
  const long chunk = std::max<long>(16, n / (long(threads) * 16));
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (;;) {
        const long b = next.fetch_add(chunk);
        if (b >= n) break;
        body(b, std::min(n, b + chunk), t);
      }
    });
  for (auto &th : pool) th.join();
}

/* ---- the sweeps -------------------------------------------------------- */

/* A random argument anywhere in float space, the special values included. */
float wild(Rng &r, const std::vector<float> &special) {
  const double p = r.uniform();
  if (p < 0.05) return special[r.next() % special.size()];
  double mag = p < 0.15 ? std::pow(10., r.uniform(-45.5, 38.5)) : std::pow(10., r.uniform(-30, 30));
  if (r.uniform() < 0.1) mag = -mag;
  return float(mag);
}

/* Inputs of function fi from a random state of the physical domain. */
void physical(const Ctx &ctx, int fi, Rng &r, Counter &c, float &a, float &b, float &hint) {
  const Domain &d = ctx.d;
  /* One e-fold beyond the domain on each side, so the edges are crossed. */
  const float rho = float(r.log_uniform(d.rho_lo / M_E, d.rho_hi * M_E));
  const float u = float(r.log_uniform(d.u_lo / M_E, d.u_hi * M_E));
  hint = float(rho * std::exp(r.uniform(-0.5, 0.5)));
  const Function &f = functions[fi];
  auto fwd = [&](int g) { return g >= 0 ? eval(ctx, g, rho, u, rho, c) : 1.f; };
  switch (f.inputs) {
    case Inputs::rho_u: a = rho; b = u; return;
    case Inputs::rho_entropy: a = rho; b = fwd(ctx.s_u); return;
    case Inputs::rho_P: a = rho; b = fwd(ctx.P_u); return;
    case Inputs::rho_T: a = rho; b = fwd(ctx.T_u); return;
    case Inputs::P_T: a = fwd(ctx.P_u); b = fwd(ctx.T_u); return;
    case Inputs::P_u: a = fwd(ctx.P_u); b = u; return;
  }
}

void sweep(const Ctx &ctx, int fi, long n_random, std::uint64_t seed, unsigned threads,
           const std::vector<float> &grid_a, const std::vector<float> &grid_b,
           const std::vector<float> &special, Counter &total) {
  std::vector<Counter> per(std::max(1u, threads));
  /* The probe grid. */
  const long ng = long(grid_a.size() * grid_b.size());
  parallel_for(ng, threads, [&](long b0, long b1, unsigned t) {
    for (long k = b0; k < b1; ++k) {
      const float a = grid_a[k / grid_b.size()], b = grid_b[k % grid_b.size()];
      eval(ctx, fi, a, b, float(ctx.d.rho_ref), per[t]);
    }
  });
  /* Random points: even ones anywhere, odd ones physical. */
  const long chunk = 4096;
  const long nchunks = (n_random + chunk - 1) / chunk;
  parallel_for(nchunks, threads, [&](long c0, long c1, unsigned t) {
    for (long ch = c0; ch < c1; ++ch) {
      Rng r(stream_seed(seed, ctx.id, fi, ch));
      const long end = std::min(n_random, (ch + 1) * chunk);
      for (long k = ch * chunk; k < end; ++k) {
        float a = 0.f, b = 0.f, hint = float(ctx.d.rho_ref);
        if (k & 1) {
          Counter scratch; /* the forward evaluations are counted elsewhere */
          physical(ctx, fi, r, scratch, a, b, hint);
          if (r.uniform() < 0.5) b = float(b * std::exp(r.uniform(-0.1, 0.1)));
        } else {
          a = wild(r, special);
          b = wild(r, special);
          if (functions[fi].inputs == Inputs::P_u && r.uniform() < 0.2) hint = wild(r, special);
        }
        eval(ctx, fi, a, b, hint, per[t]);
      }
    }
  });
  for (const auto &p : per) total.merge(p);
}

/* Counts decreases of y along increasing x. */
/* Whether (rho, b) lies inside the table (b checked only for u inputs). */
bool inside(const Domain &d, float rho, float b, bool b_is_u) {
  if (!d.has_rho_table) return true;
  if (!(rho >= d.trho_lo && rho <= d.trho_hi)) return false;
  if (b_is_u && d.has_u_table && !(b >= d.tu_lo && b <= d.tu_hi)) return false;
  return true;
}

/* Counts decreases of y along increasing x.  Demanded monotonicity broken
 * outside the table is counted apart (the documented extrapolation). */
void check_line(const Domain &d, const std::vector<float> &y, const std::vector<float> &a_in,
                const std::vector<float> &b_in, double abs_tol, bool demanded, bool b_is_u,
                Counter &c) {
  for (size_t k = 1; k < y.size(); ++k) {
    const double y0 = y[k - 1], y1 = y[k];
    if (!std::isfinite(y0) || !std::isfinite(y1)) continue;
    const double tol = 8 * FLT_EPSILON * std::max(std::fabs(y0), std::fabs(y1)) + abs_tol;
    if (!(y1 < y0 - tol)) continue;
    int kind = k_mono_allowed;
    if (demanded)
      kind = inside(d, a_in[k], b_in[k], b_is_u) && inside(d, a_in[k - 1], b_in[k - 1], b_is_u)
                 ? k_mono
                 : k_mono_outside;
    c.add(kind, a_in[k], b_in[k], float(y1));
  }
}

std::vector<float> log_points(double lo, double hi, int n) {
  std::vector<float> v;
  for (int k = 0; k < n; ++k) v.push_back(float(lo * std::pow(hi / lo, k / double(n - 1))));
  return v;
}

void monotonicity(const Ctx &ctx, bool long_mode, unsigned threads, std::vector<Counter> &cnt) {
  const Domain &d = ctx.d;
  const int n_lines = long_mode ? 128 : 16, n_pts = long_mode ? 4000 : 400;
  std::vector<float> rhos = log_points(d.rho_lo / (M_E * M_E), d.rho_hi * M_E * M_E, n_lines);
  for (float r : {1e-20f, 1e20f, float(d.rho_ref)}) rhos.push_back(r);
  std::vector<float> us = log_points(1e-30, 1e30, n_pts);
  for (float u : log_points(d.u_lo / (M_E * M_E), d.u_hi * M_E * M_E, n_pts)) us.push_back(u);
  us.push_back(0.f);
  std::sort(us.begin(), us.end());
  us.erase(std::unique(us.begin(), us.end()), us.end());

  const unsigned nt = std::max(1u, threads);
  std::vector<std::vector<Counter>> per(nt, std::vector<Counter>(kNumFunctions));
  parallel_for(long(rhos.size()), threads, [&](long l0, long l1, unsigned t) {
    auto &c = per[t];
    for (long l = l0; l < l1; ++l) {
      const float rho = rhos[l];
      std::vector<float> ra(us.size(), rho), T, s, P;
      for (float u : us) {
        if (ctx.T_u >= 0) T.push_back(eval(ctx, ctx.T_u, rho, u, rho, c[ctx.T_u]));
        if (ctx.s_u >= 0) s.push_back(eval(ctx, ctx.s_u, rho, u, rho, c[ctx.s_u]));
        if (ctx.P_u >= 0) P.push_back(eval(ctx, ctx.P_u, rho, u, rho, c[ctx.P_u]));
      }
      if (ctx.T_u >= 0) check_line(d, T, ra, us, 0, true, true, c[ctx.T_u]);
      if (ctx.s_u >= 0) check_line(d, s, ra, us, 1e-6 * d.s_scale, true, true, c[ctx.s_u]);
      if (ctx.P_u >= 0) check_line(d, P, ra, us, 0, false, true, c[ctx.P_u]);
      /* u(rho, s) along s, over the s range of this line. */
      if (ctx.u_s >= 0 && !s.empty()) {
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        for (float v : s)
          if (std::isfinite(v)) lo = std::min(lo, double(v)), hi = std::max(hi, double(v));
        if (lo < hi) {
          std::vector<float> ss, uu;
          for (int k = 0; k < n_pts; ++k) ss.push_back(float(lo + (hi - lo) * k / (n_pts - 1)));
          for (float v : ss) uu.push_back(eval(ctx, ctx.u_s, rho, v, rho, c[ctx.u_s]));
          std::vector<float> rr(ss.size(), rho);
          check_line(d, uu, rr, ss, 0, true, false, c[ctx.u_s]);
        }
      }
      /* P(rho, T) along T: classified (negative thermal pressure is allowed). */
      if (ctx.P_T >= 0 && !T.empty()) {
        double lo = HUGE_VAL, hi = 0;
        for (float v : T)
          if (std::isfinite(v) && v > 0) lo = std::min(lo, double(v)), hi = std::max(hi, double(v));
        if (lo < hi) {
          std::vector<float> tt = log_points(lo, hi, n_pts), pp, rr(n_pts, rho);
          for (float v : tt) pp.push_back(eval(ctx, ctx.P_T, rho, v, rho, c[ctx.P_T]));
          check_line(d, pp, rr, tt, 0, false, false, c[ctx.P_T]);
        }
      }
    }
  });
  /* P(rho, s) along rho at fixed s: dP/drho|_s = c^2 >= 0 is thermodynamic
   * stability, but mixed-phase and tension regions of real tables break it:
   * classified. */
  if (ctx.P_s >= 0 && ctx.s_u >= 0) {
    std::vector<float> line = log_points(d.rho_lo, d.rho_hi, n_pts);
    std::vector<float> svals;
    Counter scratch;
    for (float u : log_points(d.u_lo, d.u_hi, long_mode ? 64 : 8))
      svals.push_back(eval(ctx, ctx.s_u, float(d.rho_ref), u, float(d.rho_ref), scratch));
    parallel_for(long(svals.size()), threads, [&](long k0, long k1, unsigned t) {
      for (long k = k0; k < k1; ++k) {
        std::vector<float> pp, ss(line.size(), svals[k]);
        for (float r : line) pp.push_back(eval(ctx, ctx.P_s, r, svals[k], r, per[t][ctx.P_s]));
        check_line(d, pp, line, ss, 0, false, false, per[t][ctx.P_s]);
      }
    });
  }
  for (auto &p : per)
    for (int f = 0; f < kNumFunctions; ++f) cnt[f].merge(p[f]);
}

/* ---- continuity -------------------------------------------------------- */

/* Relative jump of f across x0 along argument `which` (0: a, 1: b), with the
 * smooth change predicted from one-sided differences removed. */
double jump_at(const Ctx &ctx, int fi, int which, double x0, float other, Counter &c) {
  const double h = 1e-5;
  double f[4];
  const double xs[4] = {x0 * (1 - 2 * h), x0 * (1 - h), x0 * (1 + h), x0 * (1 + 2 * h)};
  for (int k = 0; k < 4; ++k) {
    const float x = float(xs[k]);
    f[k] = which == 0 ? eval(ctx, fi, x, other, x, c) : eval(ctx, fi, other, x, other, c);
  }
  for (double v : f)
    if (!std::isfinite(v)) return HUGE_VAL;
  const double delta = f[2] - f[1];
  const double predicted = (f[1] - f[0]) + (f[3] - f[2]);
  const double scale = std::max({std::fabs(f[1]), std::fabs(f[2]), 1e-30});
  return std::fabs(delta - predicted) / scale;
}

struct JumpSpec {
  std::string where;
  int which;              /* 0: crossing in rho, 1: crossing in u (or T) */
  std::vector<std::pair<double, float>> points; /* (x0, other) */
  std::vector<int> fns;
};

void add_jumps(const Ctx &ctx, const std::vector<JumpSpec> &specs, MaterialReport &rep,
               std::vector<Counter> &cnt) {
  for (const auto &sp : specs)
    for (int fi : sp.fns) {
      if (fi < 0) continue;
      Jump j;
      j.where = sp.where;
      j.function = functions[fi].label;
      for (const auto &p : sp.points) {
        if (!(p.first > 0) || !std::isfinite(p.first)) continue;
        const double v = jump_at(ctx, fi, sp.which, p.first, p.second, cnt[fi]);
        ++j.probes;
        if (v > j.max_rel || j.at.empty()) {
          j.max_rel = std::max(j.max_rel, v);
          const char *an, *bn;
          arg_names(functions[fi].inputs, an, bn);
          j.at = sp.which == 0 ? std::string(an) + "=" + fmt_g(p.first) + " " + bn + "=" +
                                     fmt_g(p.second)
                               : std::string(an) + "=" + fmt_g(p.second) + " " + bn + "=" +
                                     fmt_g(p.first);
        }
      }
      if (j.probes) rep.jumps.push_back(j);
    }
}

/* Probes every seam of the material's description: the functions of
 * (rho, u) across each, or P(rho, T) across a seam in temperature. */
void continuity(const Ctx &ctx, const std::vector<Seam> &seams, MaterialReport &rep,
                std::vector<Counter> &cnt) {
  const std::vector<int> ru = {ctx.P_u, ctx.c_u, ctx.T_u, ctx.s_u};
  std::vector<JumpSpec> specs;
  for (const Seam &seam : seams)
    specs.push_back({seam.where, seam.crossing, seam.points,
                     seam.in_temperature ? std::vector<int>{ctx.P_T} : ru});
  add_jumps(ctx, specs, rep, cnt);
}

/* ---- round trips ------------------------------------------------------- */

struct TripAcc {
  long n = 0;
  double worst = 0, worst_res = 0;
  std::string at, at_res;
  void add(double err, double res, const std::string &where) {
    ++n;
    if (!(err <= worst)) worst = err, at = where;
    if (!(res <= worst_res)) worst_res = res, at_res = where;
  }
  void merge(const TripAcc &o) {
    n += o.n;
    if (!(o.worst <= worst)) worst = o.worst, at = o.at;
    if (!(o.worst_res <= worst_res)) worst_res = o.worst_res, at_res = o.at_res;
  }
};

double rel(double x, double ref, double floor_scale = 1e-30) {
  return std::fabs(x - ref) / std::max(std::fabs(ref), floor_scale);
}

void round_trips(const Ctx &ctx, long n, std::uint64_t seed, unsigned threads,
                 MaterialReport &rep, std::vector<Counter> &cnt) {
  enum { t_uP, t_us, t_PT, t_rhoPT, t_rhoPu, t_cP, t_num };
  const char *names[t_num] = {"u -> P(rho,u) -> u(rho,P)",
                              "u -> " EOSKIT_ENTROPY "(rho,u) -> u(rho," EOSKIT_ENTROPY ")",
                              "P(rho,T(rho,u)) vs P(rho,u)",
                              "rho -> P(rho,T) -> rho(P,T)",
                              "rho -> P(rho,u) -> rho(P,u; rho_ref = rho)",
                              "c(rho,P(rho,u)) vs c(rho,u)"};
  const unsigned nt = std::max(1u, threads);
  std::vector<std::vector<TripAcc>> acc(nt, std::vector<TripAcc>(t_num));
  std::vector<std::vector<Counter>> per(nt, std::vector<Counter>(kNumFunctions));
  const Domain &d = ctx.d;
  const long chunk = 256;
  parallel_for((n + chunk - 1) / chunk, threads, [&](long c0, long c1, unsigned t) {
    auto &c = per[t];
    auto &a = acc[t];
    for (long ch = c0; ch < c1; ++ch) {
      Rng r(stream_seed(seed, ctx.id, 1000, ch));
      for (long k = ch * chunk; k < std::min(n, (ch + 1) * chunk); ++k) {
        const float rho = float(r.log_uniform(d.rho_lo, d.rho_hi));
        const float u = float(r.log_uniform(d.u_lo, d.u_hi));
        const std::string where = "rho=" + fmt_g(rho) + " u=" + fmt_g(u);
        const float P = ctx.P_u >= 0 ? eval(ctx, ctx.P_u, rho, u, rho, c[ctx.P_u]) : NAN;
        if (ctx.u_P >= 0 && P > 0) {
          const float u2 = eval(ctx, ctx.u_P, rho, P, rho, c[ctx.u_P]);
          const float P2 = eval(ctx, ctx.P_u, rho, u2, rho, c[ctx.P_u]);
          a[t_uP].add(rel(u2, u), rel(P2, P), where);
        }
        if (ctx.s_u >= 0 && ctx.u_s >= 0) {
          const float s = eval(ctx, ctx.s_u, rho, u, rho, c[ctx.s_u]);
          const float u2 = eval(ctx, ctx.u_s, rho, s, rho, c[ctx.u_s]);
          const float s2 = eval(ctx, ctx.s_u, rho, u2, rho, c[ctx.s_u]);
          a[t_us].add(rel(u2, u), std::fabs(s2 - s) / (std::fabs(s) + d.s_scale), where);
        }
        if (ctx.T_u >= 0 && ctx.P_T >= 0 && P > 0) {
          const float T = eval(ctx, ctx.T_u, rho, u, rho, c[ctx.T_u]);
          if (T > 0) {
            const float P2 = eval(ctx, ctx.P_T, rho, T, rho, c[ctx.P_T]);
            a[t_PT].add(rel(P2, P), rel(P2, P), where);
            if (ctx.rho_PT >= 0 && P2 > 0) {
              const float rho2 = eval(ctx, ctx.rho_PT, P2, T, rho, c[ctx.rho_PT]);
              const float P3 = eval(ctx, ctx.P_T, rho2, T, rho2, c[ctx.P_T]);
              a[t_rhoPT].add(rel(rho2, rho), rel(P3, P2), where + " T=" + fmt_g(T));
            }
          }
        }
        if (ctx.rho_Pu >= 0 && P > 0) {
          const float rho2 = eval(ctx, ctx.rho_Pu, P, u, rho, c[ctx.rho_Pu]);
          const float P2 = eval(ctx, ctx.P_u, rho2, u, rho2, c[ctx.P_u]);
          a[t_rhoPu].add(rel(rho2, rho), rel(P2, P), where);
        }
        if (ctx.c_P >= 0 && ctx.c_u >= 0 && P > 0) {
          const float c1v = eval(ctx, ctx.c_u, rho, u, rho, c[ctx.c_u]);
          const float c2v = eval(ctx, ctx.c_P, rho, P, rho, c[ctx.c_P]);
          a[t_cP].add(rel(c2v, c1v), rel(c2v, c1v), where);
        }
      }
    }
  });
  for (int k = 0; k < t_num; ++k) {
    TripAcc total;
    for (auto &a : acc) total.merge(a[k]);
    if (!total.n) continue;
    rep.round_trips.push_back(
        {names[k], total.n, total.worst, total.at, total.worst_res, total.at_res});
  }
  for (auto &p : per)
    for (int f = 0; f < kNumFunctions; ++f) cnt[f].merge(p[f]);
}

/* ---- one material ------------------------------------------------------ */

bool init_material(const Options &opt, int id, std::string &why) {
  eos_init_options o{};
  o.parameter_file = opt.params.empty() ? nullptr : opt.params.c_str();
  o.table_directory = opt.tables.empty() ? nullptr : opt.tables.c_str();
  o.material_ids = &id;
  o.num_material_ids = 1;
  eos_set_error_handler(nullptr);
  const int rc = eos_init_with_options(&o);
  eos_set_default_error_handler();
  if (rc != EOS_SUCCESS) why = eos_last_error_message();
  return rc == EOS_SUCCESS;
}

void stress_material(const Options &opt, const MaterialInfo &m, long n_random, unsigned threads,
                     MaterialReport &rep) {
  const auto t0 = clock_type::now();
  Ctx ctx;
  ctx.id = m.id;
  const MaterialDescription desc = module::describe(m.id);
  ctx.policy = desc.policy;
  ctx.d = desc.domain;
  ctx.P_u = find_function("gas_pressure_from_internal_energy");
  ctx.c_u = find_function("gas_soundspeed_from_internal_energy");
  ctx.T_u = find_function("gas_temperature_from_internal_energy");
  ctx.s_u = find_function("gas_entropy_from_internal_energy");
  ctx.u_s = find_function("gas_internal_energy_from_entropy");
  ctx.P_s = find_function("gas_pressure_from_entropy");
  ctx.u_P = find_function("gas_internal_energy_from_pressure");
  ctx.P_T = find_function("gas_pressure_from_density_and_temperature");
  ctx.rho_PT = find_function("gas_density_from_pressure_and_temperature");
  ctx.rho_Pu = find_function("gas_density_from_pressure_and_internal_energy");
  ctx.c_P = find_function("gas_soundspeed_from_pressure");

  const std::vector<float> special = special_values(opt.long_mode);
  /* The grid: the special values plus the material's own scales. */
  std::vector<float> grid = special;
  const Domain &d = ctx.d;
  for (double v : {d.rho_ref, d.u_ref, d.rho_lo, d.rho_hi, d.u_lo, d.u_hi}) grid.push_back(float(v));
  /* Typical P, T and s at the reference state, so the second argument of
   * every function also sees physical values. */
  {
    Counter scratch;
    const float r = float(d.rho_ref), u = float(d.u_ref);
    for (int g : {ctx.P_u, ctx.T_u, ctx.s_u})
      if (g >= 0) grid.push_back(eval(ctx, g, r, u, r, scratch));
  }

  std::vector<Counter> cnt(kNumFunctions);
  std::vector<double> secs(kNumFunctions, 0);
  for (int fi = 0; fi < kNumFunctions; ++fi) {
    const auto tf = clock_type::now();
    sweep(ctx, fi, n_random, opt.seed, threads, grid, grid, special, cnt[fi]);
    secs[fi] = seconds_since(tf);
  }
  rep.sec_sweep = seconds_since(t0);
  auto t1 = clock_type::now();
  monotonicity(ctx, opt.long_mode, threads, cnt);
  rep.sec_mono = seconds_since(t1);
  t1 = clock_type::now();
  continuity(ctx, desc.seams, rep, cnt);
  rep.sec_jumps = seconds_since(t1);
  t1 = clock_type::now();
  round_trips(ctx, opt.long_mode ? kLongRoundTrips : kShortRoundTrips, opt.seed, threads, rep, cnt);
  rep.sec_trips = seconds_since(t1);

  for (int fi = 0; fi < kNumFunctions; ++fi) {
    FunctionStats fs;
    fs.label = functions[fi].label;
    fs.evals = cnt[fi].evals;
    for (int k = 0; k < k_num_kinds; ++k) {
      fs.count[k] = cnt[fi].count[k];
      fs.count_finite[k] = cnt[fi].count_finite[k];
      fs.samples[k] = cnt[fi].samples[k];
    }
    fs.seconds = secs[fi];
    rep.functions.push_back(fs);
  }
  rep.seconds = seconds_since(t0);
}

}  // namespace

const char *kind_name(int kind) {
  static const char *names[k_num_kinds] = {"NaN",   "inf",    "c<=0",  "P<0", "T<0",
                                           "rho<=0", "clamp", "mono", "NaN-in", "undoc",
                                           "oot",   "mono-ok", "mono-oot"};
  return kind >= 0 && kind < k_num_kinds ? names[kind] : "?";
}

long MaterialReport::violations() const {
  long v = 0;
  for (const auto &f : functions)
    for (int k = 0; k < k_num_violation_kinds; ++k) v += f.count[k];
  return v;
}

long Report::violations() const {
  long v = 0;
  for (const auto &m : materials) v += m.violations();
  return v;
}

Report run(const Options &opt, std::string &error) {
  const auto t0 = clock_type::now();
  Report rep;
  rep.long_mode = opt.long_mode;
  rep.seed = opt.seed;
  rep.threads = opt.threads ? opt.threads : std::max(1u, std::thread::hardware_concurrency());

  /* The build's materials (the registry; not loaded yet). */
  std::vector<MaterialInfo> all;
  {
    std::string why;
    eos_init_options o{};
    static const int none = -1;
    o.parameter_file = opt.params.empty() ? nullptr : opt.params.c_str();
    o.table_directory = opt.tables.empty() ? nullptr : opt.tables.c_str();
    o.material_ids = &none;
    o.num_material_ids = 0;
    eos_set_error_handler(nullptr);
    const int rc = eos_init_with_options(&o);
    eos_set_default_error_handler();
    if (rc != EOS_SUCCESS) {
      error = eos_last_error_message();
      return rep;
    }
    all = module::materials();
    eos_clean();
  }
  std::vector<MaterialInfo> chosen;
  for (int id : opt.materials) {
    auto it = std::find_if(all.begin(), all.end(), [&](const MaterialInfo &m) { return m.id == id; });
    if (it == all.end()) {
      error += "material " + std::to_string(id) + " is not a material of this build; ";
      continue;
    }
    chosen.push_back(*it);
  }
  if (opt.materials.empty()) chosen = all;

  /* Load what can be loaded first, to split the long-mode budget per family. */
  std::map<std::string, int> per_family;
  std::vector<MaterialReport> reports;
  std::vector<bool> ok;
  for (const auto &m : chosen) {
    MaterialReport r;
    r.id = m.id;
    r.name = m.name;
    r.family = m.family;
    std::string why;
    r.loaded = init_material(opt, m.id, why);
    if (r.loaded) {
      ++per_family[m.family];
      eos_clean();
    } else {
      r.why_not = why;
      if (!opt.materials.empty())
        error += "material " + std::to_string(m.id) + " not loaded: " + why + "; ";
    }
    reports.push_back(r);
  }
  for (auto &r : reports) {
    if (!r.loaded) continue;
    long n_random = kShortRandom;
    if (opt.long_mode)
      n_random = std::max(kShortRandom, (kLongPerFamily + per_family[r.family] * kNumFunctions - 1) /
                                            (per_family[r.family] * kNumFunctions));
    std::string why;
    if (!init_material(opt, r.id, why)) {
      r.loaded = false;
      r.why_not = why;
      continue;
    }
    MaterialInfo loaded;
    for (const auto &l : module::materials())
      if (l.id == r.id) loaded = l;
    stress_material(opt, loaded, n_random, rep.threads, r);
    eos_clean();
  }
  rep.materials = std::move(reports);
  rep.seconds = seconds_since(t0);
  return rep;
}

/* ---- printing ---------------------------------------------------------- */

void print(const Report &r, std::ostream &out) {
  char buf[512];
  out << "eoskit stress (" << (r.long_mode ? "long" : "short") << " mode, seed " << r.seed
      << ", " << r.threads << " threads, " << kNumFunctions << " functions per material)\n\n";

  /* Per family x function. */
  std::vector<std::string> families;
  for (const auto &m : r.materials)
    if (m.loaded && std::find(families.begin(), families.end(), m.family) == families.end())
      families.push_back(m.family);
  for (const auto &fam : families) {
    std::string ids;
    for (const auto &m : r.materials)
      if (m.loaded && m.family == fam) ids += (ids.empty() ? "" : " ") + std::to_string(m.id);
    out << "Family " << fam << " (materials " << ids << ")\n";
    std::snprintf(buf, sizeof buf, "  %-12s %11s", "function", "evals");
    out << buf;
    for (int k = 0; k < k_num_kinds; ++k) {
      std::snprintf(buf, sizeof buf, " %8s", kind_name(k));
      out << buf;
    }
    out << "\n";
    for (int fi = 0; fi < kNumFunctions; ++fi) {
      FunctionStats sum;
      for (const auto &m : r.materials) {
        if (!m.loaded || m.family != fam) continue;
        sum.evals += m.functions[fi].evals;
        for (int k = 0; k < k_num_kinds; ++k) sum.count[k] += m.functions[fi].count[k];
      }
      std::snprintf(buf, sizeof buf, "  %-12s %11ld", functions[fi].label, sum.evals);
      out << buf;
      for (int k = 0; k < k_num_kinds; ++k) {
        std::snprintf(buf, sizeof buf, " %8ld", sum.count[k]);
        out << buf;
      }
      out << "\n";
    }
    out << "\n";
  }
  out << "Columns: violations NaN, inf (non-finite output where the family documents a finite "
         "one), c<=0, P<0, T<0, rho<=0, clamp (inverse outside its documented range), mono "
         "(decrease where physics demands monotonicity: T and s in u, u in s), NaN-in (a NaN "
         "input gave a number: every function must give NaN); not violations: "
         "undoc (non-finite output from a non-finite input, behaviour undocumented), oot "
         "(finite probes outside the table), mono-ok (decreases physics allows: P in u, P in T, "
         "P in rho at fixed s), mono-oot (demanded monotonicity broken only outside the table, where the documented extrapolation applies).\n\n";

  out << "Materials\n";
  std::snprintf(buf, sizeof buf, "  %-4s %-30s %-10s %12s %10s %8s %28s\n", "ID", "material",
                "family", "evals", "violations", "seconds", "(sweep mono jumps trips)");
  out << buf;
  for (const auto &m : r.materials) {
    if (!m.loaded) {
      std::snprintf(buf, sizeof buf, "  %-4d %-30.30s %-10.10s not loaded: ", m.id, m.name.c_str(),
                    m.family.c_str());
      out << buf << m.why_not << "\n";
      continue;
    }
    long ev = 0;
    for (const auto &f : m.functions) ev += f.evals;
    std::snprintf(buf, sizeof buf, "  %-4d %-30.30s %-10.10s %12ld %10ld %8.2f %7.2f %6.2f %6.2f %6.2f\n",
                  m.id, m.name.c_str(), m.family.c_str(), ev, m.violations(), m.seconds,
                  m.sec_sweep, m.sec_mono, m.sec_jumps, m.sec_trips);
    out << buf;
  }
  out << "\n";

  bool any_jump = false;
  for (const auto &m : r.materials) any_jump = any_jump || !m.jumps.empty();
  if (any_jump) {
    out << "Continuity: largest relative jump across each boundary (one-sided trends removed; "
           "float rounding is ~1e-7)\n";
    std::snprintf(buf, sizeof buf, "  %-4s %-38s %-10s %7s %10s  %s\n", "ID", "boundary",
                  "function", "probes", "max jump", "at");
    out << buf;
    for (const auto &m : r.materials)
      for (const auto &j : m.jumps) {
        std::snprintf(buf, sizeof buf, "  %-4d %-38.38s %-10s %7ld %10.2e  %s\n", m.id,
                      j.where.c_str(), j.function.c_str(), j.probes, j.max_rel, j.at.c_str());
        out << buf;
      }
    out << "\n";
  }

  out << "Round trips: worst relative error, and worst relative residual (another valid root "
         "counts as right when it reproduces the input)\n";
  std::snprintf(buf, sizeof buf, "  %-4s %-46s %8s %10s %10s  %s\n", "ID", "round trip", "n",
                "worst err", "worst res", "worst err at");
  out << buf;
  for (const auto &m : r.materials)
    for (const auto &t : m.round_trips) {
      std::snprintf(buf, sizeof buf, "  %-4d %-46.46s %8ld %10.2e %10.2e  %s\n", m.id,
                    t.name.c_str(), t.n, t.worst, t.worst_residual, t.at.c_str());
      out << buf;
    }
  out << "\n";

  const long v = r.violations();
  if (v) {
    out << "Violations\n";
    for (const auto &m : r.materials)
      for (size_t fi = 0; fi < m.functions.size(); ++fi) {
        const auto &f = m.functions[fi];
        const char *an, *bn;
        arg_names(functions[fi].inputs, an, bn);
        for (int k = 0; k < k_num_violation_kinds; ++k) {
          if (!f.count[k]) continue;
          out << "  VIOLATION " << m.id << " " << m.name << " " << f.label << ": "
              << kind_name(k) << " x " << f.count[k] << " (" << f.count_finite[k]
              << " with finite inputs); e.g.";
          for (const auto &s : f.samples[k]) {
            out << " (" << an << "=" << fmt_g(s.a) << ", " << bn << "=" << fmt_g(s.b);
            if (functions[fi].inputs == Inputs::P_u) out << ", rho_ref=" << fmt_g(s.hint);
            out << ") -> " << fmt_g(s.out) << ";";
          }
          out << "\n";
        }
      }
    out << "\n";
  }
  out << "Notes (not violations)\n";
  bool any_note = false;
  for (const auto &m : r.materials)
    for (size_t fi = 0; fi < m.functions.size(); ++fi) {
      const auto &f = m.functions[fi];
      if (f.count[k_mono_outside]) {
        any_note = true;
        const char *an0, *bn0;
        arg_names(functions[fi].inputs, an0, bn0);
        out << "  outside the table: " << m.id << " " << m.name << " " << f.label
            << " decreases " << f.count[k_mono_outside]
            << " times where physics demands monotonicity; e.g.";
        for (const auto &s : f.samples[k_mono_outside])
          out << " (" << an0 << "=" << fmt_g(s.a) << ", " << bn0 << "=" << fmt_g(s.b) << ") -> "
              << fmt_g(s.out) << ";";
        out << "\n";
      }
      if (!f.count[k_undocumented]) continue;
      any_note = true;
      const char *an, *bn;
      arg_names(functions[fi].inputs, an, bn);
      out << "  undocumented: " << m.id << " " << m.name << " " << f.label << " gives "
          << f.count[k_undocumented] << " non-finite or out-of-policy outputs from non-finite inputs; e.g.";
      for (const auto &s : f.samples[k_undocumented])
        out << " (" << an << "=" << fmt_g(s.a) << ", " << bn << "=" << fmt_g(s.b) << ") -> "
            << fmt_g(s.out) << ";";
      out << "\n";
    }
  if (!any_note) out << "  none\n";
  std::snprintf(buf, sizeof buf, "\n%ld violations in %.1f s\n", v, r.seconds);
  out << buf;
}

}  // namespace eoskit::stress
