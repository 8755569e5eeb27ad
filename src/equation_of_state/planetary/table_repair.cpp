/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the repair helpers of the table builders (one documented policy
 * per defect, doc/table_families.md) and their verbose report. */
#include <cmath>
#include <cstdio>
#include <string>

#include "table_build.hpp"

namespace eoskit::planetary::tab {

bool isolated_jump(double prev, double here, double next) {
  if (!(prev > 0) || !(next > 0) || !(here > 0)) return false;
  const double k = tables::kIsolatedJumpFactor;
  return (here > prev * k && here > next * k) || (here * k < prev && here * k < next);
}

/* Replaces the entries flagged bad in one row of n values by interpolation
 * between the nearest good neighbours (in log when both are positive and
 * use_log), at abscissae x; one-sided: copies the nearest good value.
 * Returns the number replaced (a row with no good entry is left alone). */
long fill_row(double *v, const char *bad, const double *x, int n, bool use_log) {
  long fixed = 0;
  for (int j = 0; j < n; ++j) {
    if (!bad[j]) continue;
    int lo = j - 1, hi = j + 1;
    while (lo >= 0 && bad[lo]) --lo;
    while (hi < n && bad[hi]) ++hi;
    if (lo < 0 && hi >= n) continue;
    double val;
    if (lo < 0) {
      val = v[hi];
    } else if (hi >= n) {
      val = v[lo];
    } else {
      const double t = (x[hi] != x[lo]) ? (x[j] - x[lo]) / (x[hi] - x[lo]) : 0.5;
      if (use_log && v[lo] > 0 && v[hi] > 0)
        val = std::exp(std::log(v[lo]) + t * (std::log(v[hi]) - std::log(v[lo])));
      else
        val = v[lo] + t * (v[hi] - v[lo]);
    }
    v[j] = val;
    ++fixed;
  }
  return fixed;
}

void report(const BuildContext &ctx, const std::string &path, const tables::TableDefects &d,
            const RepairLog &log, double t_read, double t_total) {
  if (!ctx.verbose) return;
  std::fprintf(stderr, "eoskit: material %d (%s): table %s read in %.1f ms, built in %.1f ms\n",
               ctx.entry.id, ctx.entry.name, path.c_str(), 1e3 * t_read, 1e3 * t_total);
  std::fprintf(stderr, "eoskit:   defects found: %s\n", d.summary().c_str());
  std::fprintf(stderr, "eoskit:   repairs applied: %s\n", log.str().c_str());
}

}  // namespace eoskit::planetary::tab
