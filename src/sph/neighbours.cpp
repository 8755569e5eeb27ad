/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit SPH: the cell grid (see neighbours.hpp). */
#include "neighbours.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "eos/error.hpp"

namespace eoskit::sph {

void CellGrid::build(const std::vector<Vec3> &x, const Domain &domain, double cell_size) {
  domain_ = domain;
  const size_t N = x.size();
  const int dim = domain.dim;
  if (!(cell_size > 0.) || !std::isfinite(cell_size))
    throw Error(EOS_EINVAL, "neighbour grid: the cell size must be positive and finite");

  /* Extent of each direction. */
  double lo[3] = {0., 0., 0.}, ext[3] = {0., 0., 0.};
  for (int d = 0; d < 3; ++d) {
    periodic_[d] = domain.periodic && d < dim;
    box_[d] = domain.box[d];
    half_[d] = 0.5 * domain.box[d];
    if (d >= dim) continue;
    if (periodic_[d]) {
      if (!(box_[d] > 0.))
        throw Error(EOS_EINVAL, "neighbour grid: a periodic box needs positive sizes");
      lo[d] = 0.;
      ext[d] = box_[d];
    } else if (N > 0) {
      double mn = std::numeric_limits<double>::infinity(), mx = -mn;
      for (const Vec3 &p : x) {
        mn = std::min(mn, p[d]);
        mx = std::max(mx, p[d]);
      }
      lo[d] = mn;
      ext[d] = mx - mn;
    }
  }

  /* Cells per direction, capped so that there are at most ~2N + 1 cells. */
  const double max_cells = 2. * (double)N + 1.;
  double cs = cell_size;
  for (int pass = 0; pass < 64; ++pass) {
    double total = 1.;
    for (int d = 0; d < dim; ++d) total *= std::max(1., std::floor(ext[d] / cs));
    if (total <= max_cells) break;
    cs *= std::max(1.01, std::pow(total / max_cells, 1. / dim));
  }
  cs_ = cs;
  for (int d = 0; d < 3; ++d) {
    origin_[d] = lo[d];
    if (d >= dim) {
      n_[d] = 1;
      inv_cs_[d] = 0.;
      cw_[d] = 1.;
      pad_[d] = 0.;
      continue;
    }
    const double n = std::max(1., std::floor(ext[d] / cs));
    n_[d] = (int)n;
    /* Periodic: the cells tile the box exactly; open: the last cell holds
     * the particles at the upper edge. */
    inv_cs_[d] = periodic_[d] ? n / ext[d] : 1. / cs;
    cw_[d] = 1. / inv_cs_[d];
    pad_[d] = 1e-9 * cw_[d];
  }

  const size_t ncell = (size_t)n_[0] * (size_t)n_[1] * (size_t)n_[2];
  std::vector<size_t> cell(N);
  offset_.assign(ncell + 1, 0);
  for (size_t i = 0; i < N; ++i) {
    size_t c = 0;
    for (int d = dim - 1; d >= 0; --d) {
      /* The walk maps only one image either side of the box. */
      if (periodic_[d] && !(x[i][d] >= 0. && x[i][d] < box_[d]))
        throw Error(EOS_EINVAL, "neighbour grid: particle " + std::to_string(i) +
                                    " lies outside the periodic box (coordinate " +
                                    std::to_string(d) + " = " + std::to_string(x[i][d]) +
                                    ", box [0, " + std::to_string(box_[d]) + "))");
      long k = (long)std::floor((x[i][d] - origin_[d]) * inv_cs_[d]);
      if (periodic_[d]) k = ((k % n_[d]) + n_[d]) % n_[d];
      k = std::clamp(k, 0L, (long)n_[d] - 1);
      c = c * (size_t)n_[d] + (size_t)k;
    }
    cell[i] = c;
    ++offset_[c + 1];
  }
  for (size_t c = 0; c < ncell; ++c) offset_[c + 1] += offset_[c];
  index_.resize(N);
  xs_.resize(N);
  std::vector<size_t> fill(offset_.begin(), offset_.end() - 1);
  for (size_t i = 0; i < N; ++i) {
    const size_t e = fill[cell[i]]++;
    index_[e] = i;
    xs_[e] = x[i];
  }
}

}  // namespace eoskit::sph
