/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the O(1) density index map and the log c table of a prepared
 * SESAME-style table (sesame_find_map, sesame_c_cell in sesame.h). */
#include <cmath>

#include "table_build.hpp"

namespace eoskit::planetary::tab {

namespace {

/* Cells of the density map per table knot: the lookup is one step in a
 * cell with at most one knot, a binary search over the cell's knots
 * otherwise.  More cells mean fewer crowded cells but larger maps, which
 * random lookups then miss in the cache; 4 was the fastest measured.  (The
 * rows use sesame_find_branchless: their knots crowd too much for maps.) */
constexpr int kIndexCellsPerKnot = 4;

/* The map of a non-decreasing array a[n] (n >= 2) for sesame_find_map:
 * n_map uniform cells spanning [a[1], a[n-2]] (the end knots are often far
 * outliers, e.g. SWIFT's u_tiny floor); map[k] (k <= n_map) is the
 * bracketing index at the lower edge of cell k, clamped to [0, n-2]. */
void build_index_map(const float *a, int n, int n_map, float &x0, float &inv,
                     unsigned short *map) {
  const float lo = n > 3 ? a[1] : a[0], hi = n > 3 ? a[n - 2] : a[n - 1];
  x0 = lo;
  inv = (hi > lo) ? (float)((double)n_map / ((double)hi - (double)lo)) : 0.f;
  if (!std::isfinite(inv)) inv = 0.f;
  int i = 0;
  for (int k = 0; k <= n_map; ++k) {
    const double edge = inv > 0 ? (double)lo + (double)k / (double)inv : (double)lo;
    while (i + 1 < n - 1 && (double)a[i + 1] <= edge) ++i;
    map[k] = (unsigned short)i;
  }
}

}  // namespace

/* Fills the density map and log c of a prepared SESAME table. */
void build_sesame_index(SesameStorage &st, SESAME_params &out) {
  const int nr = out.num_rho, nT = out.num_T;
  st.log_c.resize((size_t)nr * nT);
  for (size_t k = 0; k < st.log_c.size(); ++k)
    st.log_c[k] = st.c[k] > 0 ? logf(st.c[k]) : -HUGE_VALF;
  out.log_c = st.log_c.data();
  if (nr > 65535 || nT > 65535 || nr < 2 || nT < 2) return; /* binary search */
  const int n_rho = kIndexCellsPerKnot * nr;
  st.idx_rho.resize(n_rho + 1);
  build_index_map(st.log_rho.data(), nr, n_rho, out.idx_rho_x0, out.idx_rho_inv,
                  st.idx_rho.data());
  out.idx_n_rho = n_rho;
  out.idx_rho = st.idx_rho.data();
}

}  // namespace eoskit::planetary::tab
