/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit planets: the hydrostatic profile solver (see profile.hpp). */
#include "planet/profile.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "eos/error.hpp"
#include "planet/roots.hpp"

namespace eoskit::planet {

namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

}  // namespace

/* ln P(rho) - ln P over x = ln rho, bracketed outward from the hint in steps
 * that double from 1e-3, then Brent to 1e-10 in ln rho (the kernels are
 * float: rho itself is resolved to ~6e-8). */
double Relation::density(double P, double hint) const {
  if (!(P > 0.) || !(hint > 0.) || !std::isfinite(P)) return nan_value;
  const double lnP = std::log(P);
  auto f = [&](double x) {
    const double p = pressure(std::exp(x));
    if (!(p > 0.)) return -std::numeric_limits<double>::infinity();
    return std::isfinite(p) ? std::log(p) - lnP : std::numeric_limits<double>::infinity();
  };
  const double x0 = std::log(hint);
  const double f0 = f(x0);
  if (f0 == 0.) return hint;
  if (std::isnan(f0)) return nan_value;
  const double dir = f0 < 0. ? 1. : -1.;
  double xa = x0, fa = f0, step = 1e-3;
  constexpr double max_span = 6.91; /* ln 1e3 */
  while (true) {
    const double xb = x0 + dir * std::min(step, max_span);
    const double fb = f(xb);
    if (std::isnan(fb)) return nan_value;
    if ((fb > 0.) != (fa > 0.) || fb == 0.) {
      const RootResult r = brent(f, xa, xb, fa, fb, 1e-10, 0., 100);
      return r.converged ? std::exp(r.x) : nan_value;
    }
    if (step >= max_span) return nan_value;
    xa = xb;
    fa = fb;
    step *= 2.;
  }
}

std::string layer_name(const ProfileSpec &spec, size_t layer) {
  std::string s = "layer " + std::to_string(layer + 1);
  if (layer < spec.layers.size() && spec.layers[layer].relation)
    s += " (" + spec.layers[layer].relation->describe() + ")";
  return s;
}

namespace {

/* ---------------------------------------------------------------------- */
/* One inward integration of a trial.                                     */

enum class BoundaryKind { radius, mass, unknown };

/* Inner boundary k lies between layer k and layer k + 1. */
struct Boundary {
  BoundaryKind kind = BoundaryKind::unknown;
  double value = 0.; /* radius (m) or enclosed mass (kg) */
};

struct Trial {
  double R = 0., M = 0.;
  std::vector<Boundary> inner;
};

struct Outcome {
  enum Kind { centre, ran_out, overflow } kind = centre;
  /* The mass left at the stop radius minus what a ball of the local density
   * holds there: 0 for a consistent trial, continuous across the switch
   * from "ran out" to "reached the centre". */
  double residual = 0.;
  double moment_of_inertia = 0.; /* I / (M R^2) */
  bool inverted = false;
  std::string inversion;  /* message, when inverted */
  std::string stop_note;  /* why an overflow stopped */
  double r_centre = 0.;   /* where the series took over */
  std::vector<double> boundary_r, boundary_m;
  long steps = 0, rhs_calls = 0;
};

/* rho(P) of an anchored layer: its Relation directly (step 0), or a
 * monotone cubic (Steffen 1990) of ln rho against ln P through nodes
 * Delta ln rho = step apart from the layer's top density, added in
 * chunks as the integration reaches higher pressures.  The nodes cost one
 * P(rho) each; the direct form costs a root search per call. */
class LayerDensity {
 public:
  /* A table for `rel` anchored at (P_top, T_top); kept as it is when the
   * anchor is the one of the last call (the outer layer of every trial). */
  void reset(const Relation *rel, double rho_top, double step, double P_top, double T_top) {
    if (rel == rel_ && step == step_ && P_top == P_key_ && T_top == T_key_ && !x_.empty()) {
      last_ = 0;
      return;
    }
    P_key_ = P_top;
    T_key_ = T_top;
    rel_ = rel;
    step_ = step;
    x_.clear();
    y_.clear();
    d_.clear();
    last_ = 0;
    tried_ = 0;
    dead_end_ = false;
    note_.clear();
    if (step_ > 0.) {
      x0_ = std::log(rho_top);
      x_max_ = std::log(rho_top) + 100.; /* a bound on the nodes, not a physical one */
      extend();
    }
  }
  const Relation &relation() const { return *rel_; }
  /* Why the table stopped ("" if it did not). */
  const std::string &note() const { return note_; }
  double operator()(double P, double hint) {
    if (step_ <= 0.) return rel_->density(P, hint);
    const double y = std::log(P);
    /* The last segment's slope at its end changes when the table grows:
     * extend before using it, so that rho(P) does not depend on which
     * trials came before. */
    while (!dead_end_ && (y_.size() < 3 || y >= y_[y_.size() - 2])) extend();
    if (y > y_.back() || y_.size() < 2) return nan_value;
    if (y < y_.front()) return rel_->density(P, hint);
    size_t i = std::min(last_, y_.size() - 2);
    while (i > 0 && y < y_[i]) --i;
    while (i + 2 < y_.size() && y >= y_[i + 1]) ++i;
    last_ = i;
    const double h = y_[i + 1] - y_[i], t = (y - y_[i]) / h, t2 = t * t, t3 = t2 * t;
    const double x = (2. * t3 - 3. * t2 + 1.) * x_[i] + (t3 - 2. * t2 + t) * h * d_[i] +
                     (-2. * t3 + 3. * t2) * x_[i + 1] + (t3 - t2) * h * d_[i + 1];
    return std::exp(x);
  }

