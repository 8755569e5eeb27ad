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

}  // namespace

/* Nodes uniform in the float bits of rho and u over the table's density
 * axis and u from the lowest second knot of any row (first knots are often
 * SWIFT's u_tiny floor) to the highest last knot.  Node values are the
 * exact kernels' (O(1) path), so the grid adds only its own interpolation
 * error (doc/benchmarks.md).  Values, not logs, are interpolated: within a
 * cell the fractions are linear in rho and u, and P and T are close to
 * linear in u there (the medians were 6x smaller than with logs). */
bool resample_sesame(SESAME_params &m, int cpo, SesameResampled &out) {
  const int nr = m.num_rho, nT = m.num_T;
  int log2_cpo = 0;
  while ((1 << log2_cpo) < cpo) ++log2_cpo;
  const int shift = 23 - log2_cpo;
  const uint32_t mask = (uint32_t(1) << shift) - 1;
  m.rs_P = m.rs_c = m.rs_T = m.rs_s = nullptr;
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
  if (cells[0] < 1 || cells[1] < 1) return true; /* degenerate: the exact path only */
  if (out.n_rho * out.n_u > kResampleMaxNodes) return false;
  const size_t n_u = out.n_u, N = out.n_rho * n_u;
  out.P.resize(N);
  out.c.resize(N);
  out.T.resize(N);
  out.s.resize(N);
  const SESAME_params exact = m; /* rs_P is NULL: the exact kernels */
#pragma omp parallel for schedule(static)
  for (long i = 0; i < (long)out.n_rho; ++i) {
    const float rho = bits_float(b0[0] + (uint32_t(i) << shift));
    for (size_t j = 0; j < n_u; ++j) {
      const float u = bits_float(b0[1] + (uint32_t(j) << shift));
      const size_t k = (size_t)i * n_u + j;
      out.P[k] = SESAME_pressure_from_internal_energy(rho, u, &exact);
      out.c[k] = SESAME_soundspeed_from_internal_energy(rho, u, &exact);
      out.T[k] = SESAME_temperature_from_internal_energy(rho, u, &exact);
      out.s[k] = SESAME_entropy_from_internal_energy(rho, u, &exact);
    }
  }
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
  return true;
}

}  // namespace eoskit::planetary
