/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit gravity: the octree and its walk (see gravity.hpp). */
#include <algorithm>
#include <cmath>
#include <string>

#include "eos/error.hpp"
#include "gravity/gravity.hpp"

namespace eoskit::gravity {

namespace {

/* SWIFT's Wendland-C2 softening: W_phi(u) = 3u^7 - 15u^6 + 28u^5 - 21u^4 +
 * 7u^2 - 3 and W_a(u) = 21u^5 - 90u^4 + 140u^3 - 84u^2 + 14, u = r / H < 1. */
inline double w_phi(double u) {
  return ((((((3. * u - 15.) * u + 28.) * u - 21.) * u) * u + 7.) * u) * u - 3.;
}
inline double w_a(double u) { return ((((21. * u - 90.) * u + 140.) * u - 84.) * u) * u + 14.; }

struct Node {
  Vec3 centre{};    /* of the cube */
  double half = 0;  /* half the cube's side */
  int begin = 0, end = 0; /* particles order[begin, end) */
  int child[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
  bool leaf = true;
  double mass = 0;
  Vec3 com{};
  double q[6] = {0, 0, 0, 0, 0, 0}; /* traceless quadrupole: xx yy zz xy xz yz */
  double extent = 0;                /* max |x - com| over its particles (a bound) */
};

class Tree {
 public:
  Tree(const std::vector<Vec3> &x, const std::vector<double> &m, int leaf_size)
      : x_(x), m_(m), leaf_size_(std::max(1, leaf_size)) {
    const int n = (int)x.size();
    order_.resize(n);
    for (int i = 0; i < n; ++i) order_[i] = i;
    scratch_.resize(n);
    Vec3 lo = x[0], hi = x[0];
    for (const Vec3 &p : x)
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    Node root;
    for (int k = 0; k < 3; ++k) {
      root.centre[k] = 0.5 * (lo[k] + hi[k]);
      root.half = std::max(root.half, 0.5 * (hi[k] - lo[k]));
    }
    /* A little margin, and a non-zero size for a single point. */
    root.half = root.half * (1 + 1e-12) + 1e-300;
    root.begin = 0;
    root.end = n;
    nodes_.reserve(2 * (n / leaf_size_ + 1) + 8);
    nodes_.push_back(root);
    split(0, 0);
  }

  const std::vector<Node> &nodes() const { return nodes_; }
  const std::vector<int> &order() const { return order_; }

 private:
  /* Splits node k into octants until it holds at most leaf_size particles
   * (or, for coincident particles, 60 levels deep), then sums its moments. */
  void split(int k, int depth) {
    const int b = nodes_[k].begin, e = nodes_[k].end;
    if (e - b > leaf_size_ && depth < 60) {
      const Vec3 c = nodes_[k].centre;
      int count[8] = {0, 0, 0, 0, 0, 0, 0, 0};
      auto octant = [&](int i) {
        const Vec3 &p = x_[i];
        return (p[0] >= c[0] ? 1 : 0) | (p[1] >= c[1] ? 2 : 0) | (p[2] >= c[2] ? 4 : 0);
      };
      for (int j = b; j < e; ++j) ++count[octant(order_[j])];
      int start[8];
      start[0] = b;
      for (int o = 1; o < 8; ++o) start[o] = start[o - 1] + count[o - 1];
      int fill[8];
      std::copy(start, start + 8, fill);
      for (int j = b; j < e; ++j) scratch_[fill[octant(order_[j])]++] = order_[j];
      std::copy(scratch_.begin() + b, scratch_.begin() + e, order_.begin() + b);
      nodes_[k].leaf = false;
      const double h = 0.5 * nodes_[k].half;
      for (int o = 0; o < 8; ++o) {
        if (!count[o]) continue;
        Node child;
        child.half = h;
        for (int d = 0; d < 3; ++d) child.centre[d] = c[d] + ((o >> d) & 1 ? h : -h);
        child.begin = start[o];
        child.end = start[o] + count[o];
        const int ci = (int)nodes_.size();
        nodes_.push_back(child);
        nodes_[k].child[o] = ci;
        split(ci, depth + 1);
      }
    }
    moments(k);
  }