 private:
  /* Adds up to 256 nodes.  A density whose P does not exceed the last
   * node's is skipped (a plateau or dip of P(rho): the density jumps across
   * it at constant P, as at a phase transition); the table ends for good
   * where P has not grown over 0.2 in ln rho. */
  void extend() {
    const size_t n0 = x_.size();
    for (int k = 0; k < 256 && !dead_end_;) {
      const double x = x0_ + step_ * (double)(++tried_ - 1);
      const double P = rel_->pressure(std::exp(x));
      const double y = P > 0. && std::isfinite(P) ? std::log(P) : nan_value;
      const bool grows = y > (y_.empty() ? -INFINITY : y_.back());
      if (x > x_max_ || (!grows && (x_.empty() || x - x_.back() > 0.2))) {
        dead_end_ = true;
        note_ = x > x_max_ ? "rho reached e^100 times its value at the layer's top"
                           : "P(rho) stops increasing at rho = " +
                                 fmt6(std::exp(x_.empty() ? x : x_.back())) + " kg/m^3";
        break;
      }
      if (!grows) continue;
      x_.push_back(x);
      y_.push_back(y);
      ++k;
    }
    d_.resize(x_.size());
    const size_t n = x_.size();
    for (size_t i = n0 > 0 ? n0 - 1 : 0; i < n; ++i) {
      if (i == 0 || i + 1 == n) {
        const size_t a = i == 0 ? 0 : i - 1;
        d_[i] = n > 1 ? (x_[a + 1] - x_[a]) / (y_[a + 1] - y_[a]) : 0.;
        continue;
      }
      const double h0 = y_[i] - y_[i - 1], h1 = y_[i + 1] - y_[i];
      const double s0 = (x_[i] - x_[i - 1]) / h0, s1 = (x_[i + 1] - x_[i]) / h1;
      const double p = (s0 * h1 + s1 * h0) / (h0 + h1);
      d_[i] = std::min({2. * s0, 2. * s1, p});
    }
  }

  const Relation *rel_ = nullptr;
  double step_ = 0., x0_ = 0., x_max_ = 0., P_key_ = NAN, T_key_ = NAN;
  std::vector<double> x_, y_, d_; /* ln rho, ln P, d ln rho / d ln P */
  size_t last_ = 0, tried_ = 0;
  bool dead_end_ = false;
  std::string note_;
};

struct Rhs {
  LayerDensity *dens = nullptr;
  double M_scale = 1., MR2 = 1.;
  double hint = 1.;
  long calls = 0;
};

/* y = (m / M_scale, ln P, I / (M R^2)). */
int rhs_function(double r, const double y[], double dydr[], void *params) {
  Rhs &c = *static_cast<Rhs *>(params);
  ++c.calls;
  const double P = std::exp(y[1]);
  const double rho = (*c.dens)(P, c.hint);
  if (!(rho > 0.) || !std::isfinite(rho)) return GSL_EBADFUNC;
  c.hint = rho;
  const double m = y[0] * c.M_scale;
  dydr[0] = 4. * pi * r * r * rho / c.M_scale;
  dydr[1] = -newton_G * m * rho / (r * r * P);
  dydr[2] = -(8. * pi / 3.) * rho * r * r * r * r / c.MR2;
  return GSL_SUCCESS;
}

/* The centre of a barotrope rho(P) (the innermost layer's relation), as
 * the series that dP/dr = -G m rho / r^2 gives with
 * rho(P) = rho_c + kappa (P - P_c) + lambda (P - P_c)^2 / 2:
 *   P = P_c + p2 r^2 + p4 r^4 + p6 r^6,  rho = rho_c + q2 r^2 + q4 r^4,
 *   p2 = -(2 pi / 3) G rho_c^2,  q2 = kappa p2,  p4 = -(8 pi / 15) G rho_c q2,
 *   q4 = kappa p4 + lambda p2^2 / 2,  p6 = -(2 pi / 3) G (10 rho_c q4 / 21 + q2^2 / 5),
 *   m = 4 pi (rho_c r^3 / 3 + q2 r^5 / 5 + q4 r^7 / 7),
 *   I = (8 pi / 3) (rho_c r^5 / 5 + q2 r^7 / 7 + q4 r^9 / 9),
 * matched to P at r_c (errors O(r_c^8) in P); kappa and lambda from the
 * parabola through rho at P_c, (P_c + P_r) / 2 and P_r (fixed point). */
struct Centre {
  double P_c = 0., rho_c = 0., p2 = 0., p4 = 0., p6 = 0., q2 = 0., q4 = 0.;
  double P(double r) const {
    const double r2 = r * r;
    return P_c + r2 * (p2 + r2 * (p4 + r2 * p6));
  }
  double m(double r) const {
    const double r2 = r * r;
    return 4. * pi * r2 * r * (rho_c / 3. + r2 * (q2 / 5. + r2 * q4 / 7.));
  }
  double I(double r) const {
    const double r2 = r * r;
    return (8. * pi / 3.) * r2 * r2 * r * (rho_c / 5. + r2 * (q2 / 7. + r2 * q4 / 9.));
  }
};

Centre centre_series(const Relation &rel, double r_c, double P_r, double rho_r) {
  Centre c;
  c.rho_c = rho_r;
  c.P_c = P_r;
  double kappa = 0., lambda = 0.;
  const double r2 = r_c * r_c;
  for (int it = 0; it < 5; ++it) {
    c.p2 = -(2. * pi / 3.) * newton_G * c.rho_c * c.rho_c;
    c.q2 = kappa * c.p2;
    c.p4 = -(8. * pi / 15.) * newton_G * c.rho_c * c.q2;
    c.q4 = kappa * c.p4 + 0.5 * lambda * c.p2 * c.p2;
    c.p6 = -(2. * pi / 3.) * newton_G * (10. * c.rho_c * c.q4 / 21. + c.q2 * c.q2 / 5.);
    const double P_c = P_r - r2 * (c.p2 + r2 * (c.p4 + r2 * c.p6));
    const double rho_c = rel.density(P_c, c.rho_c);
    if (!(rho_c > 0.) || !(P_c > P_r)) break;
    c.P_c = P_c;
    c.rho_c = rho_c;
    /* Parabola through (P_c, rho_c), (P_m, rho_m), (P_r, rho_r). */
    const double P_m = 0.5 * (P_c + P_r), rho_m = rel.density(P_m, rho_c);
    const double d = 0.5 * (P_c - P_r);
    if (!(rho_m > 0.) || !(d > 0.)) break;
    lambda = (rho_c - 2. * rho_m + rho_r) / (d * d);
    kappa = (rho_c - rho_r) / (2. * d) + lambda * d; /* the slope at P_c */
  }
  return c;
}

class Integrator {
 public:
  explicit Integrator(const ProfileSpec &spec) : spec_(spec) {
    step_ = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 3);
    const double scale[3] = {1., 1., 1.};
    /* Per-step error <= tol in m / M, ln P and I / (M R^2). */
    control_ = gsl_odeiv2_control_scaled_new(spec.tolerance, 0., 1., 0., scale, 3);
    evolve_ = gsl_odeiv2_evolve_alloc(3);
    if (!step_ || !control_ || !evolve_) throw Error(EOS_ENOMEM, spec.where + ": out of memory");
  }
  ~Integrator() {
    gsl_odeiv2_evolve_free(evolve_);
    gsl_odeiv2_control_free(control_);
    gsl_odeiv2_step_free(step_);
  }
  Integrator(const Integrator &) = delete;
  Integrator &operator=(const Integrator &) = delete;

