/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit planets: the C entry points of planet.h. */
#include "planet/planet.h"

#include <cstdlib>
#include <cstring>
#include <new>

#include "eos/error.hpp"
#include "eos/report.hpp"
#include "planet/eos_relation.hpp"
#include "planet/impact.hpp"
#include "planet/particles.hpp"
#include "planet/profile.hpp"

namespace eoskit::planet {

namespace {

template <class T>
T *copy_out(const std::vector<T> &v) {
  T *p = static_cast<T *>(std::malloc(v.empty() ? 1 : v.size() * sizeof(T)));
  if (!p) throw std::bad_alloc();
  if (!v.empty()) std::memcpy(p, v.data(), v.size() * sizeof(T));
  return p;
}

ProfileSpec spec_from_c(const eos_planet_spec &c) {
  if (c.num_layers < 1 || c.num_layers > EOS_PLANET_MAX_LAYERS)
    throw Error(EOS_EINVAL, "eos_planet_profile_make: num_layers = " +
                                std::to_string(c.num_layers) + " (expected 1, 2 or 3)");
  ProfileSpec s;
  s.where = "eos_planet_profile_make";
  for (int k = 0; k < c.num_layers; ++k) {
    const eos_planet_layer &l = c.layer[k];
    TRho t;
    switch (l.T_rho) {
      case eos_planet_power: t.kind = TRhoKind::power; t.alpha = l.alpha; break;
      case eos_planet_adiabatic: t.kind = TRhoKind::adiabatic; break;
      case eos_planet_entropy: t.kind = TRhoKind::entropy; t.entropy = l.entropy; break;
      default:
        throw Error(EOS_EINVAL, "eos_planet_profile_make: layer " + std::to_string(k + 1) +
                                    ": T_rho = " + std::to_string(l.T_rho) +
                                    " (expected eos_planet_power, _adiabatic or _entropy)");
    }
    LayerSpec ls;
    ls.relation = std::make_shared<EosRelation>(l.mat_id, t, "layer " + std::to_string(k + 1));
    ls.radius = l.radius;
    ls.mass = l.mass;
    s.layers.push_back(ls);
  }
  s.surface_pressure = c.surface_pressure;
  s.surface_temperature = c.surface_temperature;
  s.mass = c.mass;
  s.radius = c.radius;
  s.moment_of_inertia = c.moment_of_inertia_factor;
  if (c.tolerance != 0.) s.tolerance = c.tolerance;
  if (c.num_points != 0) s.num_points = c.num_points;
  return s;
}

Profile profile_from_c(const eos_planet_profile &c) {
  if (!c.r || !c.m || !c.rho || !c.layer || !c.mat_id || c.num_points < 2)
    throw Error(EOS_EINVAL, "eos_planet_particles_make: the profile is empty");
  Profile p;
  const size_t n = c.num_points;
  auto v = [n](const double *a) { return a ? std::vector<double>(a, a + n) : std::vector<double>(n, 0.); };
  p.r = v(c.r);
  p.m = v(c.m);
  p.rho = v(c.rho);
  p.P = v(c.P);
  p.T = v(c.T);
  p.u = v(c.u);
  p.s = v(c.s);
  p.mat_id.assign(c.mat_id, c.mat_id + n);
  p.layer.assign(c.layer, c.layer + n);
  p.mass = c.mass;
  p.radius = c.radius;
  return p;
}

}  // namespace

}  // namespace eoskit::planet

using namespace eoskit::planet;

