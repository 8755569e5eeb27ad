/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit planets: the Keplerian impact orbit (see impact.hpp). */
#include "planet/impact.hpp"

#include <cmath>
#include <sstream>

#include <gsl/gsl_integration.h>

#include "eos/error.hpp"
#include "planet/profile.hpp"
#include "planet/roots.hpp"

namespace eoskit::planet {

namespace {

/* Time from r_c to r on a radial orbit of energy eps: the integral of
 * dr / sqrt(2 (eps + mu / r)) (integrable 1 / sqrt at an apoapsis). */
double radial_time(double mu, double eps, double r_c, double r) {
  if (r <= r_c) return 0.;
  struct P {
    double mu, eps;
  } par{mu, eps};
  gsl_function F;
  F.function = [](double x, void *p) {
    const P &q = *static_cast<P *>(p);
    const double v2 = 2. * (q.eps + q.mu / x);
    return v2 > 0. ? 1. / std::sqrt(v2) : 0.;
  };
  F.params = &par;
  gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
  double result = 0., err = 0.;
  {
    const GslQuiet quiet;
    gsl_integration_qags(&F, r_c, r, 0., 1e-12, 200, w, &result, &err);
  }
  gsl_integration_workspace_free(w);
  return result;
}

}  // namespace

double contact_speed_from_infinity(const ImpactGeometry &g, double v_inf) {
  const double mu = newton_G * (g.M_t + g.M_i), r_c = g.R_t + g.R_i;
  return std::sqrt(v_inf * v_inf + 2. * mu / r_c);
}

ImpactOrbit impact_orbit(const ImpactGeometry &g) {
  if (!(g.M_t > 0.) || !(g.M_i > 0.) || !(g.R_t > 0.) || !(g.R_i > 0.))
    throw Error(EOS_EINVAL, "impact: the masses and radii of both bodies must be > 0");
  if (!(g.b >= 0.) || !(g.b <= 1.))
    throw Error(EOS_EINVAL, "impact: impact parameter b = " + fmt6(g.b) +
                                " (expected 0 <= b = sin(angle) <= 1)");
  if (!(g.v_contact > 0.) || !std::isfinite(g.v_contact))
    throw Error(EOS_EINVAL, "impact: speed at contact " + fmt6(g.v_contact) + " m/s (expected > 0)");
  const double mu = newton_G * (g.M_t + g.M_i), r_c = g.R_t + g.R_i, r = g.separation;
  if (!(r >= r_c))
    throw Error(EOS_EINVAL, "impact: separation " + fmt6(r) + " m is below contact, R_t + R_i = " +
                                fmt6(r_c) + " m");
  const double v_c = g.v_contact;
  const double eps = 0.5 * v_c * v_c - mu / r_c, h = g.b * r_c * v_c;
  ImpactOrbit o;
  o.v_esc = std::sqrt(2. * mu / r_c);
  o.semi_major_axis = eps != 0. ? -mu / (2. * eps) : INFINITY;
  const double v2 = 2. * (eps + mu / r);
  if (eps < 0. && !(v2 > 0.))
    throw Error(EOS_EINVAL, "impact: separation " + fmt6(r) + " m is beyond the apoapsis " +
                                fmt6(2. * o.semi_major_axis) + " m of this bound orbit (v_c = " +
                                fmt6(v_c) + " m/s < v_esc = " + fmt6(o.v_esc) + " m/s)");
  const double v = std::sqrt(std::max(v2, 0.));
  if (h == 0.) { /* radial */
    o.eccentricity = 1.;
    o.position = {r, 0., 0.};
    o.velocity = {-v, 0., 0.};
    o.time_to_contact = radial_time(mu, eps, r_c, r);
    return o;
  }
  const double p = h * h / mu;
  const double e = std::sqrt(std::max(0., 1. + 2. * eps * h * h / (mu * mu)));
  o.eccentricity = e;
  if (e < 1e-12) {
    if (std::fabs(r - r_c) > 1e-9 * r_c)
      throw Error(EOS_EINVAL, "impact: a circular orbit at contact never reaches separation " +
                                  fmt6(r) + " m");
    o.position = {0., r_c, 0.};
    o.velocity = {-v_c, 0., 0.};
    return o;
  }
  if (e < 1. && r > p / (1. - e) * (1. + 1e-12))
    throw Error(EOS_EINVAL, "impact: separation " + fmt6(r) + " m is beyond the apoapsis " +
                                fmt6(p / (1. - e)) + " m of this bound orbit (v_c = " + fmt6(v_c) +
                                " m/s < v_esc = " + fmt6(o.v_esc) + " m/s)");
  auto anomaly = [&](double rr) { /* nu < 0: incoming */
    const double c = std::min(1., std::max(-1., (p / rr - 1.) / e));
    return -std::acos(c);
  };
  const double nu0 = anomaly(r), nuc = anomaly(r_c);
  auto pos = [&](double nu) {
    const double rr = p / (1. + e * std::cos(nu));
    return std::array<double, 2>{rr * std::cos(nu), rr * std::sin(nu)};
  };
  auto vel = [&](double nu) {
    return std::array<double, 2>{-mu / h * std::sin(nu), mu / h * (e + std::cos(nu))};
  };
  /* Rotate so that the contact velocity points along -x. */
  const auto Vc = vel(nuc);
  const double th = pi - std::atan2(Vc[1], Vc[0]);
  const double c = std::cos(th), s = std::sin(th);
  const auto P0 = pos(nu0), V0 = vel(nu0);
  o.position = {c * P0[0] - s * P0[1], s * P0[0] + c * P0[1], 0.};
  o.velocity = {c * V0[0] - s * V0[1], s * V0[0] + c * V0[1], 0.};
  /* Time from nu0 to nuc. */
  if (std::fabs(e - 1.) < 1e-9) {
    auto D = [](double nu) {
      const double d = std::tan(0.5 * nu);
      return d + d * d * d / 3.;
    };
    o.time_to_contact = 0.5 * std::sqrt(p * p * p / mu) * (D(nuc) - D(nu0));
  } else if (e < 1.) {
    const double a = p / (1. - e * e), n = std::sqrt(mu / (a * a * a));
    auto Mean = [&](double nu) {
      const double E = 2. * std::atan(std::sqrt((1. - e) / (1. + e)) * std::tan(0.5 * nu));
      return E - e * std::sin(E);
    };
    o.time_to_contact = (Mean(nuc) - Mean(nu0)) / n;
  } else {
    const double a = p / (e * e - 1.), n = std::sqrt(mu / (a * a * a));
    auto Mean = [&](double nu) {
      const double F = 2. * std::atanh(std::sqrt((e - 1.) / (e + 1.)) * std::tan(0.5 * nu));
      return e * std::sinh(F) - F;
    };
    o.time_to_contact = (Mean(nuc) - Mean(nu0)) / n;
  }
  return o;
}

}  // namespace eoskit::planet