  /* Integrates `t` inward; fills `rec` (rows from the surface inward) when
   * given. */
  Outcome run(const Trial &t, Profile *rec) {
    event_calls_ = 0;
    Outcome o = run_impl(t, rec);
    o.rhs_calls += event_calls_;
    return o;
  }

 private:
  struct Row {
    double r, m, P, rho;
  };
  Outcome run_impl(const Trial &t, Profile *rec);
  void record(Profile *rec, size_t layer, double r, double m, double P, double rho) const;
  /* One RK step from (r0, y0) to r1 (for event location). */
  void step_to(const Rhs &proto, double r0, const double *y0, double r1, double *y1);

  const ProfileSpec &spec_;
  gsl_odeiv2_step *step_ = nullptr;
  gsl_odeiv2_control *control_ = nullptr;
  gsl_odeiv2_evolve *evolve_ = nullptr;
  long event_calls_ = 0;
  std::vector<LayerDensity> dens_; /* one per layer */
};

void Integrator::record(Profile *rec, size_t layer, double r, double m, double P,
                        double rho) const {
  if (!rec) return;
  const Relation &rel = *spec_.layers[layer].relation;
  double T, u, s;
  rel.state(rho, T, u, s);
  rec->r.push_back(r);
  rec->m.push_back(m);
  rec->P.push_back(P);
  rec->rho.push_back(rho);
  rec->T.push_back(T);
  rec->u.push_back(u);
  rec->s.push_back(s);
  rec->mat_id.push_back(rel.material_id());
  rec->layer.push_back((int)layer);
}

void Integrator::step_to(const Rhs &proto, double r0, const double *y0, double r1, double *y1) {
  Rhs c = proto;
  gsl_odeiv2_system sys{rhs_function, nullptr, 3, &c};
  double yerr[3];
  for (int i = 0; i < 3; ++i) y1[i] = y0[i];
  gsl_odeiv2_step_reset(step_);
  if (gsl_odeiv2_step_apply(step_, r0, r1 - r0, y1, yerr, nullptr, nullptr, &sys) != GSL_SUCCESS)
    y1[0] = nan_value;
  event_calls_ += c.calls;
}

