/* eoskit SPH: neighbour search on a uniform cell grid, rebuilt every step.
 *
 * Particles are counting-sorted into cells (x fastest), so that the cells of
 * one row are one contiguous range; a query walks the rows that a sphere of
 * radius R touches.  Boundaries are periodic (minimum image, positions in
 * [0, box)) or open (the grid covers the particles' bounding box).  Memory is
 * linear in N: the number of cells is capped at about 2N. */
#ifndef EOSKIT_SPH_NEIGHBOURS_HPP
#define EOSKIT_SPH_NEIGHBOURS_HPP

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

class CellGrid {
 public:
  /* Sorts x into cells of about `cell_size` (enlarged where needed to keep
   * the number of cells below ~2N). */
  void build(const std::vector<Vec3> &x, const Domain &domain, double cell_size);

  /* Calls f(j, dx, r2) for every particle j (including i itself when xi is a
   * particle position) with r2 = |dx|^2 < R^2, dx = xi - x_j (minimum image
   * when periodic).  Periodic queries need R <= box / 2. */
  template <class F>
  void for_each_within(const Vec3 &xi, double R, F &&f) const;

  /* The particles in cell order (for cache-friendly loops). */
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
  struct Span {
    long lo, count, n;
  };
  Span span(int d, double xlo, double xhi) const;

  Domain domain_;
  Vec3 origin_{}, box_{}, half_{};
  bool periodic_[3] = {false, false, false};
  int n_[3] = {1, 1, 1};
  double cs_ = 1.;
  double inv_cs_[3] = {1., 1., 1.};
  std::vector<size_t> offset_; /* cell c holds sorted entries [offset_[c], offset_[c+1]) */
  std::vector<size_t> index_;  /* sorted entry -> particle */
  std::vector<Vec3> xs_;       /* positions in sorted order */
};

/* The cells of direction d touched by [xlo, xhi]: `count` cells from `lo`,
 * wrapped modulo n when periodic (each cell at most once). */
inline CellGrid::Span CellGrid::span(int d, double xlo, double xhi) const {
  const long n = n_[d];
  if (n == 1) return {0, 1, 1};
  long lo = (long)std::floor((xlo - origin_[d]) * inv_cs_[d]);
  long hi = (long)std::floor((xhi - origin_[d]) * inv_cs_[d]);
  if (periodic_[d]) {
    if (hi - lo + 1 >= n) return {0, n, n};
    return {((lo % n) + n) % n, hi - lo + 1, n};
  }
  if (lo < 0) lo = 0;
  if (hi > n - 1) hi = n - 1;
  if (hi < lo) return {0, 0, n};
  return {lo, hi - lo + 1, n};
}

template <class F>
void CellGrid::for_each_within(const Vec3 &xi, double R, F &&f) const {
  const double R2 = R * R;
  const Span sx = span(0, xi[0] - R, xi[0] + R);
  const Span sy = span(1, xi[1] - R, xi[1] + R);
  const Span sz = span(2, xi[2] - R, xi[2] + R);
  /* The x cells as at most two contiguous segments [a, b]. */
  long seg_a[2], seg_b[2];
  int nseg = 0;
  if (sx.count > 0) {
    const long last = sx.lo + sx.count - 1;
    if (last < sx.n) {
      seg_a[0] = sx.lo;
      seg_b[0] = last;
      nseg = 1;
    } else {
      seg_a[0] = sx.lo;
      seg_b[0] = sx.n - 1;
      seg_a[1] = 0;
      seg_b[1] = last - sx.n;
      nseg = 2;
    }
  }
  for (long kz = 0; kz < sz.count; ++kz) {
    const long cz = (sz.lo + kz) % sz.n;
    for (long ky = 0; ky < sy.count; ++ky) {
      const long cy = (sy.lo + ky) % sy.n;
      const size_t row = ((size_t)cz * (size_t)n_[1] + (size_t)cy) * (size_t)n_[0];
      for (int s = 0; s < nseg; ++s) {
        const size_t begin = offset_[row + (size_t)seg_a[s]];
        const size_t end = offset_[row + (size_t)seg_b[s] + 1];
        for (size_t e = begin; e < end; ++e) {
          double dx[3];
          separation(xi, xs_[e], dx);
          const double r2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
          if (r2 < R2) f(index_[e], dx, r2);
        }
      }
    }
  }
}

}  // namespace eoskit::sph

#endif /* EOSKIT_SPH_NEIGHBOURS_HPP */
