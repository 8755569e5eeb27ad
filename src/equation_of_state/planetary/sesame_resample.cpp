/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the optional resampled grid of a prepared SESAME-style table
 * (EoS:table_resample_cells_per_octave, sesame_rs_cell in sesame.h). */
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "builders.hpp"

namespace eoskit::planetary {

namespace {

uint32_t float_bits(float x) {
  uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
float bits_float(uint32_t b) {
  float x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

/* The four functions of the grid, their exact kernels and their bit in
 * SESAME_params::rs_exact. */
struct Function {
  std::vector<float> SesameResampled::*values;
  float (*exact)(float, float, const SESAME_params *);
  unsigned char bit;
};
const Function kFunctions[4] = {
    {&SesameResampled::P, SESAME_pressure_from_internal_energy, SESAME_RS_EXACT_P},
    {&SesameResampled::c, SESAME_soundspeed_from_internal_energy, SESAME_RS_EXACT_C},
    {&SesameResampled::T, SESAME_temperature_from_internal_energy, SESAME_RS_EXACT_T},
    {&SesameResampled::s, SESAME_entropy_from_internal_energy, SESAME_RS_EXACT_S}};

}  // namespace

/* Nodes uniform in the float bits of rho and u over the table's density
 * axis and u from the lowest second knot of any row (first knots are often
 * SWIFT's u_tiny floor) to the highest last knot.  Node values are the
 * exact kernels' (O(1) path), so the grid adds only its own interpolation
 * error (doc/benchmarks.md).  Values, not logs, are interpolated: within a
 * cell the fractions are linear in rho and u, and P and T are close to
 * linear in u there (the medians were 6x smaller than with logs).
 *
 * Where the table is not smooth at this resolution (phase boundaries, the
 * below-minimum rule, floored entries, knots crowded inside one cell) a
 * bilinear cell can miss the exact kernel by orders of magnitude.  So every
 * cell is tested against the exact kernel at its centre and at the
 * midpoints of its edges (an edge is shared by two cells and tested once),
 * and at the table's own structure inside it: every knot (rho_i, u_ij) of
 * the table and 8 points inside each of the table's cells (thirds).  Where a function
 * misses by more than `tolerance` relative (s: relative to max(|s|, 1e-3
 * max |s| of the table), as s crosses 0), or is not finite, that cell
 * takes the exact path for that function (rs_exact). */
bool resample_sesame(SESAME_params &m, int cpo, SesameResampled &out, double tolerance) {
  const int nr = m.num_rho, nT = m.num_T;
  int log2_cpo = 0;
  while ((1 << log2_cpo) < cpo) ++log2_cpo;
  const int shift = 23 - log2_cpo;
  const uint32_t mask = (uint32_t(1) << shift) - 1, half = uint32_t(1) << (shift - 1);
  m.rs_P = m.rs_c = m.rs_T = m.rs_s = nullptr;
  m.rs_exact = nullptr;
  float u_lo = FLT_MAX, u_hi = 0.f;
  for (int i = 0; i < nr; ++i) {
    const float *row = m.log_u + (size_t)i * nT;
    u_lo = std::min(u_lo, std::exp(row[std::min(1, nT - 1)]));
    u_hi = std::max(u_hi, std::exp(row[nT - 1]));
  }
  const float lo[2] = {std::max(std::exp(m.log_rho[0]), FLT_MIN), std::max(u_lo, FLT_MIN)};
  const float hi[2] = {std::min(std::exp(m.log_rho[nr - 1]), 0.5f * FLT_MAX),
                       std::min(u_hi, 0.5f * FLT_MAX)};
  uint32_t b0[2], cells[2];
  for (int a = 0; a < 2; ++a) {
    b0[a] = float_bits(lo[a]) & ~mask;
    cells[a] = hi[a] > lo[a] ? (float_bits(hi[a]) - b0[a]) >> shift : 0;
  }
  out.n_rho = cells[0] + 1;
  out.n_u = cells[1] + 1;
  out.exact_fraction = 0.;
  if (cells[0] < 1 || cells[1] < 1) return true; /* degenerate: the exact path only */
  if (out.n_rho * out.n_u > kResampleMaxNodes) return false;
  const size_t n_u = out.n_u, n_rho = out.n_rho, N = n_rho * n_u;
  out.P.resize(N);
  out.c.resize(N);
  out.T.resize(N);
  out.s.resize(N);
  const SESAME_params exact = m; /* rs_P is NULL: the exact kernels */
  SESAME_params grid = m;        /* sesame_rs_value reads rs_nu */
  grid.rs_nu = (int)n_u;
  auto rho_at = [&](size_t i, uint32_t t) { return bits_float(b0[0] + (uint32_t(i) << shift) + t); };
  auto u_at = [&](size_t j, uint32_t t) { return bits_float(b0[1] + (uint32_t(j) << shift) + t); };
#pragma omp parallel for schedule(static)
  for (long i = 0; i < (long)n_rho; ++i) {
    const float rho = rho_at(i, 0);
    for (size_t j = 0; j < n_u; ++j) {
      const float u = u_at(j, 0);
      const size_t k = (size_t)i * n_u + j;
      for (const Function &f : kFunctions) (out.*f.values)[k] = f.exact(rho, u, &exact);
    }
  }
  double s_max = 0.;
  for (int k = 0; k < nr * nT; ++k) s_max = std::max(s_max, std::fabs((double)m.s[k]));
  const double s_scale = 1e-3 * s_max;
  /* Misses at the test points of node k: the centre of cell k and the
   * midpoints of its edges along rho (from node k) and along u. */
  std::vector<unsigned char> centre(N, 0), edge_rho(N, 0), edge_u(N, 0);
  auto misses = [&](const Function &f, float rho, float u, float interpolated) {
    if (std::isinf(tolerance)) return false; /* every cell interpolated */
    const double e = f.exact(rho, u, &exact);
    const double scale = f.bit == SESAME_RS_EXACT_S ? std::max(std::fabs(e), s_scale) : std::fabs(e);
    return !std::isfinite(interpolated) || !(std::fabs(interpolated - e) <= tolerance * scale);
  };
#pragma omp parallel for schedule(static)
  for (long i = 0; i < (long)n_rho; ++i)
    for (size_t j = 0; j < n_u; ++j) {
      const size_t k = (size_t)i * n_u + j;
      for (const Function &f : kFunctions) {
        const float *v = (out.*f.values).data();
        const bool up_rho = i + 1 < (long)n_rho, up_u = j + 1 < n_u;
        /* The grid as sesame_rs_value reads it (on an edge, its other
         * row or column has weight 0). */
        if (up_rho && misses(f, rho_at(i, half), u_at(j, 0), 0.5f * v[k] + 0.5f * v[k + n_u]))
          edge_rho[k] |= f.bit;
        if (up_u && misses(f, rho_at(i, 0), u_at(j, half), 0.5f * v[k] + 0.5f * v[k + 1]))
          edge_u[k] |= f.bit;
        if (up_rho && up_u && misses(f, rho_at(i, half), u_at(j, half),
                                     sesame_rs_value(&grid, v, (int)k, 0.5f, 0.5f)))
          centre[k] |= f.bit;
      }
    }
  out.exact.assign(N, 0);
  for (size_t i = 0; i + 1 < n_rho; ++i)
    for (size_t j = 0; j + 1 < n_u; ++j) {
      const size_t k = i * n_u + j;
      out.exact[k] = centre[k] | edge_rho[k] | edge_rho[k + 1] | edge_u[k] | edge_u[k + n_u];
    }
  /* The table's knots and cell midpoints: features finer than the grid. */
  grid.rs_rho_b0 = b0[0];
  grid.rs_u_b0 = b0[1];
  grid.rs_rho_nb = cells[0] << shift;
  grid.rs_u_nb = cells[1] << shift;
  grid.rs_shift = shift;
  grid.rs_inv = 1.f / (float)(uint32_t(1) << shift);
  grid.rs_P = out.P.data(); /* sesame_rs_cell needs a grid; the values are read below */
  for (int i = 0; i + 1 < nr; ++i)
    for (int j = 0; j + 1 < nT; ++j)
      for (int q = 0; q < 9; ++q) {
        const float w = (float)(q % 3) / 3.f, t = (float)(q / 3) / 3.f;
        const float *r1 = m.log_u + (size_t)i * nT, *r2 = r1 + nT;
        const float lr = m.log_rho[i] + w * (m.log_rho[i + 1] - m.log_rho[i]);
        const float lu = (1.f - w) * (r1[j] + t * (r1[j + 1] - r1[j])) +
                         w * (r2[j] + t * (r2[j + 1] - r2[j]));
        const float rho = std::exp(lr), u = std::exp(lu);
        int k;
        float t_rho, t_u;
        if (!sesame_rs_cell(&grid, rho, u, &k, &t_rho, &t_u)) continue;
        for (const Function &f : kFunctions)
          if (!(out.exact[k] & f.bit) &&
              misses(f, rho, u, sesame_rs_value(&grid, (out.*f.values).data(), k, t_rho, t_u)))
            out.exact[k] |= f.bit;
      }
  /* A jump that crosses a cell near its corner can pass between its test
   * points, but not between those of all the cells along it: the cells
   * next to a failed one (8 neighbours) take the exact path too. */
  {
    const std::vector<unsigned char> failed = out.exact;
    for (size_t i = 0; i + 1 < n_rho; ++i)
      for (size_t j = 0; j + 1 < n_u; ++j) {
        unsigned char b = 0;
        for (size_t a = i ? i - 1 : 0; a <= i + 1 && a + 1 < n_rho; ++a)
          for (size_t c = j ? j - 1 : 0; c <= j + 1 && c + 1 < n_u; ++c) b |= failed[a * n_u + c];
        out.exact[i * n_u + j] = b;
      }
  }
  size_t n_exact = 0;
  for (unsigned char b : out.exact) n_exact += b != 0;
  out.exact_fraction = (double)n_exact / (double)((n_rho - 1) * (n_u - 1));
  m.rs_rho_b0 = b0[0];
  m.rs_u_b0 = b0[1];
  m.rs_rho_nb = cells[0] << shift;
  m.rs_u_nb = cells[1] << shift;
  m.rs_shift = shift;
  m.rs_nu = (int)n_u;
  m.rs_inv = 1.f / (float)(uint32_t(1) << shift);
  m.rs_P = out.P.data();
  m.rs_c = out.c.data();
  m.rs_T = out.T.data();
  m.rs_s = out.s.data();
  m.rs_exact = out.exact.data();
  return true;
}

}  // namespace eoskit::planetary