Outcome Integrator::run_impl(const Trial &t, Profile *rec) {
  Outcome out;
  const size_t L = spec_.layers.size();
  const double R = t.R, M = t.M;
  double r_centre = spec_.centre_fraction * R;
  if (!t.inner.empty() && t.inner[0].kind == BoundaryKind::radius && t.inner[0].value > 0.)
    r_centre = std::min(r_centre, 0.25 * t.inner[0].value);
  double r = R;
  double y[3] = {1., std::log(spec_.surface_pressure), 0.};
  double T_top = spec_.surface_temperature;
  double rho_above = nan_value;
  /* Output radii, descending, strictly inside (0, R). */
  std::vector<double> grid;
  if (rec) {
    const int n = std::max(spec_.num_points, 3);
    for (int j = 1; j < n - 1; ++j) grid.push_back(R * (1. - (double)j / (n - 1)));
  }
  size_t next = 0;
  Rhs ctx;
  ctx.M_scale = M;
  ctx.MR2 = M * R * R;
  double rho = nan_value;

  for (size_t kk = L; kk-- > 0;) {
    Relation &rel = *spec_.layers[kk].relation;
    const double P_top = std::exp(y[1]);
    /* This layer's bottom: a radius, an enclosed mass (an event), or the
     * centre.  The mass running out is always an event. */
    double r_bot = r_centre, m_event = 0.;
    bool mass_bottom = false;
    if (kk > 0) {
      const Boundary &b = t.inner[kk - 1];
      if (b.kind == BoundaryKind::radius)
        r_bot = std::max(b.value, r_centre);
      else {
        mass_bottom = true;
        m_event = b.value / M;
      }
    }
    const bool empty = !(r > r_bot) || (mass_bottom && y[0] <= m_event);
    if (empty && kk > 0 && !rec) {
      /* A layer of zero thickness (a search at the edge of its range): it
       * holds no state, so it is not anchored; P and T pass through. */
      out.boundary_r.insert(out.boundary_r.begin(), r);
      out.boundary_m.insert(out.boundary_m.begin(), y[0] * M);
      continue;
    }
    rho = rel.anchor(P_top, T_top);
    if (kk + 1 < L && rho < rho_above * (1. - 1e-6) && !out.inverted) {
      out.inverted = true;
      out.inversion = layer_name(spec_, kk) + " is less dense at its outer boundary (rho = " +
                      fmt6(rho) + " kg/m^3 at r = " + fmt6(r) + " m, P = " + fmt6(P_top) +
                      " Pa, T = " + fmt6(T_top) + " K) than " + layer_name(spec_, kk + 1) +
                      " above it (rho = " + fmt6(rho_above) +
                      " kg/m^3): the density must not decrease inward, so list the layers "
                      "densest first, from the centre outwards";
    }
    if (dens_.size() != L) dens_.resize(L);
    dens_[kk].reset(&rel, rho, spec_.relation_step, P_top, T_top);
    ctx.dens = &dens_[kk];
    ctx.hint = rho;
    record(rec, kk, r, y[0] * M, P_top, rho);

    bool stopped = false;
    if (!empty) {
      gsl_odeiv2_system sys{rhs_function, nullptr, 3, &ctx};
      gsl_odeiv2_evolve_reset(evolve_);
      gsl_odeiv2_step_reset(step_);
      /* First step: a tenth of the pressure scale height P r^2 / (G m rho). */
      const double H = P_top * r * r / (newton_G * std::max(y[0] * M, 1e-300) * rho);
      double h = -std::min(0.1 * H, 0.01 * R);
      int failures = 0;
      while (r > r_bot) {
        while (next < grid.size() && grid[next] >= r) ++next;
        const double target =
            next < grid.size() && grid[next] > r_bot ? grid[next] : r_bot;
        const double r_old = r;
        double y_old[3] = {y[0], y[1], y[2]};
        const double hint_old = ctx.hint;
        const int st = gsl_odeiv2_evolve_apply(evolve_, control_, step_, &sys, &r, target, &h, y);
        if (st != GSL_SUCCESS) {
          /* A stage beyond the EoS's reach: retry smaller, then stop. */
          ctx.hint = hint_old;
          if (++failures > 40 || std::fabs(h) < 1e-12 * R) {
            out.kind = Outcome::overflow;
            out.stop_note = "no density of " + layer_name(spec_, kk) + " gives P = " +
                            fmt6(std::exp(y[1])) + " Pa or more (r = " + fmt6(r) + " m" +
                            (dens_[kk].note().empty() ? "" : ": " + dens_[kk].note()) + ")";
            stopped = true;
            break;
          }
          h *= 0.5;
          continue;
        }
        failures = 0;
        ++out.steps;
        /* Events: the layer's mass boundary, or the mass running out. */
        const double m_stop = std::max(m_event, 0.);
        if (y[0] <= m_stop) {
          Rhs proto = ctx;
          proto.hint = hint_old;
          double y_ev[3];
          auto g = [&](double rr) {
            step_to(proto, r_old, y_old, rr, y_ev);
            return y_ev[0] - m_stop;
          };
          const double g_old = y_old[0] - m_stop, g_new = y[0] - m_stop;
          const RootResult ev = brent(g, r, r_old, g_new, g_old, 1e-13 * R, 0., 60);
          const double r_ev = ev.converged ? ev.x : r;
          if (r_ev != r) {
            step_to(proto, r_old, y_old, r_ev, y);
            r = r_ev;
          }
          y[0] = m_stop; /* exactly on the event */
          ctx.hint = proto.hint;
          const double rr = ctx.dens->relation().density(std::exp(y[1]), ctx.hint);
          if (rr > 0.) ctx.hint = rr;
          if (!(m_event > 0.)) {
            out.kind = Outcome::ran_out;
            stopped = true;
          }
          break;
        }
        if (rec && next < grid.size() && r == grid[next]) {
          const double rr = ctx.dens->relation().density(std::exp(y[1]), ctx.hint);
          record(rec, kk, r, y[0] * M, std::exp(y[1]), rr);
          ++next;
        }
      }
      out.rhs_calls += ctx.calls;
      ctx.calls = 0;
    }
    rho = ctx.dens->relation().density(std::exp(y[1]), ctx.hint);
    if (!(rho > 0.)) rho = ctx.hint;
    if (stopped && out.kind == Outcome::overflow) {
      out.residual = M; /* too much mass: the pressure ran away */
      return out;
    }
    record(rec, kk, r, y[0] * M, std::exp(y[1]), rho);
    if (stopped) { /* ran out of mass at r > r_centre */
      out.residual = -(4. / 3.) * pi * rho * r * r * r;
      out.moment_of_inertia = y[2];
      for (size_t j = kk; j-- > 0;) {
        out.boundary_r.insert(out.boundary_r.begin(), r);
        out.boundary_m.insert(out.boundary_m.begin(), 0.);
      }
      return out;
    }
    if (kk > 0) {
      out.boundary_r.insert(out.boundary_r.begin(), r);
      out.boundary_m.insert(out.boundary_m.begin(), y[0] * M);
      double T, u, s;
      rel.state(rho, T, u, s);
      T_top = T;
      rho_above = rho;
    }
  }
  /* At r_centre: the mass left minus that of the central series. */
  const Centre c = centre_series(ctx.dens->relation(), r, std::exp(y[1]), rho);
  out.residual = y[0] * M - c.m(r);
  out.moment_of_inertia = y[2] + c.I(r) / (M * R * R);
  out.r_centre = r;
  if (rec) { /* the rows inside r_centre, and the centre itself */
    const size_t kk = rec->layer.back();
    for (; next < grid.size(); ++next)
      if (grid[next] < r) {
        const double rr = grid[next], P = c.P(rr);
        record(rec, kk, rr, c.m(rr), P, ctx.dens->relation().density(P, c.rho_c));
      }
    record(rec, kk, 0., 0., c.P_c, c.rho_c);
  }
  return out;
}

/* ---------------------------------------------------------------------- */
/* The problem: what is given, what is solved for.                        */

enum class Unknown { none, R, M, boundary };

class Solver {
 public:
  explicit Solver(const ProfileSpec &spec) : spec_(spec), integ_(spec) {}

  Profile solve();

