/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit's tests: a stand-in for SWIFT's programs, built against the fake
 * SWIFT tree (tests/data/fake_swift) after eoskit-swift-setup has put its
 * shim in.  It calls the adapter as SWIFT does: eos_init() as swift.c does
 * at start and as engine.c does again on a restart, the gas_*() functions
 * as the planetary hydro schemes do, eos_print() and eos_print_snapshot().
 *
 * usage: swift_host [--us-mass-cgs X] [--default KEY:VALUE] SECTION:KEY:VALUE...
 *   The arguments are SWIFT's -P overrides; the parameters start with SI
 *   InternalUnitSystem keys and fileName "fake.yml".  --default adds a key
 *   as SWIFT's parser records a default (is_default, used).  --us-mass-cgs
 *   passes eos_init() units whose mass unit differs from InternalUnitSystem
 *   (as engine.c's snapshot units may).
 * Prints "used KEY 0|1" for every EoS: key, and one line per check. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "equation_of_state.h"

static struct swift_params params;

/* Every function SWIFT's hydro schemes call, at a grid of states around the
 * reference state of each loaded material (internal units = SI here). */
#define NUM_STATES 64
static void sample(float out[][5]) {
  int k = 0;
  for (int s = 1; s <= eoskit_eos.num_loaded; s++) {
    const enum eos_planetary_material_id id =
        (enum eos_planetary_material_id)eoskit_eos.material[s].mat_id;
    for (int i = 0; i < NUM_STATES / 8 && k < NUM_STATES; i++, k++) {
      const float rho = (id == 0 ? 1.f : 2000.f) * (0.5f + 0.25f * (float)i);
      const float u = (id == 0 ? 1e5f : 1e6f) * (1.f + (float)i);
      out[k][0] = gas_pressure_from_internal_energy(rho, u, id);
      out[k][1] = gas_soundspeed_from_internal_energy(rho, u, id);
      out[k][2] = gas_entropy_from_internal_energy(rho, u, id);
      out[k][3] = gas_internal_energy_from_entropy(rho, out[k][2], id);
      out[k][4] = gas_temperature_from_internal_energy(rho, u, id);
    }
  }
  for (; k < NUM_STATES; k++) memset(out[k], 0, sizeof out[k]);
}

int main(int argc, char **argv) {
  struct phys_const phys = {1.380649e-23, 1.67262192369e-27};
  struct unit_system us;
  float first[NUM_STATES][5], again[NUM_STATES][5];
  double us_mass = 0.;
  snprintf(params.fileName, sizeof params.fileName, "%s", "fake.yml");
  parser_set_param(&params, "InternalUnitSystem:UnitMass_in_cgs:1000");
  parser_set_param(&params, "InternalUnitSystem:UnitLength_in_cgs:100");
  parser_set_param(&params, "InternalUnitSystem:UnitVelocity_in_cgs:100");
  parser_set_param(&params, "InternalUnitSystem:UnitCurrent_in_cgs:1");
  parser_set_param(&params, "InternalUnitSystem:UnitTemp_in_cgs:1");
  for (int i = 1; i < argc; i++) {
    if (strcmp(argv[i], "--us-mass-cgs") == 0 && i + 1 < argc) {
      us_mass = strtod(argv[++i], NULL);
    } else if (strcmp(argv[i], "--default") == 0 && i + 1 < argc) {
      parser_set_param(&params, argv[++i]);
      params.data[params.paramCount - 1].is_default = 1;
      params.data[params.paramCount - 1].used = 1;
    } else {
      parser_set_param(&params, argv[i]);
    }
  }
  units_init_from_params(&us, &params, "InternalUnitSystem");
  if (us_mass > 0.) us.UnitMass_in_cgs = us_mass;

  /* swift.c: at start. */
  eos_init(&eos, &phys, &us, &params);
  for (int i = 0; i < params.paramCount; i++)
    if (strncmp(params.data[i].name, "EoS:", 4) == 0)
      printf("used %s %d\n", params.data[i].name, params.data[i].used);
  if (!eos.initialised) {
    printf("FAIL: eos.initialised not set\n");
    return 1;
  }
  printf("Til_iron.rho_0 %g (SWIFT's initialiser)\n", eos.Til_iron.rho_0);
  eos_print(&eos);
  eos_print_snapshot(7, &eos);
  sample(first);

  for (int s = 1; s <= eoskit_eos.num_loaded; s++) {
    const int id = eoskit_eos.material[s].mat_id;
    const struct eos_material *m = &eoskit_eos.material[s];
    /* Tillotson: expanded and cold, where SWIFT floors c^2 at A/rho_0. */
    const float rho = m->family == eos_family_Til ? 0.85f * m->p.Til.rho_0 : 2900.f;
    const float u = m->family == eos_family_Til ? 0.1f * m->p.Til.u_iv : 3e6f;
    const float c = gas_soundspeed_from_internal_energy(rho, u, (enum eos_planetary_material_id)id);
    const float sp = gas_entropy_from_internal_energy(rho, u, (enum eos_planetary_material_id)id);
    printf("material %d P %.9g c %.9g s %.9g\n", id,
           gas_pressure_from_internal_energy(rho, u, (enum eos_planetary_material_id)id), c, sp);
    if (m->family == eos_family_Til)
      printf("material %d c_s %s SWIFT's formula\n", id,
             c == Til_soundspeed_swift(rho, u, &m->p.Til) ? "equals" : "differs from");
    if (m->family == eos_family_HM80)
      printf("material %d c_s %s SWIFT's formula\n", id,
             c == HM80_soundspeed_swift(rho, u, &m->p.HM80) ? "equals" : "differs from");
  }

  /* engine.c: a restart calls eos_init() again with the restored parameters. */
  eos_init(&eos, &phys, &us, &params);
  sample(again);
  printf("restart: %s\n", memcmp(first, again, sizeof first) == 0
                              ? "every function identical at every sampled state"
                              : "FAIL: values changed");
  return memcmp(first, again, sizeof first) == 0 ? 0 : 1;
}
