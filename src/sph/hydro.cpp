/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit SPH: density, equation of state and forces (see hydro.hpp). */
#include "hydro.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <omp.h>

#include "eos/error.hpp"
#include "eos/functions.hpp"

namespace eoskit::sph {

void HydroFields::resize(size_t n) {
  for (auto *v : {&rho, &rho_dh, &f, &div_v, &curl_v, &P, &c, &balsara, &du_dt, &h_dt, &v_sig})
    v->resize(n);
  a.resize(n);
  num_ngb.resize(n);
}

Hydro::Hydro(const SphSettings &settings, const Domain &domain)
    : s_(settings), domain_(domain), kernel_(settings.kernel, domain.dim) {
  if (domain.periodic)
    for (int d = 0; d < domain.dim; ++d)
      half_box_min_ = std::min(half_box_min_, 0.5 * domain.box[d]);
}

bool Hydro::use_threads(size_t N) const {
  double ngb = mean_ngb_;
  if (!(ngb > 0.)) {
    const double H = kernel_.gamma() * s_.eta;
    const int d = domain_.dim;
    ngb = d == 1 ? 2. * H : d == 2 ? 3.14159265358979 * H * H : 4.18879020478639 * H * H * H;
  }
  return use_threads_for((double)N * std::max(ngb, 1.));
}

namespace {

/* Failure inside a parallel loop: the lowest particle index wins, so the
 * message does not depend on the thread schedule. */
struct FirstFailure {
  size_t index = (size_t)-1;
  std::string message;
  void record(size_t i, const std::string &msg) {
#pragma omp critical(eoskit_sph_failure)
    if (i < index) {
      index = i;
      message = msg;
    }
  }
  void raise(int status) const {
    if (index != (size_t)-1) throw Error(status, message);
  }
};

void atomic_max(std::atomic<double> &a, double v) {
  double cur = a.load(std::memory_order_relaxed);
  while (cur < v && !a.compare_exchange_weak(cur, v, std::memory_order_relaxed)) {
  }
}

}  // namespace

void Hydro::density(const std::vector<Vec3> &x, const std::vector<Vec3> &v,
                    const std::vector<double> &m, std::vector<double> &h,
                    const std::vector<long long> &id, HydroFields &out) {
  with_fixed_kernel(s_.kernel, domain_.dim,
                    [&](auto k) { density_impl<decltype(k)>(x, v, m, h, id, out); });
}

template <class K>
void Hydro::density_impl(const std::vector<Vec3> &x, const std::vector<Vec3> &v,
                         const std::vector<double> &m, std::vector<double> &h,
                         const std::vector<long long> &id, HydroFields &out) {
  constexpr int dim = K::dim;
  constexpr double gam = K::gamma;
  const size_t N = x.size();
  const double root = kernel_.root();
  const double eta_d = pow_dim(s_.eta, dim);
  out.resize(N);
  if (N == 0) return;

  /* The grid: cells of 0.7 of the smallest kernel support (capped at ~2N
   * cells by the grid itself).  0.5 and 1.0 were 5-10 % slower on Sod 3D
   * and the planar impact. */
  double h_lo = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < N; ++i) {
    h[i] = std::clamp(h[i], s_.h_min, s_.h_max);
    h_lo = std::min(h_lo, h[i]);
  }
  if (!(h_lo > 0.) || !std::isfinite(h_lo)) {
    for (size_t i = 0; i < N; ++i)
      if (!(h[i] > 0.) || !std::isfinite(h[i])) {
        std::ostringstream msg;
        msg << "sph: particle " << i << " (ID " << id[i] << ") has smoothing length " << h[i]
            << " (expected a positive finite number)";
        throw Error(EOS_EINVAL, msg.str());
      }
  }
  grid_.build(x, domain_, std::min(0.7 * gam * h_lo, half_box_min_));
  const std::vector<size_t> &order = grid_.order();
  const bool threads = use_threads(N);