 private:
  /* Residual / M of a trial (counts the integrations). */
  double f(const Trial &t, Outcome *keep = nullptr) {
    Outcome o = integ_.run(t, nullptr);
    ++integrations_;
    steps_ += o.steps;
    rhs_ += o.rhs_calls;
    if (o.inverted && !inversion_seen_) {
      inversion_seen_ = true;
      inversion_ = o.inversion;
    }
    if (o.kind == Outcome::overflow && overflow_note_.empty()) overflow_note_ = o.stop_note;
    const double res = o.residual / t.M;
    if (keep) *keep = std::move(o);
    return res;
  }
  Trial with(const Trial &base, Unknown u, size_t k, double x) const {
    Trial t = base;
    if (u == Unknown::R) t.R = x;
    if (u == Unknown::M) t.M = x;
    if (u == Unknown::boundary) t.inner[k] = {BoundaryKind::radius, x};
    return t;
  }
  /* The unknown of `base` in [lo, hi] with f(lo) = flo, f(hi) = fhi of
   * opposite signs. */
  double root(const Trial &base, Unknown u, size_t k, double lo, double hi, double flo,
              double fhi) {
    auto g = [&](double x) { return f(with(base, u, k, x)); };
    const RootResult r = brent(g, lo, hi, flo, fhi, 0., 1e-12, 200);
    if (!r.converged)
      throw Error(EOS_ENOCONV, spec_.where + ": the search for " + unknown_name(u, k) +
                                   " did not converge in 200 integrations (last " +
                                   fmt6(r.x) + ")");
    return r.x;
  }
  /* Solves `base` for one unknown; throws naming the reason when no value
   * in the admissible range works. */
  double solve1(const Trial &base, Unknown u, size_t k);
  std::string unknown_name(Unknown u, size_t k) const {
    if (u == Unknown::R) return "the radius R";
    if (u == Unknown::M) return "the mass M";
    return "the outer radius of " + layer_name(spec_, k);
  }
  std::string mass_range_note(const Trial &base, size_t k);
  /* F at lo and hi; where a material cannot follow its relation there
   * (EOS_EDOM from an anchor, e.g. a layer at the surface with a material
   * whose tables do not reach the surface state), the end moves towards the
   * other one (bisection, 40 steps) to the last point that can be
   * evaluated.  Throws the refusal when no point can. */
  template <class F>
  void safe_ends(F &&F_, double &lo, double &hi, double &flo, double &fhi) {
    auto eval = [&](double x, double &fx) {
      try {
        fx = F_(x);
        return true;
      } catch (const Error &e) {
        if (e.status() != EOS_EDOM) throw;
        if (refusal_.empty()) refusal_ = e.what();
        return false;
      }
    };
    /* From an evaluable x_good towards x_bad: the last evaluable point. */
    auto approach = [&](double good, double f_good, double bad, double &x, double &fx) {
      for (int it = 0; it < 40; ++it) {
        const double m = 0.5 * (good + bad);
        double fm;
        if (eval(m, fm)) {
          good = m;
          f_good = fm;
        } else {
          bad = m;
        }
      }
      x = good;
      fx = f_good;
    };
    const bool ok_lo = eval(lo, flo), ok_hi = eval(hi, fhi);
    if (ok_lo && ok_hi) return;
    if (ok_lo) return approach(lo, flo, hi, hi, fhi);
    if (ok_hi) return approach(hi, fhi, lo, lo, flo);
    const double mid = 0.5 * (lo + hi);
    double fm;
    if (!eval(mid, fm)) throw Error(EOS_EDOM, refusal_);
    approach(mid, fm, lo, lo, flo);
    approach(mid, fm, hi, hi, fhi);
  }
  [[noreturn]] void unreachable(const Trial &base, Unknown u, size_t k, double lo, double hi,
                                double flo, double fhi);
  /* R_1, R_2 of three layers from M, R and I / (M R^2). */
  Trial solve_moment(const Trial &base);

  const ProfileSpec &spec_;
  Integrator integ_;
  long integrations_ = 0, steps_ = 0, rhs_ = 0;
  bool inversion_seen_ = false;
  std::string inversion_, overflow_note_, refusal_;
  double rho_surface_ = 0.;
};

/* The given radii nearest below and above inner boundary k (0 and R if
 * none). */
void given_neighbours(const Trial &base, size_t k, double &lo, double &hi) {
  lo = 0.;
  hi = base.R;
  for (size_t j = k; j-- > 0;)
    if (base.inner[j].kind == BoundaryKind::radius) {
      lo = base.inner[j].value;
      break;
    }
  for (size_t j = k + 1; j < base.inner.size(); ++j)
    if (base.inner[j].kind == BoundaryKind::radius) {
      hi = base.inner[j].value;
      break;
    }
}

std::string Solver::mass_range_note(const Trial &base, size_t k) {
  /* The masses of the planets of this R with layer k+1 absent (boundary at
   * the layer below) and with it filling its neighbour (boundary at R or
   * the next given radius). */
  double lo, hi;
  given_neighbours(base, k, lo, hi);
  std::string note;
  try {
    Trial a = with(base, Unknown::boundary, k, lo), b = with(base, Unknown::boundary, k, hi);
    const double m_a = solve1(a, Unknown::M, 0), m_b = solve1(b, Unknown::M, 0);
    note = ": with R = " + fmt6(base.R) + " m the planet holds between " +
           fmt6(std::min(m_a, m_b)) + " kg (" + layer_name(spec_, k) +
           (m_a < m_b ? " absent" : " filling the layer above") + ") and " +
           fmt6(std::max(m_a, m_b)) + " kg (" + layer_name(spec_, k) +
           (m_a < m_b ? " filling the layer above" : " absent") + "), M = " + fmt6(base.M) +
           " kg is outside";
  } catch (const Error &) {
    note = "";
  }
  return note;
}

