/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit planets from C (planetary build): an Earth-like Tillotson planet
 * through planet.h, built against the installed headers and library with
 * strict C99 flags.  Prints the summary; exits non-zero on any failure. */
#include <stdio.h>

#include "equation_of_state.h"
#include "planet/planet.h"

int main(void) {
  const int ids[2] = {100, 101};
  struct eos_init_options o = {0};
  struct eos_planet_spec s = {0};
  struct eos_planet_profile p = {0};
  struct eos_planet_particles a = {0};
  int rc;
  o.material_ids = ids;
  o.num_material_ids = 2;
  if (eos_init_with_options(&o) != EOS_SUCCESS) return 1;
  s.num_layers = 2;
  s.layer[0].mat_id = 100;
  s.layer[0].T_rho = eos_planet_power;
  s.layer[0].alpha = 2.;
  s.layer[1].mat_id = 101;
  s.layer[1].T_rho = eos_planet_power;
  s.layer[1].alpha = 2.;
  s.surface_pressure = 1e5;
  s.surface_temperature = 500.;
  s.mass = 5.9724e24;
  s.radius = 6.371e6;
  rc = eos_planet_profile_make(&s, &p);
  if (rc != EOS_SUCCESS) return 2;
  printf("C: R_1 = %.7g m, P_c = %.7g Pa, T_c = %.7g K, %lu rows\n", p.layer_radius[0], p.P_c,
         p.T_c, (unsigned long)p.num_points);
  rc = eos_planet_particles_make(&p, 1000, 1, 0., &a);
  if (rc != EOS_SUCCESS || a.num != 1000) return 3;
  eos_planet_particles_free(&a);
  eos_planet_profile_free(&p);
  /* Inverted layers: a status code and a message. */
  eos_set_error_handler(NULL);
  s.layer[0].mat_id = 101;
  s.layer[1].mat_id = 100;
  if (eos_planet_profile_make(&s, &p) != EOS_EDOM) return 4;
  printf("C: inverted layers give EOS_EDOM: %.60s...\n", eos_last_error_message());
  eos_clean();
  return !(p.r == NULL);
}