  /* Masses and velocities in entry order (the neighbour loops read them
   * contiguously). */
  sorted_m_.resize(N);
  sorted_v_.resize(N);
  if (reach_size_ != N) {
    reach_.reset(new std::atomic<double>[N]);
    reach_long_.reset(new std::atomic<double>[N]);
    reach_size_ = N;
  }
#pragma omp parallel for schedule(static) if (threads)
  for (size_t e = 0; e < N; ++e) {
    sorted_m_[e] = m[order[e]];
    sorted_v_[e] = v[order[e]];
    reach_[e].store(0., std::memory_order_relaxed);
    reach_long_[e].store(0., std::memory_order_relaxed);
  }
  /* The long threshold, from the first guesses (deterministic). */
  std::vector<double> hs(h);
  std::nth_element(hs.begin(), hs.begin() + (long)(N / 2), hs.end());
  const double h_long = long_h_ratio * hs[N / 2];
  long_.clear();

  /* A periodic kernel may not reach beyond half the box (minimum image). */
  const double h_cap = std::min(s_.h_max, 0.999 * half_box_min_ / gam);
  FirstFailure failure;
  long total_iter = 0, total_ngb = 0;
  int max_iter = 0;

#pragma omp parallel reduction(+ : total_iter, total_ngb) reduction(max : max_iter) if (threads)
  {
    NeighbourList list;
    std::vector<double> cr, cm; /* r and m of the candidates */
    std::vector<size_t> my_long;
#pragma omp for schedule(dynamic, 64) nowait
    for (size_t k = 0; k < N; ++k) {
      const size_t i = order[k];
      const double mi = m[i];
      double hi = std::min(h[i], h_cap);
      double lo = 0., up = std::numeric_limits<double>::infinity();
      double R = 0.;
      /* Candidates within 1.05 H: h rarely grows more in one step (1.15 was
       * 7 % slower on Sod 3D; a larger h gathers again). */
      auto gather = [&](double radius) {
        R = std::min(radius, half_box_min_);
        list.clear();
        grid_.collect_within(x[i], R, k, list);
        if (cr.size() < list.n) {
          cr.resize(list.e.size());
          cm.resize(list.e.size());
        }
        for (size_t n = 0; n < list.n; ++n) {
          cr[n] = std::sqrt(list.r2[n]);
          cm[n] = sorted_m_[list.e[n]];
        }
      };
      gather(1.05 * gam * hi);
      bool done = false;
      int it = 0;
      double rho = 0., rho_dh = 0.;
      for (; it < s_.max_h_iterations && !done; ++it) {
        if (gam * hi > R) gather(1.05 * gam * hi);
        const double inv_H = 1. / (gam * hi);
        double n_sum = mi * root, dn_sum = -dim * mi * root, dn_dh_r = 0.;
        for (size_t n = 0; n < list.n; ++n) {
          const double x_n = cr[n] * inv_H, u = gam * x_n, mj = cm[n];
          double w, dw;
          K::deval_x(x_n, w, dw); /* zero beyond the support */
          n_sum += mj * w;
          dn_sum -= mj * (dim * w + u * dw);
          dn_dh_r -= mj * u * dw; /* h d(sum m w)/dh */
        }
        const double h_d = pow_dim(hi, dim);
        rho = n_sum / h_d;
        rho_dh = dn_sum / (h_d * hi);
        /* F(h) = rho h^d / eta^d - m, increasing in h. */
        const double F = n_sum / eta_d - mi;
        const double dF = dn_dh_r / (eta_d * hi);
        if (F < 0.)
          lo = std::max(lo, hi);
        else
          up = std::min(up, hi);
        double h_new = (dF > 0.) ? hi - F / dF : -1.;
        if (!(h_new > lo && h_new < up)) {
          /* Newton left the bracket: bisect (or expand / shrink it). */
          if (std::isfinite(up) && lo > 0.)
            h_new = std::sqrt(lo * up);
          else if (std::isfinite(up))
            h_new = 0.5 * up;
          else
            h_new = 2. * lo;
        }
        if (F < 0. && hi >= h_cap && h_cap < s_.h_max) {
          std::ostringstream msg;
          msg << "sph: the kernel support of particle " << i << " (ID " << id[i]
              << ") would exceed half the periodic box (" << half_box_min_
              << "): too few particles for SPH:resolution_eta, or set SPH:h_max";
          failure.record(i, msg.str());
          break;
        }
        if (h_new >= s_.h_max && F < 0. && hi >= s_.h_max) {
          done = true; /* the ceiling: accept h_max */
        } else if (h_new <= s_.h_min && F > 0. && hi <= s_.h_min) {
          done = true; /* the floor: accept h_min */
        } else if (std::fabs(h_new - hi) < s_.h_tolerance * hi) {
          done = true; /* rho is that of hi, which is converged */
        } else {
          hi = std::clamp(h_new, s_.h_min, h_cap);
        }
      }
      total_iter += it;
      max_iter = std::max(max_iter, it);
      if (!done) {
        std::ostringstream msg;
        msg << "sph: the smoothing length of particle " << i << " (ID " << id[i]
            << ") did not converge in " << s_.max_h_iterations
            << " iterations (SPH:max_ghost_iterations; h = " << hi << ", rho = " << rho
            << ", bracket [" << lo << ", " << up << "])";
        failure.record(i, msg.str());
        continue;
      }
      h[i] = hi;
      out.rho[i] = rho;
      out.rho_dh[i] = rho_dh;
      /* grad-h term, ignored at the h_max ceiling and when ill-conditioned. */
      const double omega = 1. + hi * rho_dh / (dim * rho);
      out.f[i] = (hi >= 0.999 * s_.h_max || omega < 1e-4) ? 1. : 1. / omega;

      /* Velocity divergence and curl at the converged h; reach of the
       * neighbours for the force search. */
      const double inv_h = 1. / hi, H = gam * hi;
      const Vec3 &vi = sorted_v_[k];
      double div = 0., rot[3] = {0., 0., 0.};
      int ngb = 0;
      const bool is_long = hi > h_long;
      if (is_long) my_long.push_back(k);
      std::atomic<double> *reach = is_long ? reach_long_.get() : reach_.get();
      atomic_max(reach[k], H);
      for (size_t n = 0; n < list.n; ++n) {
        const double r = cr[n], u = r * inv_h;
        if (u >= gam) continue;
        ++ngb;
        const size_t e = list.e[n];
        atomic_max(reach[e], H);
        double w, dw;
        K::deval_x(u * K::inv_gamma, w, dw);
        const Vec3 &vj = sorted_v_[e];
        const double dv[3] = {vi[0] - vj[0], vi[1] - vj[1], vi[2] - vj[2]};
        const double dx[3] = {list.dx[n], list.dy[n], list.dz[n]};
        const double fac = r > 0. ? cm[n] * dw / r : 0.;
        div -= fac * (dv[0] * dx[0] + dv[1] * dx[1] + dv[2] * dx[2]);
        rot[0] += fac * (dv[1] * dx[2] - dv[2] * dx[1]);
        rot[1] += fac * (dv[2] * dx[0] - dv[0] * dx[2]);
        rot[2] += fac * (dv[0] * dx[1] - dv[1] * dx[0]);
      }
      const double norm = 1. / (pow_dim(hi, dim) * hi * rho);
      out.div_v[i] = div * norm;
      out.curl_v[i] = std::sqrt(rot[0] * rot[0] + rot[1] * rot[1] + rot[2] * rot[2]) * norm;
      out.num_ngb[i] = ngb;
      total_ngb += ngb;
    }
#pragma omp critical(eoskit_sph_long)
    long_.insert(long_.end(), my_long.begin(), my_long.end());
  }
  failure.raise(EOS_ENOCONV);
  build_long_grid(x, h);
  mean_iter_ = (double)total_iter / (double)N;
  mean_ngb_ = (double)total_ngb / (double)N;
  max_iter_ = max_iter;
}