void Solver::unreachable(const Trial &base, Unknown u, size_t k, double lo, double hi,
                         double flo, double fhi) {
  if (inversion_seen_) throw Error(EOS_EDOM, spec_.where + ": " + inversion_);
  std::string msg = spec_.where + ": no profile reaches the given masses and radii: no " +
                    unknown_name(u, k) + " in [" + fmt6(lo) + ", " + fmt6(hi) +
                    "] leaves no mass at the centre (left over: " + fmt6(flo * base.M) +
                    " kg at " + fmt6(lo) + ", " + fmt6(fhi * base.M) + " kg at " + fmt6(hi) + ")";
  if (u == Unknown::boundary) msg += mass_range_note(base, k);
  if (!overflow_note_.empty()) msg += "; " + overflow_note_;
  throw Error(EOS_EDOM, msg);
}

double Solver::solve1(const Trial &base, Unknown u, size_t k) {
  if (u == Unknown::R) {
    /* R <= (3 M / (4 pi rho_s))^(1/3) when rho >= rho_s everywhere. */
    double r_in = 0.;
    for (const Boundary &b : base.inner)
      if (b.kind == BoundaryKind::radius) r_in = std::max(r_in, b.value);
    double hi = 1.05 * std::cbrt(3. * base.M / (4. * pi * rho_surface_));
    hi = std::max(hi, 1.05 * r_in);
    double fhi = f(with(base, u, k, hi));
    for (int i = 0; i < 20 && fhi >= 0.; ++i) fhi = f(with(base, u, k, hi *= 2.));
    double lo = std::max(0.5 * hi, r_in);
    double flo = f(with(base, u, k, lo));
    for (int i = 0; i < 60 && flo < 0. && lo > r_in * (1. + 1e-12); ++i) {
      hi = lo;
      fhi = flo;
      lo = r_in > 0. ? r_in + 0.5 * (lo - r_in) : 0.5 * lo;
      if (i == 59) lo = r_in;
      flo = f(with(base, u, k, lo));
    }
    if ((flo > 0.) == (fhi > 0.) && flo != 0. && fhi != 0.)
      unreachable(base, u, k, lo, hi, flo, fhi);
    return root(base, u, k, lo, hi, flo, fhi);
  }
  if (u == Unknown::M) {
    /* M >= (4/3) pi R^3 rho_s when rho >= rho_s everywhere. */
    double lo = 0.95 * (4. / 3.) * pi * std::pow(base.R, 3) * rho_surface_;
    double flo = f(with(base, u, k, lo));
    for (int i = 0; i < 40 && flo >= 0.; ++i) flo = f(with(base, u, k, lo *= 0.5));
    double hi = 2. * lo, fhi = f(with(base, u, k, hi));
    for (int i = 0; i < 60 && fhi < 0.; ++i) {
      lo = hi;
      flo = fhi;
      fhi = f(with(base, u, k, hi *= 2.));
    }
    if ((flo > 0.) == (fhi > 0.) && flo != 0. && fhi != 0.)
      unreachable(base, u, k, lo, hi, flo, fhi);
    return root(base, u, k, lo, hi, flo, fhi);
  }
  /* A boundary radius, between the given radii below and above it. */
  double lo, hi;
  given_neighbours(base, k, lo, hi);
  double flo = 0., fhi = 0.; /* set by safe_ends */
  safe_ends([&](double x) { return f(with(base, u, k, x)); }, lo, hi, flo, fhi);
  if ((flo > 0.) == (fhi > 0.) && flo != 0. && fhi != 0.)
    unreachable(base, u, k, lo, hi, flo, fhi);
  return root(base, u, k, lo, hi, flo, fhi);
}

Trial Solver::solve_moment(const Trial &base) {
  /* For a core radius R_1, inner(R_1) is an R_2 in [R_1, R] that leaves
   * no mass at the centre, if any (R_1 is then feasible); the feasible R_1
   * form an interval, found on a grid of 12 and refined by bisection at its
   * ends; on it, Brent on I(R_1, inner(R_1)) - I_target. */
  const double R = base.R, I_target = spec_.moment_of_inertia;
  auto trial = [&](double R1, double R2) {
    Trial t = base;
    t.inner[0] = {BoundaryKind::radius, R1};
    t.inner[1] = {BoundaryKind::radius, R2};
    return t;
  };
  /* f(R_1, R_2) need not be monotone in R_2 (a layer's relation is
   * anchored at its top, which moves with R_2): the first sign change on a
   * grid of 6 from R_1 up, points the materials cannot follow skipped. */
  auto inner = [&](double R1, double &R2) {
    constexpr int m = 6;
    double x_prev = nan_value, f_prev = nan_value;
    for (int j = 0; j <= m; ++j) {
      const double x = R1 + (R - R1) * j / m;
      double fx;
      try {
        fx = f(trial(R1, x));
      } catch (const Error &e) {
        if (e.status() != EOS_EDOM) throw;
        if (refusal_.empty()) refusal_ = e.what();
        continue;
      }
      if (fx == 0.) {
        R2 = x;
        return true;
      }
      if (std::isfinite(f_prev) && (fx > 0.) != (f_prev > 0.)) {
        R2 = brent([&](double y) { return f(trial(R1, y)); }, x_prev, x, f_prev, fx, 0., 1e-12,
                   200)
                 .x;
        return true;
      }
      x_prev = x;
      f_prev = fx;
    }
    return false;
  };
  constexpr int n = 12;
  int first = -1, last = -1;
  for (int i = 1; i < n; ++i) {
    double R2;
    if (inner(R * i / n, R2)) {
      if (first < 0) first = i;
      last = i;
    }
  }
  if (first < 0) {
    if (inversion_seen_) throw Error(EOS_EDOM, spec_.where + ": " + inversion_);
    throw Error(EOS_EDOM, spec_.where + ": no profile reaches M = " + fmt6(base.M) +
                              " kg with R = " + fmt6(R) + " m: no core radius R_1 (tried " +
                              std::to_string(n - 1) + " in (0, R)) has an R_2 that leaves no "
                              "mass at the centre" +
                              (refusal_.empty() ? "" : "; " + refusal_));
  }
  /* Refine each end of the feasible interval to 1e-3 of its grid step. */
  auto edge = [&](double good, double bad) {
    for (int it = 0; it < 10; ++it) {
      const double mid = 0.5 * (good + bad);
      double R2;
      (inner(mid, R2) ? good : bad) = mid;
    }
    return good;
  };
  const double a = edge(R * first / n, R * (first - 1) / n);
  const double b = edge(R * last / n, R * (last + 1) / n);
  auto h = [&](double R1) {
    double R2 = nan_value;
    if (!inner(R1, R2)) return nan_value;
    Outcome o;
    f(trial(R1, R2), &o);
    return o.moment_of_inertia - I_target;
  };
  const double ha = h(a), hb = h(b);
  if (!std::isfinite(ha) || !std::isfinite(hb) || ((ha > 0.) == (hb > 0.) && ha != 0. && hb != 0.)) {
    const double Ia = ha + I_target, Ib = hb + I_target;
    throw Error(EOS_EDOM,
                spec_.where + ": moment_of_inertia_factor = " + fmt6(I_target) +
                    " cannot be reached: planets of M = " + fmt6(base.M) + " kg and R = " +
                    fmt6(R) + " m with these layers have I / (M R^2) between " +
                    fmt6(std::min(Ia, Ib)) + " (R_1 = " + fmt6(Ia < Ib ? a : b) + " m) and " +
                    fmt6(std::max(Ia, Ib)) + " (R_1 = " + fmt6(Ia < Ib ? b : a) + " m)");
  }
  const RootResult r1 = brent(h, a, b, ha, hb, 0., 1e-10, 200);
  double R2 = nan_value;
  if (!r1.converged || !inner(r1.x, R2))
    throw Error(EOS_ENOCONV, spec_.where + ": the search for R_1 did not converge");
  return trial(r1.x, R2);
}

