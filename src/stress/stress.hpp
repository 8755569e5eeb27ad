/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the stress engine -- sweeps and fuzzes every function of every
 * material of the configured equation of state and counts what breaks.
 *
 * For each material it evaluates every entry of eoskit::functions on
 *  - a probe grid: every pair of special values (NaN, +-inf, +-FLT_MAX,
 *    +-1e30 ... +-1e-30, +-FLT_MIN, +-subnormals, +-0) and the material's own
 *    table edges and reference state;
 *  - random points: log-uniform over [1e-30, 1e30] with random signs and
 *    special values mixed in, and states in the material's physical domain
 *    (P, T and s inputs derived from random (rho, u) states);
 * and counts, per function, against the policy of doc/stress.md:
 *  - non-finite outputs (NaN, inf) where the family documents finite ones;
 *  - c_s <= 0, P < 0 (no family documents tension in its output), T < 0,
 *    rho <= 0;
 *  - inverse results outside the documented clamp ranges;
 *  - decreases where physics demands monotonicity (T and s in u at fixed
 *    rho, u in s at fixed rho), and, classified and not a violation, the
 *    decreases physics allows (P in u, P in T, P in rho along an isentrope);
 *  - jumps across every branch boundary (Tillotson) and table edge and node;
 *  - the worst round-trip errors.
 * The EoS must be initialised by the engine itself: it loads one material
 * at a time with eos_init_with_options() and cleans up after each. */
#ifndef EOSKIT_STRESS_STRESS_HPP
#define EOSKIT_STRESS_STRESS_HPP

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace eoskit::stress {

struct Options {
  bool long_mode = false;     /* >= 1e7 random points per family */
  std::string params;         /* parameter file ("" for defaults) */
  std::string tables;         /* table folder ("" for none) */
  std::vector<int> materials; /* empty: every material of the build */
  std::uint64_t seed = 1;
  unsigned threads = 0;       /* 0: hardware concurrency */
};

/* One kind of count in the per-function table. */
enum Kind {
  k_nan,         /* NaN output where the family documents a finite one */
  k_inf,         /* +-inf output where the family documents a finite one */
  k_c_nonpos,    /* sound speed <= 0 (or NaN) */
  k_P_neg,       /* negative pressure (no documented tension region) */
  k_T_neg,       /* negative temperature */
  k_rho_nonpos,  /* density output <= 0 */
  k_clamp,       /* inverse outside its documented clamp range */
  k_mono,        /* decrease where physics demands monotonicity */
  k_nan_lost,    /* a NaN input gave a number (every function must give NaN) */
  k_num_violation_kinds,
  /* Not violations: */
  k_undocumented = k_num_violation_kinds, /* non-finite output from a non-finite
                                             input, behaviour not documented */
  k_out_of_table,                         /* finite probes outside the table */
  k_mono_allowed,                         /* decreases physics allows */
  k_mono_outside,                         /* demanded monotonicity broken only
                                             outside the table (documented
                                             extrapolation) */
  k_num_kinds
};

const char *kind_name(int kind);

struct Sample {
  float a, b, out;
  float hint; /* rho_ref = rho_sph of rho(P, u) */
};

struct FunctionStats {
  std::string label;
  long evals = 0;
  long count[k_num_kinds] = {};
  long count_finite[k_num_kinds] = {}; /* of which with finite inputs */
  /* The first few offending inputs of each kind (finite inputs first). */
  std::vector<Sample> samples[k_num_kinds];
  double seconds = 0;
};

struct Jump {
  std::string where;    /* the boundary, e.g. "u = u_iv" */
  std::string function; /* label */
  double max_rel = 0;   /* largest relative jump found */
  std::string at;       /* where the largest one is */
  long probes = 0;
};

struct RoundTrip {
  std::string name;   /* e.g. "u -> P(rho,u) -> u(rho,P)" */
  long n = 0;
  double worst = 0;   /* worst relative error of the round-tripped quantity */
  std::string at;
  double worst_residual = 0; /* worst relative residual (another valid root) */
  std::string at_residual;
};

struct MaterialReport {
  int id = 0;
  std::string name, family;
  bool loaded = false;
  std::string why_not; /* when not loaded */
  std::vector<FunctionStats> functions;
  std::vector<Jump> jumps;
  std::vector<RoundTrip> round_trips;
  double seconds = 0;
  double sec_sweep = 0, sec_mono = 0, sec_jumps = 0, sec_trips = 0;
  long violations() const;
};

struct Report {
  bool long_mode = false;
  std::uint64_t seed = 0;
  unsigned threads = 1;
  std::vector<MaterialReport> materials;
  double seconds = 0;
  long violations() const;
};

/* Runs the stress suite.  Materials that cannot be loaded (a missing table,
 * a custom material without its file) are reported as not loaded; when
 * `opt.materials` names them explicitly, `error` is set as well. */
Report run(const Options &opt, std::string &error);

/* The tables of doc/stress.md: per family x function counts, per material
 * summary, jumps, round trips and every violation (with samples). */
void print(const Report &r, std::ostream &out);

}  // namespace eoskit::stress

#endif /* EOSKIT_STRESS_STRESS_HPP */
