/* eoskit planets: bracketed scalar root finding (Brent 1973, "zeroin":
 * inverse quadratic interpolation or secant where it stays inside the
 * bracket and shrinks it fast enough, bisection otherwise). */
#ifndef EOSKIT_PLANET_ROOTS_HPP
#define EOSKIT_PLANET_ROOTS_HPP

#include <cmath>
#include <utility>

#include <gsl/gsl_errno.h>

namespace eoskit::planet {

/* GSL's abort-on-error handler off while alive: the planet code checks
 * every GSL status itself (single-threaded use). */
class GslQuiet {
 public:
  GslQuiet() : old_(gsl_set_error_handler_off()) {}
  ~GslQuiet() { gsl_set_error_handler(old_); }
  GslQuiet(const GslQuiet &) = delete;
  GslQuiet &operator=(const GslQuiet &) = delete;

 private:
  gsl_error_handler_t *old_;
};

struct RootResult {
  double x = NAN;  /* the root (the bracket end with the smaller |f|) */
  double fx = NAN;
  int iterations = 0;
  bool converged = false;
};

/* Root of f in [a, b] given fa = f(a), fb = f(b) of opposite signs (or one
 * zero).  Stops when the bracket is narrower than 2 (xtol_abs + xtol_rel
 * |x|), when f(x) == 0, or after max_iter evaluations. */
template <class F>
RootResult brent(F &&f, double a, double b, double fa, double fb, double xtol_abs,
                 double xtol_rel, int max_iter) {
  RootResult out;
  if (fa == 0.) return {a, 0., 0, true};
  if (fb == 0.) return {b, 0., 0, true};
  if ((fa > 0.) == (fb > 0.)) return out;
  double c = a, fc = fa, d = b - a, e = d;
  for (int it = 1; it <= max_iter; ++it) {
    if ((fb > 0.) == (fc > 0.)) { /* keep the root between b and c */
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::fabs(fc) < std::fabs(fb)) { /* b is the best estimate */
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol = xtol_abs + xtol_rel * std::fabs(b);
    const double m = 0.5 * (c - b);
    if (std::fabs(m) <= tol || fb == 0.) {
      out = {b, fb, it - 1, true};
      return out;
    }
    if (std::fabs(e) >= tol && std::fabs(fa) > std::fabs(fb)) {
      /* Interpolation: secant (two points) or inverse quadratic. */
      double p, q;
      const double s = fb / fa;
      if (a == c) {
        p = 2. * m * s;
        q = 1. - s;
      } else {
        const double qq = fa / fc, r = fb / fc;
        p = s * (2. * m * qq * (qq - r) - (b - a) * (r - 1.));
        q = (qq - 1.) * (r - 1.) * (s - 1.);
      }
      if (p > 0.)
        q = -q;
      else
        p = -p;
      if (2. * p < std::fmin(3. * m * q - std::fabs(tol * q), std::fabs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = m;
        e = m;
      }
    } else {
      d = m;
      e = m;
    }
    a = b;
    fa = fb;
    b += std::fabs(d) > tol ? d : (m > 0. ? tol : -tol);
    fb = f(b);
    out.iterations = it;
  }
  out.x = b;
  out.fx = fb;
  return out;
}

}  // namespace eoskit::planet

#endif /* EOSKIT_PLANET_ROOTS_HPP */
