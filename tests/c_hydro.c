/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: a small C "hydro" program, built against the installed headers
 * and library in strict C99 (and as C++17), as a C host code like SWIFT
 * would be.  It initialises the EoS, computes pressures, sound speeds and a
 * CFL time step for a row of particles, follows an adiabatic compression
 * with du = (P / rho^2) drho, and checks the results.
 * Usage: c_hydro [PARAMETER_FILE]   exit 0 on success. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "equation_of_state.h"

#if defined(EOS_PLANETARY)
#define MAT , eos_planetary_id_idg_def
#else
#define MAT
#endif

#define N_PART 64

static int failures = 0;

static void check(int ok, const char *what, double got, double want) {
  if (!ok) {
    fprintf(stderr, "c_hydro: FAIL %s: got %.9g, want %.9g\n", what, got, want);
    ++failures;
  }
}

int main(int argc, char **argv) {
  struct eos_init_options options;
  float rho[N_PART], u[N_PART], P[N_PART], c[N_PART];
  const int ids[1] = {0};
  double dt = 1e30, rho_c, u_c, drho;
  float A0, A1;
  int i, step;

  memset(&options, 0, sizeof options);
  options.parameter_file = argc > 1 ? argv[1] : NULL;
  options.material_ids = ids;
  options.num_material_ids = 1;
  if (eos_init_with_options(&options) != EOS_SUCCESS) {
    fprintf(stderr, "c_hydro: eos_init failed: %s\n", eos_last_error_message());
    return 1;
  }
  eos_print(stdout);

  for (i = 0; i < N_PART; ++i) {
    rho[i] = 1.f + 0.1f * (float)i;
    u[i] = 100.f + 10.f * (float)i;
    P[i] = gas_pressure_from_internal_energy(rho[i], u[i] MAT);
    c[i] = gas_soundspeed_from_internal_energy(rho[i], u[i] MAT);
    /* c^2 = gamma P / rho holds for every gas module. */
    check(fabs((double)c[i] * c[i] - hydro_gamma * P[i] / rho[i]) <=
              1e-5 * hydro_gamma * P[i] / rho[i],
          "c^2 = gamma P / rho", (double)c[i] * c[i], hydro_gamma * P[i] / rho[i]);
    check(fabs(gas_internal_energy_from_pressure(rho[i], P[i] MAT) -
               gas_internal_energy_from_pressure(rho[i], P[i] MAT)) == 0.,
          "deterministic", 0., 0.);
    if (0.01 / c[i] < dt) dt = 0.01 / c[i]; /* CFL with h = 0.01 */
  }
  check(dt > 0. && dt < 1e30, "CFL time step", dt, 0.);

#if !defined(EOS_ISOTHERMAL_GAS)
  /* Adiabatic compression by 10x (RK2): the entropy must not move. */
  rho_c = 1.;
  u_c = 1e3;
  drho = 9. / 10000.;
  A0 = gas_entropy_from_internal_energy(1.f, 1e3f MAT);
  for (step = 0; step < 10000; ++step) {
    const double k1 = gas_pressure_from_internal_energy((float)rho_c, (float)u_c MAT) /
                      (rho_c * rho_c);
    const double rm = rho_c + 0.5 * drho, um = u_c + 0.5 * drho * k1;
    const double k2 = gas_pressure_from_internal_energy((float)rm, (float)um MAT) / (rm * rm);
    u_c += drho * k2;
    rho_c += drho;
  }
  A1 = gas_entropy_from_internal_energy((float)rho_c, (float)u_c MAT);
  check(fabs(A1 - A0) <= 1e-4 * (fabs(A0) > 1. ? fabs(A0) : 1.), "entropy along an adiabat",
        A1, A0);
  check(fabs(gas_internal_energy_from_entropy((float)rho_c, A0 MAT) - u_c) <= 1e-4 * u_c,
        "u(rho, A) on the adiabat", gas_internal_energy_from_entropy((float)rho_c, A0 MAT), u_c);
#else
  (void)rho_c; (void)u_c; (void)drho; (void)A0; (void)A1; (void)step;
#endif

  printf("c_hydro: %d particles, dt = %.6g, P[0] = %.6g, c[0] = %.6g, T[0] = %.6g\n", N_PART,
         dt, (double)P[0], (double)c[0],
         (double)gas_temperature_from_internal_energy(rho[0], u[0] MAT));
  eos_clean();
  if (failures) fprintf(stderr, "c_hydro: %d check(s) failed\n", failures);
  return failures ? 1 : 0;
}
