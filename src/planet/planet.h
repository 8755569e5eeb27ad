/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit planets: the C entry points (planetary build).
 *
 * Plain structs and arrays in, an eos_status code out (eos_errno.h; the
 * message, naming the layer and the reason, goes to the error handler and
 * eos_last_error_message()).  Everything is SI: m, kg, kg/m^3, Pa, K, J/kg,
 * J/K/kg, m/s, s.  The EoS must be initialised (eos_init_with_options) with
 * every MaterialID used.  Arrays the library returns are freed with the
 * matching *_free function.  See doc/planets.md. */
#ifndef EOSKIT_PLANET_H
#define EOSKIT_PLANET_H

#include <stddef.h>

#include "../eos_errno.h"

#ifdef __cplusplus
extern "C" {
#endif

#define EOS_PLANET_MAX_LAYERS 3

/* The T-rho relation of a layer. */
enum eos_planet_T_rho {
  eos_planet_power = 0,     /* T = K rho^alpha, K from the layer's top (alpha 0: isothermal) */
  eos_planet_adiabatic = 1, /* the specific entropy at the layer's top */
  eos_planet_entropy = 2    /* a given specific entropy */
};

struct eos_planet_layer {
  int mat_id;     /* SWIFT's MaterialID */
  int T_rho;      /* enum eos_planet_T_rho */
  double alpha;   /* eos_planet_power */
  double entropy; /* eos_planet_entropy: s (J/K/kg) */
  double radius;  /* outer radius (m); 0: unknown */
  double mass;    /* this layer's mass (kg); 0: unknown */
};

/* Zero-initialise, then fill.  Exactly one of mass, radius and the layer
 * boundaries is left unknown (0), or the two inner radii of three layers
 * when moment_of_inertia_factor is given. */
struct eos_planet_spec {
  int num_layers; /* 1 to 3 */
  struct eos_planet_layer layer[EOS_PLANET_MAX_LAYERS]; /* from the centre out */
  double surface_pressure;         /* P_s (Pa), > 0 */
  double surface_temperature;      /* T_s (K), > 0 */
  double mass;                     /* M (kg); 0: unknown */
  double radius;                   /* R (m); 0: unknown */
  double moment_of_inertia_factor; /* I / (M R^2); 0: not given */
  double tolerance;                /* integration error per step; 0: 1e-8 */
  int num_points;                  /* profile rows; 0: 2000 */
};

/* Rows from the centre out; a layer boundary appears twice (same r). */
struct eos_planet_profile {
  size_t num_points;
  double *r, *m, *rho, *P, *T, *u, *s;
  int *mat_id, *layer; /* layer: index from 0 at the centre */
  int num_layers;
  double mass, radius;
  double layer_radius[EOS_PLANET_MAX_LAYERS]; /* outer radii */
  double layer_mass[EOS_PLANET_MAX_LAYERS];
  double P_c, T_c, rho_c, moment_of_inertia_factor;
};

/* Solves the spec into `out` (which the caller frees with
 * eos_planet_profile_free).  Returns EOS_SUCCESS, EOS_EINVAL (the spec),
 * EOS_EMATERIAL (a material not loaded), EOS_EDOM (no profile reaches the
 * given masses and radii, a relation the material cannot follow, layers
 * that invert the density), EOS_ENOCONV or EOS_ENOMEM. */
int eos_planet_profile_make(const struct eos_planet_spec *spec, struct eos_planet_profile *out);
void eos_planet_profile_free(struct eos_planet_profile *profile);

/* Particles centred on the planet, velocities zero. */
struct eos_planet_particles {
  size_t num;
  double *x;                  /* 3 num: x0 y0 z0 x1 ... */
  double *m, *h, *rho, *u, *P, *T, *s;
  int *mat_id;
};

/* Places `num` equal-mass particles following the profile (nested shells;
 * h = eta (m / rho)^(1/3), eta 0: 1.2348).  The caller frees `out` with
 * eos_planet_particles_free. */
int eos_planet_particles_make(const struct eos_planet_profile *profile, size_t num,
                              unsigned long long seed, double eta,
                              struct eos_planet_particles *out);
void eos_planet_particles_free(struct eos_planet_particles *particles);

/* The impactor's position and velocity relative to the target, at
 * `separation` between centres, for contact at impact parameter b = sin B
 * with speed v_contact (the Keplerian orbit; at contact the impactor moves
 * along -x at y = +b (R_t + R_i)), and the time until contact. */
int eos_planet_impact_orbit(double M_t, double M_i, double R_t, double R_i, double b,
                            double v_contact, double separation, double position[3],
                            double velocity[3], double *time_to_contact);

#ifdef __cplusplus
}
#endif

#endif /* EOSKIT_PLANET_H */