Profile Solver::solve() {
  const auto t0 = std::chrono::steady_clock::now();
  const size_t L = spec_.layers.size();
  const std::string &w = spec_.where;
  if (L < 1 || L > 3)
    throw Error(EOS_EINVAL, w + ": " + std::to_string(L) + " layers (expected 1, 2 or 3)");
  for (size_t k = 0; k < L; ++k)
    if (!spec_.layers[k].relation)
      throw Error(EOS_EINVAL, w + ": layer " + std::to_string(k + 1) + " has no material");
  if (!(spec_.surface_pressure > 0.) || !std::isfinite(spec_.surface_pressure))
    throw Error(EOS_EINVAL, w + ": surface pressure " + fmt6(spec_.surface_pressure) +
                                " Pa (expected > 0)");
  if (!(spec_.surface_temperature > 0.) || !std::isfinite(spec_.surface_temperature))
    throw Error(EOS_EINVAL, w + ": surface temperature " + fmt6(spec_.surface_temperature) +
                                " K (expected > 0)");
  if (!(spec_.tolerance > 0.) || !(spec_.tolerance < 1e-2))
    throw Error(EOS_EINVAL, w + ": tolerance " + fmt6(spec_.tolerance) +
                                " (expected 0 < tolerance < 1e-2)");
  if (!(spec_.centre_fraction > 0.) || !(spec_.centre_fraction <= 0.1))
    throw Error(EOS_EINVAL, w + ": centre_fraction " + fmt6(spec_.centre_fraction) +
                                " (expected 0 < fraction <= 0.1)");

  /* What is given. */
  Trial base;
  base.R = spec_.radius;
  const double R_last = spec_.layers[L - 1].radius;
  if (R_last > 0. && base.R > 0. && std::fabs(R_last - base.R) > 1e-12 * base.R)
    throw Error(EOS_EINVAL, w + ": the radius of " + layer_name(spec_, L - 1) + " (" +
                                fmt6(R_last) + " m) differs from the planet's radius (" +
                                fmt6(base.R) + " m)");
  if (!(base.R > 0.)) base.R = R_last;
  bool all_masses = true;
  double sum_masses = 0.;
  for (const auto &l : spec_.layers) {
    if (l.mass < 0. || l.radius < 0.)
      throw Error(EOS_EINVAL, w + ": negative layer mass or radius");
    all_masses = all_masses && l.mass > 0.;
    sum_masses += l.mass;
  }
  base.M = spec_.mass;
  if (all_masses) {
    if (base.M > 0. && std::fabs(base.M - sum_masses) > 1e-9 * base.M)
      throw Error(EOS_EINVAL, w + ": the layer masses add up to " + fmt6(sum_masses) +
                                  " kg, not the planet's mass " + fmt6(base.M) +
                                  " kg: give one or the other");
    base.M = sum_masses;
  }
  base.inner.resize(L - 1);
  for (size_t k = 0; k + 1 < L; ++k) {
    Boundary &b = base.inner[k];
    double below = 0.;
    bool all_below = true;
    for (size_t j = 0; j <= k; ++j) {
      all_below = all_below && spec_.layers[j].mass > 0.;
      below += spec_.layers[j].mass;
    }
    double above = 0.;
    bool all_above = true;
    for (size_t j = k + 1; j < L; ++j) {
      all_above = all_above && spec_.layers[j].mass > 0.;
      above += spec_.layers[j].mass;
    }
    const bool by_mass = all_below || (base.M > 0. && all_above);
    const double mass = all_below ? below : base.M - above;
    if (spec_.layers[k].radius > 0. && by_mass)
      throw Error(EOS_EINVAL, w + ": the outer boundary of " + layer_name(spec_, k) +
                                  " is given both by its radius and by the layer masses: "
                                  "give one");
    if (spec_.layers[k].radius > 0.) {
      b = {BoundaryKind::radius, spec_.layers[k].radius};
      if (base.R > 0. && !(b.value < base.R))
        throw Error(EOS_EINVAL, w + ": the outer radius of " + layer_name(spec_, k) + " (" +
                                    fmt6(b.value) + " m) is not below R = " + fmt6(base.R) + " m");
      if (k > 0 && base.inner[k - 1].kind == BoundaryKind::radius &&
          !(base.inner[k - 1].value < b.value))
        throw Error(EOS_EINVAL, w + ": layer radii must increase outwards (" +
                                    layer_name(spec_, k - 1) + ": " +
                                    fmt6(base.inner[k - 1].value) + " m, " +
                                    layer_name(spec_, k) + ": " + fmt6(b.value) + " m)");
    } else if (by_mass) {
      if (!(mass > 0.) || (base.M > 0. && !(mass < base.M)))
        throw Error(EOS_EINVAL, w + ": the mass inside the outer boundary of " +
                                    layer_name(spec_, k) + " would be " + fmt6(mass) +
                                    " kg (expected between 0 and M = " + fmt6(base.M) + " kg)");
      b = {BoundaryKind::mass, mass};
    }
  }
  std::vector<std::string> unknowns;
  Unknown u = Unknown::none;
  size_t uk = 0;
  if (!(base.R > 0.)) {
    unknowns.push_back("R");
    u = Unknown::R;
  }
  if (!(base.M > 0.)) {
    unknowns.push_back("M");
    u = Unknown::M;
  }
  std::vector<size_t> open;
  for (size_t k = 0; k + 1 < L; ++k)
    if (base.inner[k].kind == BoundaryKind::unknown) {
      unknowns.push_back("R_" + std::to_string(k + 1));
      open.push_back(k);
      u = Unknown::boundary;
      uk = k;
    }
  const bool moment = spec_.moment_of_inertia > 0.;
  const std::string supported =
      " (solvable: R given M; M given R; one layer radius given M and R; R given M and the "
      "other boundaries (radii or layer masses); R_1 and R_2 of 3 layers given M, R and "
      "moment_of_inertia_factor)";
  if (moment) {
    if (!(L == 3 && unknowns.size() == 2 && open.size() == 2))
      throw Error(EOS_EINVAL, w + ": moment_of_inertia_factor is used only to find R_1 and R_2 "
                                  "of a 3-layer planet given M and R" + supported);
    if (!(spec_.moment_of_inertia < 2. / 3.))
      throw Error(EOS_EINVAL, w + ": moment_of_inertia_factor = " +
                                  fmt6(spec_.moment_of_inertia) + " (expected 0 < I/(M R^2) < 2/3)");
  } else if (unknowns.size() != 1) {
    std::string list;
    for (const auto &s : unknowns) list += (list.empty() ? "" : ", ") + s;
    if (unknowns.empty())
      throw Error(EOS_EINVAL, w + ": nothing to solve for: M, R and every layer boundary are "
                                  "given (over-determined); leave one of them out" + supported);
    throw Error(EOS_EINVAL, w + ": " + std::to_string(unknowns.size()) + " unknowns (" + list +
                                "): give all but one" + supported);
  }

  /* The surface density (for the brackets). */
  rho_surface_ = spec_.layers[L - 1].relation->anchor(spec_.surface_pressure,
                                                      spec_.surface_temperature);
  if (!(rho_surface_ > 0.) || !std::isfinite(rho_surface_))
    throw Error(EOS_EDOM, w + ": " + layer_name(spec_, L - 1) + " has no density at the surface "
                              "(P = " + fmt6(spec_.surface_pressure) + " Pa, T = " +
                              fmt6(spec_.surface_temperature) + " K)");

  Trial solved = base;
  Profile p;
  if (moment) {
    solved = solve_moment(base);
    p.solved_for = "R_1, R_2 given M, R and I/(M R^2)";
  } else {
    const double x = solve1(base, u, uk);
    solved = with(base, u, uk, x);
    p.solved_for = unknowns[0] + " given the rest";
  }

  Outcome o = integ_.run(solved, &p);
  ++integrations_;
  steps_ += o.steps;
  rhs_ += o.rhs_calls;
  if (o.inverted) throw Error(EOS_EDOM, w + ": " + o.inversion);
  if (o.kind == Outcome::overflow)
    throw Error(EOS_ENOCONV, w + ": the solved profile does not reach the centre: " + o.stop_note);
  /* The recorded run steps differently from the trials (it stops on the
   * output rows): its residual is of the order of the tolerance. */
  if (std::fabs(o.residual) > std::max(1e-6, 1e3 * spec_.tolerance) * solved.M)
    throw Error(EOS_ENOCONV, w + ": the solved profile leaves " + fmt6(o.residual) +
                                 " kg at the centre");
  p.centre_residual = o.residual / solved.M;

  /* Rows from the centre out. */
  for (auto *v : {&p.r, &p.m, &p.P, &p.rho, &p.T, &p.u, &p.s}) std::reverse(v->begin(), v->end());
  std::reverse(p.mat_id.begin(), p.mat_id.end());
  std::reverse(p.layer.begin(), p.layer.end());
  p.P_c = p.P.front();
  p.rho_c = p.rho.front();
  p.T_c = p.T.front();

  p.mass = solved.M;
  p.radius = solved.R;
  p.layer_radius.assign(L, solved.R);
  p.layer_mass.assign(L, 0.);
  double m_below = 0.;
  for (size_t k = 0; k < L; ++k) {
    const double mk = k + 1 < L ? o.boundary_m[k] : solved.M;
    if (k + 1 < L) p.layer_radius[k] = o.boundary_r[k];
    p.layer_mass[k] = mk - m_below;
    m_below = mk;
  }
  p.moment_of_inertia = o.moment_of_inertia;
  p.integrations = integrations_;
  p.steps = steps_;
  p.rhs_calls = rhs_;
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return p;
}

}  // namespace

Profile make_profile(const ProfileSpec &spec) {
  const GslQuiet quiet;
  Solver s(spec);
  return s.solve();
}

}  // namespace eoskit::planet
