/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit planets: bracketed scalar root finding (GSL's Brent solver) and
 * GSL's error handler turned off around the planet code. */
#ifndef EOSKIT_PLANET_ROOTS_HPP
#define EOSKIT_PLANET_ROOTS_HPP

#include <cmath>
#include <type_traits>
#include <utility>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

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
 * zero): GSL's Brent solver (Brent 1973: inverse quadratic interpolation or
 * secant inside the bracket, bisection otherwise), the two known ends
 * passed in rather than evaluated again.  Stops when the bracket is
 * narrower than xtol_abs + xtol_rel |x| (gsl_root_test_interval), when
 * f(x) == 0, or after max_iter iterations. */
template <class F>
RootResult brent(F &&f, double a, double b, double fa, double fb, double xtol_abs,
                 double xtol_rel, int max_iter) {
  RootResult out;
  if (fa == 0.) return {a, 0., 0, true};
  if (fb == 0.) return {b, 0., 0, true};
  if ((fa > 0.) == (fb > 0.)) return out;
  if (b < a) {
    std::swap(a, b);
    std::swap(fa, fb);
  }
  struct Ctx {
    std::remove_reference_t<F> *f;
    double a, fa, b, fb, last_x, last_f;
  } ctx{&f, a, fa, b, fb, NAN, NAN};
  gsl_function G;
  G.function = [](double x, void *p) {
    Ctx &c = *static_cast<Ctx *>(p);
    const double v = x == c.a ? c.fa : x == c.b ? c.fb : (*c.f)(x);
    c.last_x = x;
    c.last_f = v;
    return v;
  };
  G.params = &ctx;
  const GslQuiet quiet;
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!s || gsl_root_fsolver_set(s, &G, a, b) != GSL_SUCCESS) {
    if (s) gsl_root_fsolver_free(s);
    return out;
  }
  for (int it = 1; it <= max_iter; ++it) {
    out.iterations = it;
    if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS) break;
    const double x = gsl_root_fsolver_root(s);
    const double lo = gsl_root_fsolver_x_lower(s), hi = gsl_root_fsolver_x_upper(s);
    const double fx = x == ctx.last_x ? ctx.last_f : f(x);
    out.x = x;
    out.fx = fx;
    if (fx == 0. || gsl_root_test_interval(lo, hi, xtol_abs, xtol_rel) == GSL_SUCCESS) {
      out.converged = true;
      break;
    }
  }
  gsl_root_fsolver_free(s);
  return out;
}

}  // namespace eoskit::planet

#endif /* EOSKIT_PLANET_ROOTS_HPP */