  /* Mass, centre of mass, traceless quadrupole and extent of node k, from
   * its particles (leaf) or its children. */
  void moments(int k) {
    Node &nd = nodes_[k];
    double M = 0;
    Vec3 s{};
    for (int j = nd.begin; j < nd.end; ++j) {
      const int i = order_[j];
      M += m_[i];
      for (int d = 0; d < 3; ++d) s[d] += m_[i] * x_[i][d];
    }
    nd.mass = M;
    for (int d = 0; d < 3; ++d) nd.com[d] = M > 0 ? s[d] / M : nd.centre[d];
    /* Q_jk = sum m (3 d_j d_k - d^2 delta_jk), d = x - com; extent =
     * max |d|.  Summed over particles directly: exact, and O(N log N) in
     * total over the tree's levels. */
    double q[6] = {0, 0, 0, 0, 0, 0}, ext2 = 0;
    for (int j = nd.begin; j < nd.end; ++j) {
      const int i = order_[j];
      const double dx = x_[i][0] - nd.com[0], dy = x_[i][1] - nd.com[1],
                   dz = x_[i][2] - nd.com[2];
      const double d2 = dx * dx + dy * dy + dz * dz, mi = m_[i];
      q[0] += mi * (3 * dx * dx - d2);
      q[1] += mi * (3 * dy * dy - d2);
      q[2] += mi * (3 * dz * dz - d2);
      q[3] += mi * 3 * dx * dy;
      q[4] += mi * 3 * dx * dz;
      q[5] += mi * 3 * dy * dz;
      ext2 = std::max(ext2, d2);
    }
    std::copy(q, q + 6, nd.q);
    nd.extent = std::sqrt(ext2);
  }

  const std::vector<Vec3> &x_;
  const std::vector<double> &m_;
  int leaf_size_;
  std::vector<int> order_, scratch_;
  std::vector<Node> nodes_;
};

/* Adds the softened pair interaction of a source (xs, ms) to the particle
 * at xi: acceleration and potential divided by G. */
inline void add_pair(const Vec3 &xi, const Vec3 &xs, double ms, double H, double inv_H,
                     double inv_H3, Vec3 &a, double &phi) {
  const double dx = xi[0] - xs[0], dy = xi[1] - xs[1], dz = xi[2] - xs[2];
  const double r2 = dx * dx + dy * dy + dz * dz;
  double f, p;
  if (r2 >= H * H) {
    const double inv_r = 1. / std::sqrt(r2);
    p = -ms * inv_r;
    f = ms * inv_r * inv_r * inv_r;
  } else {
    const double u = std::sqrt(r2) * inv_H;
    p = ms * w_phi(u) * inv_H;
    f = ms * w_a(u) * inv_H3;
  }
  a[0] -= f * dx;
  a[1] -= f * dy;
  a[2] -= f * dz;
  phi += p;
}

/* Adds the monopole + quadrupole field of node n at the particle at xi
 * (divided by G): phi = -[M/r + r.Q.r / (2 r^5)], a = -grad phi with
 * r = xi - com. */
inline void add_multipole(const Vec3 &xi, const Node &n, Vec3 &a, double &phi) {
  const double rx = xi[0] - n.com[0], ry = xi[1] - n.com[1], rz = xi[2] - n.com[2];
  const double r2 = rx * rx + ry * ry + rz * rz;
  const double inv_r = 1. / std::sqrt(r2), inv_r2 = inv_r * inv_r;
  const double inv_r3 = inv_r * inv_r2, inv_r5 = inv_r3 * inv_r2, inv_r7 = inv_r5 * inv_r2;
  const double *q = n.q;
  const double qrx = q[0] * rx + q[3] * ry + q[4] * rz;
  const double qry = q[3] * rx + q[1] * ry + q[5] * rz;
  const double qrz = q[4] * rx + q[5] * ry + q[2] * rz;
  const double rqr = rx * qrx + ry * qry + rz * qrz;
  phi -= n.mass * inv_r + 0.5 * rqr * inv_r5;
  const double radial = -n.mass * inv_r3 - 2.5 * rqr * inv_r7;
  a[0] += radial * rx + qrx * inv_r5;
  a[1] += radial * ry + qry * inv_r5;
  a[2] += radial * rz + qrz * inv_r5;
}

void check_inputs(const std::vector<Vec3> &x, const std::vector<double> &m, const Settings &s) {
  if (x.size() != m.size())
    throw Error(EOS_EINVAL, "gravity: " + std::to_string(x.size()) + " positions but " +
                                std::to_string(m.size()) + " masses");
  if (!(s.G > 0) || !std::isfinite(s.G))
    throw Error(EOS_EINVAL, "gravity: the gravitational constant must be positive and finite");
  if (!(s.epsilon > 0) || !std::isfinite(s.epsilon))
    throw Error(EOS_EINVAL, "gravity: the softening length must be positive and finite (got " +
                                std::to_string(s.epsilon) + ")");
  if (!(s.theta > 0 && s.theta < 1))
    throw Error(EOS_EINVAL, "gravity: the opening angle theta must be in (0, 1) (got " +
                                std::to_string(s.theta) + ")");
  for (size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i][0]) || !std::isfinite(x[i][1]) || !std::isfinite(x[i][2]) ||
        !std::isfinite(m[i]) || m[i] < 0)
      throw Error(EOS_EDOM, "gravity: particle " + std::to_string(i) +
                                " has a non-finite position or a negative or non-finite mass");
}

}  // namespace