void Hydro::build_long_grid(const std::vector<Vec3> &x, const std::vector<double> &h) {
  const std::vector<size_t> &order = grid_.order();
  std::sort(long_.begin(), long_.end());
  if (long_.empty()) {
    is_long_.clear();
    return;
  }
  is_long_.assign(order.size(), 0);
  std::vector<Vec3> xl(long_.size());
  double h_lo = std::numeric_limits<double>::infinity();
  for (size_t b = 0; b < long_.size(); ++b) {
    is_long_[long_[b]] = 1;
    xl[b] = x[order[long_[b]]];
    h_lo = std::min(h_lo, h[order[long_[b]]]);
  }
  long_grid_.build(xl, domain_, std::min(0.7 * kernel_.gamma() * h_lo, half_box_min_));
  const std::vector<size_t> &lorder = long_grid_.order();
  long_entry_.resize(lorder.size());
  for (size_t e = 0; e < lorder.size(); ++e) long_entry_[e] = long_[lorder[e]];
}

void Hydro::collect_force_candidates(size_t k, const Vec3 &xk, double radius,
                                     NeighbourList &list) const {
  list.clear();
  grid_.collect_within(xk, radius, k, list);
  if (long_.empty()) return;
  size_t n = 0;
  for (size_t c = 0; c < list.n; ++c) {
    const bool keep = !is_long_[list.e[c]];
    list.move(n, c);
    n += keep;
  }
  list.n = n;
  const double R = reach_long_[k].load(std::memory_order_relaxed);
  if (!(R > 0.)) return;
  long_grid_.collect_within(xk, std::min(R, half_box_min_), (size_t)-1, list);
  size_t m = n;
  for (size_t c = n; c < list.n; ++c) {
    list.e[c] = long_entry_[list.e[c]];
    const bool keep = list.e[c] != k;
    list.move(m, c);
    m += keep;
  }
  list.n = m;
}

