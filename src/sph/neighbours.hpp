/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit SPH: neighbour search on a uniform cell grid, rebuilt every step.
 *
 * Particles are counting-sorted into cells (x fastest), so that the cells of
 * one row are one contiguous range of "entries"; a query visits only the rows
 * that a sphere of radius R touches and, in each row, only the x cells within
 * the sphere's chord there.  Boundaries are periodic (positions in [0, box))
 * or open (the grid covers the particles' bounding box).  A periodic image is
 * one shift per x segment, so the inner loop has no minimum-image branches.
 * Memory is linear in N: the number of cells is capped at about 2N. */
#ifndef EOSKIT_SPH_NEIGHBOURS_HPP
#define EOSKIT_SPH_NEIGHBOURS_HPP

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace eoskit::sph {

using Vec3 = std::array<double, 3>;

struct Domain {
  Vec3 box{};            /* periodic box sizes (used when periodic) */
  bool periodic = false; /* in each of the first `dim` directions */
  int dim = 3;
};

/* Entries found by CellGrid::collect_within, as arrays (entry, dx, r^2). */
struct NeighbourList {
  std::vector<size_t> e;
  std::vector<double> dx, dy, dz, r2;
  size_t n = 0;
  void clear() { n = 0; }
  /* Entry `from` into slot `to` (compacting a list in place, to <= from). */
  void move(size_t to, size_t from) {
    e[to] = e[from];
    dx[to] = dx[from];
    dy[to] = dy[from];
    dz[to] = dz[from];
    r2[to] = r2[from];
  }
  /* Room for k more entries. */
  void reserve_more(size_t k) {
    if (n + k <= e.size()) return;
    const size_t cap = std::max<size_t>(2 * (n + k), 256);
    for (auto *a : {&dx, &dy, &dz, &r2}) a->resize(cap);
    e.resize(cap);
  }
};

class CellGrid {
 public:
  /* Sorts x into cells of about `cell_size` (enlarged where needed to keep
   * the number of cells below ~2N). */
  void build(const std::vector<Vec3> &x, const Domain &domain, double cell_size);

  /* Calls f(e, dx, r2) for every sorted entry e (including xi itself when xi
   * is a particle position) with r2 = |dx|^2 < R^2, dx = xi - x_e (minimum
   * image when periodic).  Periodic queries need R <= box / 2.  The entries
   * come in a fixed order for a given grid and query. */
  template <class F>
  void for_each_entry_within(const Vec3 &xi, double R, F &&f) const;

  /* Appends to `out` the entries that for_each_entry_within would visit,
   * except `skip` (a branch-free inner loop, for the hot loops). */
  void collect_within(const Vec3 &xi, double R, size_t skip, NeighbourList &out) const;

  /* The same with the particle index j = order()[e]. */
  template <class F>
  void for_each_within(const Vec3 &xi, double R, F &&f) const {
    for_each_entry_within(xi, R, [&](size_t e, const double *dx, double r2) {
      f(index_[e], dx, r2);
    });
  }

  /* Sorted entry -> particle (cell order, for cache-friendly loops). */
  const std::vector<size_t> &order() const { return index_; }
  double cell_size() const { return cs_; }
  size_t num_cells() const { return offset_.empty() ? 0 : offset_.size() - 1; }

  /* Minimum-image separation a - b. */
  inline void separation(const Vec3 &a, const Vec3 &b, double dx[3]) const {
    for (int d = 0; d < 3; ++d) {
      double s = a[d] - b[d];
      if (periodic_[d]) {
        if (s > half_[d])
          s -= box_[d];
        else if (s < -half_[d])
          s += box_[d];
      }
      dx[d] = s;
    }
  }

 private:
  /* Unwrapped cell indices [lo, hi] of direction d touched by [xlo, xhi]
   * (clipped to the grid when open).  Up to n cells, the periodic range
   * [lo, hi] holds each cell once, and one shift per cell is the minimum
   * image of every entry within R; `full` when it would need more (or the
   * direction is periodic and one cell thick). */
  struct Range {
    long lo, hi;
    bool full;
  };
  inline Range range(int d, double xlo, double xhi) const {
    const long n = n_[d];
    if (n == 1) return {0, 0, periodic_[d]};
    long lo = (long)std::floor((xlo - origin_[d]) * inv_cs_[d]);
    long hi = (long)std::floor((xhi - origin_[d]) * inv_cs_[d]);
    if (periodic_[d]) return {lo, hi, hi - lo + 1 > n};
    return {std::max(lo, 0L), std::min(hi, n - 1), false};
  }
  /* Wrapped index and image shift of unwrapped cell k of direction d. */
  inline void wrap(int d, long k, long &kw, double &shift) const {
    const long n = n_[d];
    kw = k;
    shift = 0.;
    if (!periodic_[d]) return;
    if (k < 0) {
      kw = k + n;
      shift = -box_[d];
    } else if (k >= n) {
      kw = k - n;
      shift = box_[d];
    }
  }
  /* Distance from c to unwrapped cell k of direction d (0 inside). */
  inline double cell_gap(int d, long k, double c) const {
    if (n_[d] == 1) return 0.;
    /* Padded by pad_: a position rounded into the next cell still counts. */
    const double lo = (k == 0 && !periodic_[d]) ? -INFINITY
                                                 : origin_[d] + (double)k * cw_[d] - pad_[d];
    const double hi = (k == n_[d] - 1 && !periodic_[d])
                          ? INFINITY
                          : origin_[d] + (double)(k + 1) * cw_[d] + pad_[d];
    return c < lo ? lo - c : c > hi ? c - hi : 0.;
  }
  template <class Run, class Entry>
  void walk(const Vec3 &xi, double R, Run &&run, Entry &&entry) const;
  template <class F>
  void slow_query(const Vec3 &xi, double R, F &&f) const;

  Domain domain_;
  Vec3 origin_{}, box_{}, half_{};
  bool periodic_[3] = {false, false, false};
  int n_[3] = {1, 1, 1};
  double cs_ = 1.;
  double inv_cs_[3] = {1., 1., 1.};
  double cw_[3] = {1., 1., 1.};  /* cell widths, 1 / inv_cs_ */
  double pad_[3] = {0., 0., 0.}; /* 1e-9 cell widths: rounding margin */
  std::vector<size_t> offset_; /* cell c holds entries [offset_[c], offset_[c+1]) */
  std::vector<size_t> index_;  /* entry -> particle */
  std::vector<Vec3> xs_;       /* positions in entry order */
};

/* The walk behind the queries: run(begin, end, q) for each contiguous run
 * of entries, q being xi minus that run's periodic image shift, or, where
 * one shift per run is not a minimum image, entry(e, dx, r2) per entry. */
template <class Run, class Entry>
void CellGrid::walk(const Vec3 &xi, double R, Run &&run, Entry &&entry) const {
  const double R2 = R * R;
  const Range rx = range(0, xi[0] - R - pad_[0], xi[0] + R + pad_[0]);
  const Range ry = range(1, xi[1] - R - pad_[1], xi[1] + R + pad_[1]);
  const Range rz = range(2, xi[2] - R - pad_[2], xi[2] + R + pad_[2]);
  if (rx.full || ry.full || rz.full) {
    slow_query(xi, R, entry);
    return;
  }
  for (long kz = rz.lo; kz <= rz.hi; ++kz) {
    long cz;
    double sz;
    wrap(2, kz, cz, sz);
    const double gz = cell_gap(2, kz, xi[2]);
    for (long ky = ry.lo; ky <= ry.hi; ++ky) {
      const double gy = cell_gap(1, ky, xi[1]);
      const double rest = R2 - gy * gy - gz * gz;
      if (rest <= 0.) continue;
      long cy;
      double sy;
      wrap(1, ky, cy, sy);
      /* The chord of the sphere in this row. */
      const double hc = std::sqrt(rest) + pad_[0];
      const Range cx = range(0, xi[0] - hc, xi[0] + hc);
      const long xlo = std::max(cx.lo, rx.lo), xhi = std::min(cx.hi, rx.hi);
      if (xhi < xlo) continue;
      const size_t row = ((size_t)cz * (size_t)n_[1] + (size_t)cy) * (size_t)n_[0];
      /* At most three segments of one shift each: below 0, inside, above n. */
      long k = xlo;
      while (k <= xhi) {
        long kw;
        double sx;
        wrap(0, k, kw, sx);
        const long seg_end = sx < 0.   ? std::min(xhi, -1L)
                             : sx > 0. ? xhi
                                       : std::min(xhi, (long)n_[0] - 1);
        const long kw_end = kw + (seg_end - k);
        const double q[3] = {xi[0] - sx, xi[1] - sy, xi[2] - sz};
        run(offset_[row + (size_t)kw], offset_[row + (size_t)kw_end + 1], q);
        k = seg_end + 1;
      }
    }
  }
}

template <class F>
void CellGrid::for_each_entry_within(const Vec3 &xi, double R, F &&f) const {
  const double R2 = R * R;
  walk(
      xi, R,
      [&](size_t begin, size_t end, const double *q) {
        for (size_t e = begin; e < end; ++e) {
          double dx[3] = {q[0] - xs_[e][0], q[1] - xs_[e][1], q[2] - xs_[e][2]};
          const double r2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
          if (r2 < R2) f(e, dx, r2);
        }
      },
      f);
}

inline void CellGrid::collect_within(const Vec3 &xi, double R, size_t skip,
                                     NeighbourList &out) const {
  const double R2 = R * R;
  walk(
      xi, R,
      [&](size_t begin, size_t end, const double *q) {
        out.reserve_more(end - begin);
        size_t n = out.n;
        size_t *oe = out.e.data();
        double *ox = out.dx.data(), *oy = out.dy.data(), *oz = out.dz.data();
        double *o2 = out.r2.data();
        for (size_t e = begin; e < end; ++e) {
          const double dx = q[0] - xs_[e][0], dy = q[1] - xs_[e][1], dz = q[2] - xs_[e][2];
          const double r2 = dx * dx + dy * dy + dz * dz;
          oe[n] = e;
          ox[n] = dx;
          oy[n] = dy;
          oz[n] = dz;
          o2[n] = r2;
          n += (size_t)((r2 < R2) & (e != skip));
        }
        out.n = n;
      },
      [&](size_t e, const double *dx, double r2) {
        if (e == skip) return;
        out.reserve_more(1);
        out.e[out.n] = e;
        out.dx[out.n] = dx[0];
        out.dy[out.n] = dx[1];
        out.dz[out.n] = dx[2];
        out.r2[out.n] = r2;
        ++out.n;
      });
}

/* Every cell of the directions the sphere touches, minimum image per entry:
 * for periodic ranges that need more cells than the box has, and periodic
 * boxes one cell thick. */
template <class F>
void CellGrid::slow_query(const Vec3 &xi, double R, F &&f) const {
  const double R2 = R * R;
  long lo[3], cnt[3];
  for (int d = 0; d < 3; ++d) {
    const Range r = range(d, xi[d] - R - pad_[d], xi[d] + R + pad_[d]);
    const long n = n_[d];
    if (r.full) {
      lo[d] = 0;
      cnt[d] = n;
    } else {
      lo[d] = r.lo;
      cnt[d] = r.hi - r.lo + 1;
    }
  }
  for (long kz = 0; kz < cnt[2]; ++kz) {
    const long cz = ((lo[2] + kz) % n_[2] + n_[2]) % n_[2];
    for (long ky = 0; ky < cnt[1]; ++ky) {
      const long cy = ((lo[1] + ky) % n_[1] + n_[1]) % n_[1];
      const size_t row = ((size_t)cz * (size_t)n_[1] + (size_t)cy) * (size_t)n_[0];
      for (long kx = 0; kx < cnt[0]; ++kx) {
        const long cx = ((lo[0] + kx) % n_[0] + n_[0]) % n_[0];
        for (size_t e = offset_[row + (size_t)cx]; e < offset_[row + (size_t)cx + 1]; ++e) {
          double dx[3];
          separation(xi, xs_[e], dx);
          const double r2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
          if (r2 < R2) f(e, dx, r2);
        }
      }
    }
  }
}

}  // namespace eoskit::sph

#endif /* EOSKIT_SPH_NEIGHBOURS_HPP */
