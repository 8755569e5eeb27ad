/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit planets: particle placement and its SPH density error (see
 * particles.hpp). */
#include "planet/particles.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

#include "eos/error.hpp"
#include "eos/functions.hpp"
#include "planet/roots.hpp"
#include "sph/hydro.hpp"

namespace eoskit::planet {

namespace {

using Vec = std::array<double, 3>;

/* Uniform doubles in [0, 1) from the standard-specified mt19937_64, so a
 * seed gives the same particles everywhere. */
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : g_(seed) {}
  double operator()() { return (double)(g_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 g_;
};

/* A uniformly random rotation (Shoemake 1992: a unit quaternion from three
 * uniforms), as a matrix. */
std::array<double, 9> random_rotation(Uniform &U) {
  const double u1 = U(), u2 = 2. * pi * U(), u3 = 2. * pi * U();
  const double a = std::sqrt(1. - u1), b = std::sqrt(u1);
  const double w = a * std::sin(u2), x = a * std::cos(u2), y = b * std::sin(u3),
               z = b * std::cos(u3);
  return {1. - 2. * (y * y + z * z), 2. * (x * y - z * w),      2. * (x * z + y * w),
          2. * (x * y + z * w),      1. - 2. * (x * x + z * z), 2. * (y * z - x * w),
          2. * (x * z - y * w),      2. * (y * z + x * w),      1. - 2. * (x * x + y * y)};
}

/* n directions spread over the sphere: the spherical Fibonacci lattice;
 * 1, 2, 3, 4 points: centre, antipodes, equilateral triangle, tetrahedron. */
void directions(size_t n, std::vector<Vec> &out) {
  out.resize(n);
  if (n == 1) {
    out[0] = {0., 0., 0.};
  } else if (n == 2) {
    out[0] = {0., 0., 1.};
    out[1] = {0., 0., -1.};
  } else if (n == 3) {
    for (size_t i = 0; i < 3; ++i)
      out[i] = {std::cos(2. * pi * i / 3.), std::sin(2. * pi * i / 3.), 0.};
  } else if (n == 4) {
    const double c = 1. / std::sqrt(3.);
    out = {{c, c, c}, {c, -c, -c}, {-c, c, -c}, {-c, -c, c}};
  } else {
    const double golden = pi * (3. - std::sqrt(5.));
    for (size_t i = 0; i < n; ++i) {
      const double z = 1. - (2. * i + 1.) / (double)n;
      const double rxy = std::sqrt(std::max(0., 1. - z * z));
      const double phi = golden * (double)i;
      out[i] = {rxy * std::cos(phi), rxy * std::sin(phi), z};
    }
  }
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  const size_t k = std::min(v.size() - 1, (size_t)std::floor(q * (double)(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + (long)k, v.end());
  return v[k];
}

}  // namespace

ProfileInterpolator::ProfileInterpolator(const Profile &p) : p_(p) {
  const size_t n = p.r.size();
  if (n < 2 || p.layer.size() != n)
    throw Error(EOS_EINVAL, "profile: fewer than 2 rows, or rows without layers");
  for (size_t i = 0; i < n; ++i) {
    const size_t k = (size_t)p.layer[i];
    if (k >= first_.size()) {
      if (k != first_.size())
        throw Error(EOS_EINVAL, "profile: layers out of order at row " + std::to_string(i));
      first_.push_back(i);
      last_.push_back(i);
    }
    last_[k] = i;
  }
}

size_t ProfileInterpolator::layer_at(double r) const {
  for (size_t k = 0; k < num_layers(); ++k)
    if (r <= p_.r[last_[k]]) return k;
  return num_layers() - 1;
}

size_t ProfileInterpolator::segment(size_t k, double r) const {
  const auto b = p_.r.begin() + (long)first_[k], e = p_.r.begin() + (long)last_[k] + 1;
  size_t i = (size_t)(std::upper_bound(b, e, r) - p_.r.begin());
  if (i == 0) i = 1;
  i = std::min(std::max(i, first_[k] + 1), last_[k]);
  return i - 1; /* r in [r_i, r_{i+1}] */
}

double ProfileInterpolator::mass(size_t k, double r) const {
  if (first_[k] == last_[k]) return p_.m[first_[k]];
  const size_t i = segment(k, r);
  const double r0 = p_.r[i], r1 = p_.r[i + 1], h = r1 - r0;
  if (!(h > 0.)) return p_.m[i + 1];
  const double t = std::min(std::max((r - r0) / h, 0.), 1.);
  const double d0 = 4. * pi * r0 * r0 * p_.rho[i] * h,
               d1 = 4. * pi * r1 * r1 * p_.rho[i + 1] * h;
  const double t2 = t * t, t3 = t2 * t;
  return (2. * t3 - 3. * t2 + 1.) * p_.m[i] + (t3 - 2. * t2 + t) * d0 +
         (-2. * t3 + 3. * t2) * p_.m[i + 1] + (t3 - t2) * d1;
}

double ProfileInterpolator::radius(size_t k, double m) const {
  const size_t a = first_[k], b = last_[k];
  if (m <= p_.m[a]) return p_.r[a];
  if (m >= p_.m[b]) return p_.r[b];
  const auto it = std::upper_bound(p_.m.begin() + (long)a, p_.m.begin() + (long)b + 1, m);
  const size_t i = (size_t)(it - p_.m.begin()) - 1;
  const double r0 = p_.r[i], r1 = p_.r[std::min(i + 1, b)];
  if (!(r1 > r0)) return r0;
  auto f = [&](double r) { return mass(k, r) - m; };
  const RootResult res = brent(f, r0, r1, f(r0), f(r1), 1e-15 * r1, 1e-15, 100);
  return res.x;
}

double ProfileInterpolator::value(size_t k, const std::vector<double> &field, double r) const {
  if (first_[k] == last_[k]) return field[first_[k]];
  const size_t i = segment(k, r);
  const double r0 = p_.r[i], r1 = p_.r[i + 1];
  if (!(r1 > r0)) return field[i + 1];
  const double t = std::min(std::max((r - r0) / (r1 - r0), 0.), 1.);
  return (1. - t) * field[i] + t * field[i + 1];
}

Particles place_particles(const Profile &profile, const ParticleOptions &o) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.number < 1) throw Error(EOS_EINVAL, "particles: the number of particles must be >= 1");
  if (!(o.eta > 0.)) throw Error(EOS_EINVAL, "particles: resolution_eta must be > 0");
  const ProfileInterpolator ip(profile);
  const size_t L = ip.num_layers();
  const double M = profile.m.back();
  const double mp = M / (double)o.number;
  Particles out;
  out.x.reserve(o.number);
  Uniform U(o.seed);
  std::vector<Vec> dirs;

  size_t c_below = 0; /* particles inside the layer's bottom */
  for (size_t k = 0; k < L; ++k) {
    const size_t c_top =
        k + 1 == L ? o.number : (size_t)std::llround(profile.m[ip.last(k)] / mp);
    if (c_top <= c_below)
      throw Error(EOS_EINVAL, "particles: layer " + std::to_string(k + 1) + " (mass " +
                                  fmt6(profile.m[ip.last(k)] - profile.m[ip.first(k)]) +
                                  " kg) holds less than one particle of " + fmt6(mp) +
                                  " kg: use more particles");
    /* xi along the layer's rows (trapezoid), from its bottom. */
    const size_t a = ip.first(k), b = ip.last(k);
    std::vector<double> xi(b - a + 1, 0.);
    for (size_t i = a + 1; i <= b; ++i)
      xi[i - a] = xi[i - a - 1] + 0.5 * (std::cbrt(profile.rho[i - 1] / mp) +
                                         std::cbrt(profile.rho[i] / mp)) *
                                      (profile.r[i] - profile.r[i - 1]);
    auto xi_at = [&](double r) {
      const size_t i = (size_t)(std::upper_bound(profile.r.begin() + (long)a,
                                                 profile.r.begin() + (long)b + 1, r) -
                                profile.r.begin());
      if (i <= a) return 0.;
      if (i > b) return xi.back();
      const double r0 = profile.r[i - 1], r1 = profile.r[i];
      const double t = r1 > r0 ? (r - r0) / (r1 - r0) : 1.;
      return xi[i - 1 - a] + t * (xi[i - a] - xi[i - 1 - a]);
    };
    auto r_of_xi = [&](double x) {
      const size_t i = (size_t)(std::upper_bound(xi.begin(), xi.end(), x) - xi.begin());
      if (i == 0) return profile.r[a];
      if (i >= xi.size()) return profile.r[b];
      const double t = xi[i] > xi[i - 1] ? (x - xi[i - 1]) / (xi[i] - xi[i - 1]) : 1.;
      return profile.r[a + i - 1] + t * (profile.r[a + i] - profile.r[a + i - 1]);
    };
    const double ra = ip.radius(k, (double)c_below * mp), rb = ip.radius(k, (double)c_top * mp);
    const double xa = xi_at(ra), xb = xi_at(rb);
    const size_t K = std::max<long>(1, std::lround(xb - xa));
    std::vector<size_t> edge(K + 1);
    edge[0] = c_below;
    edge[K] = c_top;
    for (size_t j = 1; j < K; ++j) {
      const double r = r_of_xi(xa + (xb - xa) * (double)j / (double)K);
      const long c = std::llround(ip.mass(k, r) / mp);
      edge[j] = (size_t)std::min<long>(std::max<long>(c, (long)edge[j - 1]), (long)c_top);
    }
    for (size_t j = 0; j < K; ++j) {
      const size_t n = edge[j + 1] - edge[j];
      if (n == 0) continue;
      ++out.num_shells;
      const double r = ip.radius(k, ((double)edge[j] + 0.5 * (double)n) * mp);
      directions(n, dirs);
      const auto Q = random_rotation(U);
      const double rho = ip.value(k, profile.rho, r);
      const double u = ip.value(k, profile.u, r), T = ip.value(k, profile.T, r);
      const double s = ip.value(k, profile.s, r), P = ip.value(k, profile.P, r);
      const double h = o.eta * std::cbrt(mp / rho);
      for (const Vec &d : dirs) {
        out.x.push_back({r * (Q[0] * d[0] + Q[1] * d[1] + Q[2] * d[2]),
                         r * (Q[3] * d[0] + Q[4] * d[1] + Q[5] * d[2]),
                         r * (Q[6] * d[0] + Q[7] * d[1] + Q[8] * d[2])});
        out.m.push_back(mp);
        out.h.push_back(h);
        out.rho.push_back(rho);
        out.u.push_back(u);
        out.T.push_back(T);
        out.s.push_back(s);
        out.P.push_back(P);
        out.mat_id.push_back(profile.mat_id[ip.last(k)]);
        out.layer.push_back((int)k);
      }
    }
    c_below = c_top;
  }
  out.v.assign(out.x.size(), Vec{0., 0., 0.});
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::vector<DensityError> density_error(const Profile &profile,
                                        const std::vector<std::array<double, 3>> &x,
                                        const std::vector<double> &m, std::vector<double> h,
                                        double eta, double *seconds) {
  const ProfileInterpolator ip(profile);
  const size_t n = x.size();
  if (m.size() != n || h.size() != n)
    throw Error(EOS_EINVAL, "density check: positions, masses and smoothing lengths differ in "
                            "length");
  sph::SphSettings settings;
  settings.eta = eta;
  sph::Domain domain;
  domain.dim = 3;
  domain.periodic = false;
  sph::Hydro hydro(settings, domain);
  std::vector<sph::Vec3> v(n, sph::Vec3{0., 0., 0.});
  std::vector<long long> id(n);
  for (size_t i = 0; i < n; ++i) id[i] = (long long)i;
  sph::HydroFields f;
  const auto t0 = std::chrono::steady_clock::now();
  hydro.density(x, v, m, h, id, f);
  if (seconds)
    *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const size_t L = ip.num_layers();
  std::vector<double> bounds;
  for (size_t k = 0; k < L; ++k) bounds.push_back(profile.r[ip.last(k)]);
  std::vector<std::vector<double>> all(L), inner(L), signed_inner(L);
  const double gamma = hydro.kernel().gamma();
  for (size_t i = 0; i < n; ++i) {
    const double r = std::sqrt(x[i][0] * x[i][0] + x[i][1] * x[i][1] + x[i][2] * x[i][2]);
    const size_t k = ip.layer_at(r);
    const double want = ip.value(k, profile.rho, std::min(r, bounds.back()));
    const double e = f.rho[i] / want - 1.;
    all[k].push_back(std::fabs(e));
    const double H = gamma * h[i];
    bool interior = true;
    for (double rb : bounds) interior = interior && std::fabs(r - rb) > H;
    if (interior) {
      inner[k].push_back(std::fabs(e));
      signed_inner[k].push_back(e);
    }
  }
  std::vector<DensityError> out(L);
  for (size_t k = 0; k < L; ++k) {
    DensityError &d = out[k];
    d.layer = k;
    d.mat_id = profile.mat_id[ip.last(k)];
    d.count = all[k].size();
    d.interior_count = inner[k].size();
    d.median = quantile(all[k], 0.5);
    d.p95 = quantile(all[k], 0.95);
    d.interior_median = quantile(inner[k], 0.5);
    d.interior_p95 = quantile(inner[k], 0.95);
    d.interior_bias = quantile(signed_inner[k], 0.5);
  }
  return out;
}

double sound_crossing_time(const Profile &p) {
  const size_t n = p.r.size();
  std::vector<double> slowness(n);
  for (size_t k = 0; k < n; ++k) {
    const double c =
        eos_call<gas_soundspeed_from_internal_energy>((float)p.rho[k], (float)p.u[k], p.mat_id[k]);
    if (!(c > 0.) || !std::isfinite(c)) {
      std::ostringstream msg;
      msg << "planet: sound-crossing time: no sound speed at r = " << p.r[k]
          << " m (MaterialID " << p.mat_id[k] << ", rho = " << p.rho[k] << ", u = " << p.u[k]
          << ")";
      throw Error(EOS_EDOM, msg.str());
    }
    slowness[k] = 1. / c;
  }
  double t = 0.;
  for (size_t k = 1; k < n; ++k) t += 0.5 * (slowness[k] + slowness[k - 1]) * (p.r[k] - p.r[k - 1]);
  return t;
}

RadialMatch radial_match(const Profile &profile, const std::vector<Vec> &x,
                         const std::vector<Vec> &v, const std::vector<double> &m,
                         const std::vector<double> &rho, const std::vector<double> &h,
                         const std::vector<int> &mat_id) {
  const size_t N = x.size();
  const ProfileInterpolator I(profile);
  double M = 0.;
  Vec xc = {0., 0., 0.}, vc = {0., 0., 0.};
  for (size_t i = 0; i < N; ++i) {
    M += m[i];
    for (int d = 0; d < 3; ++d) {
      xc[d] += m[i] * x[i][d];
      vc[d] += m[i] * v[i][d];
    }
  }
  for (int d = 0; d < 3; ++d) {
    xc[d] /= M;
    vc[d] /= M;
  }
  RadialMatch out;
  std::vector<double> err, signed_err;
  double v2 = 0.;
  for (size_t i = 0; i < N; ++i) {
    double r2 = 0., w2 = 0.;
    for (int d = 0; d < 3; ++d) {
      r2 += (x[i][d] - xc[d]) * (x[i][d] - xc[d]);
      w2 += (v[i][d] - vc[d]) * (v[i][d] - vc[d]);
    }
    v2 += m[i] * w2;
    const double r = std::sqrt(r2);
    if (r >= profile.radius - h[i]) continue;
    /* The layer of the particle's material (nearest to r when several). */
    size_t k = I.layer_at(r);
    if (profile.mat_id[I.first(k)] != mat_id[i]) {
      size_t best = k;
      double gap = INFINITY;
      for (size_t j = 0; j < I.num_layers(); ++j) {
        if (profile.mat_id[I.first(j)] != mat_id[i]) continue;
        const double lo = profile.r[I.first(j)], hi = profile.r[I.last(j)];
        const double g = r < lo ? lo - r : (r > hi ? r - hi : 0.);
        if (g < gap) {
          gap = g;
          best = j;
        }
      }
      if (!std::isfinite(gap)) continue; /* a material the profile lacks */
      k = best;
    }
    const double rk = std::clamp(r, profile.r[I.first(k)], profile.r[I.last(k)]);
    const double e = rho[i] / I.value(k, profile.rho, rk) - 1.;
    err.push_back(std::fabs(e));
    signed_err.push_back(e);
  }
  out.count = err.size();
  if (!err.empty()) {
    out.median = quantile(err, 0.5);
    out.p95 = quantile(err, 0.95);
    out.bias = quantile(signed_err, 0.5);
  }
  out.rms_speed = std::sqrt(v2 / M);
  out.v_esc = std::sqrt(2. * newton_G * profile.mass / profile.radius);
  return out;
}

}  // namespace eoskit::planet