double Hydro::equation_of_state(const std::vector<double> &u,
                                const std::vector<int> &mat_id,
                                const std::vector<double> &h, HydroFields &out) const {
  const size_t N = u.size();
  const double t0 = omp_get_wtime();
#pragma omp parallel for schedule(static) if (use_threads(N))
  for (size_t i = 0; i < N; ++i) {
    const float rho = (float)out.rho[i], ui = (float)u[i];
    const int mat = mat_id[i];
    out.P[i] = eos_call<gas_pressure_from_internal_energy>(rho, ui, mat);
    out.c[i] = eos_call<gas_soundspeed_from_internal_energy>(rho, ui, mat);
  }
  const double t_eos = omp_get_wtime() - t0;
  const double alpha = s_.alpha;
#pragma omp parallel for schedule(static) if (use_threads(N))
  for (size_t i = 0; i < N; ++i) {
    const double adiv = std::fabs(out.div_v[i]);
    const double den = adiv + out.curl_v[i] + 1e-4 * out.c[i] / h[i];
    out.balsara[i] = den > 0. ? alpha * adiv / den : 0.;
  }
  return t_eos;
}

void Hydro::forces(const std::vector<Vec3> &x, const std::vector<Vec3> &v,
                   const std::vector<double> &m, const std::vector<double> &h,
                   HydroFields &out) const {
  with_fixed_kernel(s_.kernel, domain_.dim,
                    [&](auto k) { forces_impl<decltype(k)>(x, v, m, h, out); });
}