extern "C" {

int eos_planet_profile_make(const struct eos_planet_spec *spec, struct eos_planet_profile *out) {
  if (!spec || !out)
    return eoskit::report_error(EOS_EINVAL, "eos_planet_profile_make: NULL argument", __FILE__,
                                __LINE__);
  std::memset(out, 0, sizeof *out);
  EOSKIT_C_BOUNDARY({
    const Profile p = make_profile(spec_from_c(*spec));
    eos_planet_profile o{};
    try {
      o.num_points = p.r.size();
      o.r = copy_out(p.r);
      o.m = copy_out(p.m);
      o.rho = copy_out(p.rho);
      o.P = copy_out(p.P);
      o.T = copy_out(p.T);
      o.u = copy_out(p.u);
      o.s = copy_out(p.s);
      o.mat_id = copy_out(p.mat_id);
      o.layer = copy_out(p.layer);
    } catch (...) {
      eos_planet_profile_free(&o);
      throw;
    }
    o.num_layers = (int)p.layer_radius.size();
    o.mass = p.mass;
    o.radius = p.radius;
    for (size_t k = 0; k < p.layer_radius.size(); ++k) {
      o.layer_radius[k] = p.layer_radius[k];
      o.layer_mass[k] = p.layer_mass[k];
    }
    o.P_c = p.P_c;
    o.T_c = p.T_c;
    o.rho_c = p.rho_c;
    o.moment_of_inertia_factor = p.moment_of_inertia;
    *out = o;
  });
}

void eos_planet_profile_free(struct eos_planet_profile *p) {
  if (!p) return;
  for (double *a : {p->r, p->m, p->rho, p->P, p->T, p->u, p->s}) std::free(a);
  std::free(p->mat_id);
  std::free(p->layer);
  std::memset(p, 0, sizeof *p);
}

int eos_planet_particles_make(const struct eos_planet_profile *profile, size_t num,
                              unsigned long long seed, double eta,
                              struct eos_planet_particles *out) {
  if (!profile || !out)
    return eoskit::report_error(EOS_EINVAL, "eos_planet_particles_make: NULL argument",
                                __FILE__, __LINE__);
  std::memset(out, 0, sizeof *out);
  EOSKIT_C_BOUNDARY({
    ParticleOptions o;
    o.number = num;
    o.seed = seed;
    if (eta != 0.) o.eta = eta;
    const Particles p = place_particles(profile_from_c(*profile), o);
    eos_planet_particles c{};
    try {
      std::vector<double> x(3 * p.size());
      for (size_t i = 0; i < p.size(); ++i)
        for (int d = 0; d < 3; ++d) x[3 * i + d] = p.x[i][d];
      c.num = p.size();
      c.x = copy_out(x);
      c.m = copy_out(p.m);
      c.h = copy_out(p.h);
      c.rho = copy_out(p.rho);
      c.u = copy_out(p.u);
      c.P = copy_out(p.P);
      c.T = copy_out(p.T);
      c.s = copy_out(p.s);
      c.mat_id = copy_out(p.mat_id);
    } catch (...) {
      eos_planet_particles_free(&c);
      throw;
    }
    *out = c;
  });
}

void eos_planet_particles_free(struct eos_planet_particles *p) {
  if (!p) return;
  for (double *a : {p->x, p->m, p->h, p->rho, p->u, p->P, p->T, p->s}) std::free(a);
  std::free(p->mat_id);
  std::memset(p, 0, sizeof *p);
}

int eos_planet_impact_orbit(double M_t, double M_i, double R_t, double R_i, double b,
                            double v_contact, double separation, double position[3],
                            double velocity[3], double *time_to_contact) {
  if (!position || !velocity)
    return eoskit::report_error(EOS_EINVAL, "eos_planet_impact_orbit: NULL argument", __FILE__,
                                __LINE__);
  EOSKIT_C_BOUNDARY({
    ImpactGeometry g;
    g.M_t = M_t;
    g.M_i = M_i;
    g.R_t = R_t;
    g.R_i = R_i;
    g.b = b;
    g.v_contact = v_contact;
    g.separation = separation;
    const ImpactOrbit o = impact_orbit(g);
    for (int d = 0; d < 3; ++d) {
      position[d] = o.position[d];
      velocity[d] = o.velocity[d];
    }
    if (time_to_contact) *time_to_contact = o.time_to_contact;
  });
}

}  // extern "C"