Result accelerations(const std::vector<Vec3> &x, const std::vector<double> &m,
                     const Settings &settings) {
  check_inputs(x, m, settings);
  const int n = (int)x.size();
  Result res;
  res.a.assign(n, Vec3{0, 0, 0});
  res.phi.assign(n, 0.);
  if (n == 0) return res;
  const Tree tree(x, m, settings.leaf_size);
  const std::vector<Node> &nodes = tree.nodes();
  const std::vector<int> &order = tree.order();
  const double H = kernel_support_per_plummer_epsilon * settings.epsilon;
  const double inv_H = 1. / H, inv_H3 = inv_H * inv_H * inv_H;
  const double theta = settings.theta;
  std::vector<int> leaves;
  for (int k = 0; k < (int)nodes.size(); ++k)
    if (nodes[k].leaf) leaves.push_back(k);
  long n_multi = 0, n_pair = 0;
#pragma omp parallel for schedule(dynamic, 4) reduction(+ : n_multi, n_pair) if (n > 2000)
  for (size_t li = 0; li < leaves.size(); ++li) {
    const Node &g = nodes[leaves[li]];
    /* The group's bounding sphere. */
    Vec3 lo = x[order[g.begin]], hi = lo;
    for (int j = g.begin; j < g.end; ++j)
      for (int d = 0; d < 3; ++d)
        lo[d] = std::min(lo[d], x[order[j]][d]), hi[d] = std::max(hi[d], x[order[j]][d]);
    Vec3 gc;
    for (int d = 0; d < 3; ++d) gc[d] = 0.5 * (lo[d] + hi[d]);
    double r_g = 0;
    for (int j = g.begin; j < g.end; ++j) {
      const Vec3 &p = x[order[j]];
      r_g = std::max(r_g, std::sqrt((p[0] - gc[0]) * (p[0] - gc[0]) +
                                    (p[1] - gc[1]) * (p[1] - gc[1]) +
                                    (p[2] - gc[2]) * (p[2] - gc[2])));
    }
    int stack[64 * 8];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node &nd = nodes[stack[--top]];
      if (nd.mass <= 0) continue;
      const bool ancestor = nd.begin <= g.begin && g.end <= nd.end;
      if (!ancestor) {
        const double dx = nd.com[0] - gc[0], dy = nd.com[1] - gc[1], dz = nd.com[2] - gc[2];
        const double d = std::sqrt(dx * dx + dy * dy + dz * dz) - r_g;
        if (2 * nd.half < theta * d && d - nd.extent > H) {
          for (int j = g.begin; j < g.end; ++j) {
            const int i = order[j];
            add_multipole(x[i], nd, res.a[i], res.phi[i]);
          }
          n_multi += g.end - g.begin;
          continue;
        }
      }
      if (nd.leaf) {
        for (int j = g.begin; j < g.end; ++j) {
          const int i = order[j];
          for (int s = nd.begin; s < nd.end; ++s) {
            const int k = order[s];
            if (k != i) add_pair(x[i], x[k], m[k], H, inv_H, inv_H3, res.a[i], res.phi[i]);
          }
        }
        n_pair += long(g.end - g.begin) * (nd.end - nd.begin);
        continue;
      }
      for (int c = 0; c < 8; ++c)
        if (nd.child[c] >= 0) stack[top++] = nd.child[c];
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) res.a[i][d] *= settings.G;
    res.phi[i] *= settings.G;
  }
  res.multipole_interactions = n_multi;
  res.pair_interactions = n_pair;
  return res;
}

Result accelerations_direct(const std::vector<Vec3> &x, const std::vector<double> &m,
                            const Settings &settings, const std::vector<int> &targets) {
  check_inputs(x, m, settings);
  const long n = (long)x.size();
  Result res;
  res.a.assign(n, Vec3{0, 0, 0});
  res.phi.assign(n, 0.);
  const double H = kernel_support_per_plummer_epsilon * settings.epsilon;
  const double inv_H = 1. / H, inv_H3 = inv_H * inv_H * inv_H;
  const long n_t = targets.empty() ? n : (long)targets.size();
#pragma omp parallel for schedule(static) if (n_t * n > 250000)
  for (long t = 0; t < n_t; ++t) {
    const long i = targets.empty() ? t : targets[t];
    Vec3 a{0, 0, 0};
    double phi = 0;
    for (long k = 0; k < n; ++k)
      if (k != i) add_pair(x[i], x[k], m[k], H, inv_H, inv_H3, a, phi);
    for (int d = 0; d < 3; ++d) res.a[i][d] = settings.G * a[d];
    res.phi[i] = settings.G * phi;
  }
  res.pair_interactions = n_t * (n - 1);
  return res;
}

double potential_energy(const std::vector<double> &m, const Result &r) {
  double e = 0;
  for (size_t i = 0; i < m.size(); ++i) e += m[i] * r.phi[i];
  return 0.5 * e;
}

double timestep(const Vec3 &a, double eta, double epsilon) {
  const double an = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  return an > 0 ? std::sqrt(2. * eta * epsilon / an) : HUGE_VAL;
}

}  // namespace eoskit::gravity