template <class K>
void Hydro::forces_impl(const std::vector<Vec3> &x, const std::vector<Vec3> &v,
                        const std::vector<double> &m, const std::vector<double> &h,
                        HydroFields &out) const {
  constexpr int dim = K::dim;
  constexpr double gam = K::gamma;
  const double beta = s_.beta;
  const size_t N = x.size();
  const std::vector<size_t> &order = grid_.order();
  const bool threads = use_threads(N);

  /* What the pair terms need of the neighbour, in entry order. */
  sources_.resize(N);
#pragma omp parallel for schedule(static) if (threads)
  for (size_t e = 0; e < N; ++e) {
    const size_t j = order[e];
    ForceSource &s = sources_[e];
    const double hj = h[j], rho = out.rho[j];
    s.v = v[j];
    s.inv_H = 1. / (gam * hj);
    s.inv_h_d1 = 1. / (pow_dim(hj, dim) * hj);
    s.H2 = gam * hj * gam * hj;
    s.m = m[j];
    s.c = out.c[j];
    s.rho = rho;
    s.balsara = out.balsara[j];
    s.pfr2 = out.P[j] * out.f[j] / (rho * rho);
    s.m_over_rho = m[j] / rho;
    s.fv = s_.visc_grad_h ? out.f[j] : 1.;
  }

#pragma omp parallel if (threads)
  {
    NeighbourList list;
#pragma omp for schedule(dynamic, 64)
    for (size_t k = 0; k < N; ++k) {
      const size_t i = order[k];
      const ForceSource &si = sources_[k];
      const double hi = h[i], inv_Hi = si.inv_H, inv_hi_d1 = si.inv_h_d1;
      const double Hi2 = si.H2;
      const double rhoi = si.rho, ci = si.c, bi = si.balsara, pi = si.pfr2, fvi = si.fv;
      const Vec3 &vi = si.v;
      double ax = 0., ay = 0., az = 0., du = 0., hdt = 0., vsig = 2. * ci;
      collect_force_candidates(
          k, x[i], std::max(gam * hi, reach_[k].load(std::memory_order_relaxed)), list);
      /* Branch-free: a candidate outside both supports has zero kernel
       * gradients and is kept out of v_sig by the mask. */
      for (size_t n = 0; n < list.n; ++n) {
        const ForceSource &sj = sources_[list.e[n]];
        const double dx[3] = {list.dx[n], list.dy[n], list.dz[n]}, r2 = list.r2[n];
        const bool pair = r2 < Hi2 || r2 < sj.H2;
        const double r = std::sqrt(r2), r_inv = 1. / r;
        double wi, wi_dx, wj, wj_dx;
        K::deval_x(r * inv_Hi, wi, wi_dx);
        K::deval_x(r * sj.inv_H, wj, wj_dx);
        const double wi_dr = wi_dx * inv_hi_d1;
        const double wj_dr = wj_dx * sj.inv_h_d1;
        const double dvdr =
            (vi[0] - sj.v[0]) * dx[0] + (vi[1] - sj.v[1]) * dx[1] + (vi[2] - sj.v[2]) * dx[2];
        const double mu = std::min(dvdr, 0.) * r_inv;
        const double vs = ci + sj.c - beta * mu;
        const double rho_ij = 0.5 * (rhoi + sj.rho);
        const double visc = -0.25 * vs * mu * (bi + sj.balsara) / rho_ij;
        const double visc_acc = 0.5 * visc * (fvi * wi_dr + sj.fv * wj_dr) * r_inv;
        const double acc = (pi * wi_dr + sj.pfr2 * wj_dr) * r_inv + visc_acc;
        const double mj = sj.m;
        ax -= mj * acc * dx[0];
        ay -= mj * acc * dx[1];
        az -= mj * acc * dx[2];
        du += mj * (pi * dvdr * r_inv * wi_dr + 0.5 * visc_acc * dvdr);
        hdt -= sj.m_over_rho * dvdr * r_inv * wi_dr;
        vsig = std::max(vsig, pair ? vs : 0.);
      }
      out.a[i] = {ax, ay, az};
      out.du_dt[i] = du;
      out.h_dt[i] = hdt * hi / dim;
      out.v_sig[i] = vsig;
    }
  }
}

double Hydro::timestep(const std::vector<double> &h, const HydroFields &f,
                       size_t *which) const {
  double dt = std::numeric_limits<double>::infinity();
  size_t arg = 0;
  const double fac = 2. * s_.cfl * kernel_.gamma();
  for (size_t i = 0; i < h.size(); ++i) {
    const double dti = fac * h[i] / f.v_sig[i];
    if (dti < dt) {
      dt = dti;
      arg = i;
    }
  }
  if (which) *which = arg;
  return dt;
}

}  // namespace eoskit::sph
