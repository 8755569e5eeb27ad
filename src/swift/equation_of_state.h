/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit's SWIFT adapter: SWIFT's planetary equation-of-state interface
 * (what SWIFT's src/equation_of_state/planetary/equation_of_state.h gives the
 * rest of SWIFT) implemented with eoskit.  eoskit-swift-setup turns SWIFT's
 * header into a shim that includes this file; doc/swift.md.
 *
 * It is compiled only inside SWIFT, after SWIFT's config.h, with SWIFT's src/
 * on the include path ahead of eoskit's.  It provides:
 *  - enum eos_planetary_material_id (SWIFT's names and numbers, from eoskit's
 *    registry) and the gas_*() functions with SWIFT's signatures: eoskit's
 *    planetary kernels, which read eoskit's tables (eoskit_eos);
 *  - struct eos_parameters, the type of SWIFT's global `eos` (defined by
 *    SWIFT's src/equation_of_state.c, initialised there as
 *    {.Til_iron.rho_0 = -1.f} on macOS): a small record of what eos_init()
 *    did, for eos_print() and the snapshots;
 *  - eos_init(), eos_print(), eos_print_snapshot() with SWIFT's arguments.
 * eoskit's own eos_init(const char *) and eos_print(FILE *) are hidden
 * (EOSKIT_HOST_EOS_NAMES) and called by their eoskit_ names; eoskit's
 * adiabatic_index.h gives way to SWIFT's (EOSKIT_HOST_ADIABATIC_INDEX). */
#ifndef EOSKIT_SWIFT_EQUATION_OF_STATE_H
#define EOSKIT_SWIFT_EQUATION_OF_STATE_H

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* What SWIFT's own planetary header includes (SWIFT files rely on them),
 * and SWIFT's parser, error and timing functions used below. */
#include "adiabatic_index.h"
#include "clocks.h"
#include "common_io.h"
#include "error.h"
#include "inline.h"
#include "parser.h"
#include "physical_constants.h"
#include "restart.h"
#include "units.h"
#ifdef WITH_MPI
#include <mpi.h>
#endif

#include "../eoskit_config.h"

/* SWIFT's configure defines EOS_PLANETARY and one HYDRO_GAMMA_*; eoskit's
 * configuration header adds its own: any other EoS macro, or a second
 * gamma, comes from an eoskit built differently. */
#if defined(EOS_IDEAL_GAS) || defined(EOS_ISOTHERMAL_GAS) || !defined(EOS_PLANETARY)
#error "eoskit's SWIFT adapter needs eoskit configured with --with-equation-of-state=planetary (see EOSKIT_EOS_NAME in eoskit/eoskit_config.h) and SWIFT configured with --with-equation-of-state=planetary"
#endif
#if (defined(HYDRO_GAMMA_5_3) + defined(HYDRO_GAMMA_7_5) + defined(HYDRO_GAMMA_4_3) + \
     defined(HYDRO_GAMMA_2_1)) != 1
#error "SWIFT's --with-adiabatic-index differs from eoskit's (EOSKIT_GAMMA_NAME in eoskit/eoskit_config.h): configure both with the same adiabatic index"
#endif

#define EOSKIT_HOST_EOS_NAMES 1
#define EOSKIT_HOST_ADIABATIC_INDEX 1
#include "../equation_of_state.h"

/* SWIFT's global `eos`.  Til_iron.rho_0 only takes SWIFT's initialiser; the
 * materials themselves live in eoskit (eoskit_eos). */
struct eos_parameters {
  struct {
    float rho_0;
  } Til_iron;
  int initialised;
  /* EoS:planetary_soundspeed was "swift". */
  int soundspeed_swift;
  /* Wall-clock seconds eos_init() spent in eoskit (this rank). */
  double init_seconds;
  /* eoskit_swift_fingerprint() of the materials. */
  unsigned long long fingerprint;
};

extern struct eos_parameters eos;

/* The registry's name of a MaterialID ("" if it has none). */
INLINE static const char *eoskit_swift_material_name(int mat_id) {
  switch (mat_id) {
#define EOS_MATERIAL(id, symbol, family, kind, name, key, file, version, bytes, sha256, source) \
  case id:                                                                                   \
    return name;
#include "../equation_of_state/planetary/materials.def"
#undef EOS_MATERIAL
    default:
      return "";
  }
}

/* The value of `key` in SWIFT's parameters as read (NULL if absent),
 * without marking it used. */
INLINE static const char *eoskit_swift_peek(const struct swift_params *params,
                                            const char *key) {
  for (int i = 0; i < params->paramCount; i++)
    if (strcmp(params->data[i].name, key) == 0) return params->data[i].value;
  return NULL;
}

/* The internal units: SWIFT passes the snapshot units when it restores a
 * restart dump (engine_struct_restore); where those differ from
 * InternalUnitSystem (Snapshots: unit keys), the latter are what the
 * particles are in. */
INLINE static struct eos_unit_system eoskit_swift_units(const struct unit_system *us,
                                                        struct swift_params *params) {
  struct unit_system internal = *us;
  struct eos_unit_system u;
  if (eoskit_swift_peek(params, "InternalUnitSystem:UnitMass_in_cgs")) {
    units_init_from_params(&internal, params, "InternalUnitSystem");
    if (!units_are_equal(&internal, us))
      message("eoskit: the units passed in differ from InternalUnitSystem: the equation "
              "of state uses InternalUnitSystem, as the particles do.");
  }
  u.UnitMass_in_cgs = internal.UnitMass_in_cgs;
  u.UnitLength_in_cgs = internal.UnitLength_in_cgs;
  u.UnitVelocity_in_cgs = internal.UnitLength_in_cgs / internal.UnitTime_in_cgs;
  u.UnitCurrent_in_cgs = internal.UnitCurrent_in_cgs;
  u.UnitTemp_in_cgs = internal.UnitTemperature_in_cgs;
  return u;
}

/* A digest of the loaded materials (FNV-1a over P, c_s, s and T of each at
 * 16 x 16 states, rho 1e-3 - 1e5 kg/m^3 and u 1e2 - 1e9 J/kg): eos_init()
 * prints it, so that a restart can be seen to rebuild the same materials. */
INLINE static unsigned long long eoskit_swift_fingerprint(void) {
  const double f_rho = eos_internal_to_si(eos_quantity_density);
  const double f_u = eos_internal_to_si(eos_quantity_specific_energy);
  unsigned long long h = 14695981039346656037ull;
  for (int s = 1; s <= eoskit_eos.num_loaded; s++) {
    const enum eos_planetary_material_id id =
        (enum eos_planetary_material_id)eoskit_eos.material[s].mat_id;
    for (int i = 0; i < 16; i++)
      for (int j = 0; j < 16; j++) {
        const float rho = (float)(1e-3 * pow(1e8, i / 15.) / f_rho);
        const float u = (float)(1e2 * pow(1e7, j / 15.) / f_u);
        const float v[4] = {gas_pressure_from_internal_energy(rho, u, id),
                            gas_soundspeed_from_internal_energy(rho, u, id),
                            gas_entropy_from_internal_energy(rho, u, id),
                            gas_temperature_from_internal_energy(rho, u, id)};
        const unsigned char *b = (const unsigned char *)v;
        for (size_t k = 0; k < sizeof v; k++) h = (h ^ b[k]) * 1099511628211ull;
      }
  }
  return h;
}

/**
 * @brief Initialises the planetary equation of state with eoskit.
 *
 * Builds the materials the EoS:planetary_use_* flags name, from SWIFT's own
 * parameters (so -P EoS:... overrides apply, and SWIFT's used-parameter
 * files list each EoS: key eoskit read), in SWIFT's internal units.  Tables
 * are checked as eoskit always checks them; with EoS:table_cache_directory
 * (made if missing), prepared materials come from eoskit's HDF5 cache, and
 * under MPI rank 0 builds or reads them first so that the other ranks read
 * the cache instead of parsing the text tables.  Called again on a restart, it
 * rebuilds the same materials.  A failure stops SWIFT with eoskit's message
 * (file, line, key and what was expected).
 *
 * @param e The #eos_parameters (SWIFT's global eos).
 * @param phys_const The physical constants (eoskit uses CODATA 2018).
 * @param us The internal unit system.
 * @param params The parsed parameters.
 */
INLINE static void eos_init(struct eos_parameters *e, const struct phys_const *phys_const,
                            const struct unit_system *us, struct swift_params *params) {
  struct eos_parameter *pairs =
      (struct eos_parameter *)malloc((size_t)(params->paramCount + 1) * sizeof *pairs);
  int *which = (int *)malloc((size_t)(params->paramCount + 1) * sizeof *which);
  size_t n = 0;
  const struct eos_unit_system units = eoskit_swift_units(us, params);
  const char *cache = eoskit_swift_peek(params, "EoS:table_cache_directory");
  const char *cs = eoskit_swift_peek(params, "EoS:planetary_soundspeed");
  struct eos_init_options options;
  eos_error_handler_t *handler;
  int rank = 0, nranks = 1, status;
  const ticks tic = getticks();
  (void)phys_const;
  if (pairs == NULL || which == NULL) error("eoskit: out of memory");

  for (int i = 0; i < params->paramCount; i++) {
    if (strncmp(params->data[i].name, "EoS:", 4) != 0) continue;
    pairs[n].key = params->data[i].name;
    pairs[n].value = params->data[i].value;
    pairs[n].used = 0;
    which[n] = i;
    n++;
  }
  memset(&options, 0, sizeof options);
  options.parameters = pairs;
  options.num_parameters = n;
  options.parameters_name = params->fileName;
  options.units = &units;

#ifdef WITH_MPI
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &nranks);
#endif
  const int rank0_first = cache != NULL && cache[0] != '\0' && nranks > 1;
  /* The cache folder is made here (eoskit itself only uses an existing one). */
  if (rank == 0 && cache != NULL && cache[0] != '\0' && mkdir(cache, 0777) != 0 &&
      errno != EEXIST)
    message("eoskit: cannot create EoS:table_cache_directory '%s' (%s): no cache", cache,
            strerror(errno));
#ifdef WITH_MPI
  if (rank0_first && rank != 0) MPI_Barrier(MPI_COMM_WORLD);
#endif
  if (eos_is_initialised()) eos_clean(); /* a second eos_init() rebuilds */
  handler = eos_set_error_handler(NULL); /* the message goes to error() */
  status = eos_init_with_options(&options);
  eos_set_error_handler(handler);
#ifdef WITH_MPI
  if (rank0_first && rank == 0) MPI_Barrier(MPI_COMM_WORLD);
#endif
  if (status != EOS_SUCCESS)
    error("eoskit could not initialise the planetary equation of state: %s [%s]",
          eos_last_error_message(), eos_strerror(status));

  /* What eoskit read is used; defaults SWIFT recorded are used already. */
  for (size_t k = 0; k < n; k++) {
    char value[PARSER_MAX_LINE_SIZE];
    if (pairs[k].used && !params->data[which[k]].is_default)
      parser_get_param_string(params, pairs[k].key, value);
  }
  free(pairs);
  free(which);

  e->initialised = 1;
  e->soundspeed_swift = cs != NULL && strcmp(cs, "swift") == 0;
  e->init_seconds = clocks_from_ticks(getticks() - tic) / 1000.;
  e->fingerprint = eoskit_swift_fingerprint();
  if (rank == 0) {
    message("eoskit %s: %d planetary material(s) ready in %.3f s%s%s; fingerprint %016llx.",
            EOSKIT_VERSION, eoskit_eos.num_loaded, e->init_seconds,
            rank0_first ? ", rank 0 first, table cache " : (cache ? ", table cache " : ""),
            cache ? cache : "", e->fingerprint);
    if (eoskit_eos.num_loaded == 0)
      message("eoskit: no EoS:planetary_use_* flag is set: every gas_*() function gives NaN.");
  }
}

/**
 * @brief Prints the equation of state and its materials.
 *
 * @param e The #eos_parameters
 */
INLINE static void eos_print(const struct eos_parameters *e) {
  message("Equation of state: Planetary.");
  message("Equation of state library: eoskit %s, sound speed %s.", EOSKIT_VERSION,
          e->soundspeed_swift ? "from SWIFT's formulas" : "thermodynamic");
  for (int s = 1; s <= eoskit_eos.num_loaded; s++)
    message("Planetary material %d: %s", eoskit_eos.material[s].mat_id,
            eoskit_swift_material_name(eoskit_eos.material[s].mat_id));
}

#if defined(HAVE_HDF5)
/**
 * @brief Writes the equation of state to the snapshot: SWIFT's attribute,
 * the library, the sound-speed choice and the materials ("ID name; ...").
 *
 * @param h_grpsph the snapshot's /HydroScheme group
 * @param e the parameters eos_init() filled
 */
INLINE static void eos_print_snapshot(hid_t h_grpsph, const struct eos_parameters *e) {
  char list[64 * (eos_planetary_max_loaded + 1)];
  size_t len = 0;
  list[0] = '\0';
  for (int s = 1; s <= eoskit_eos.num_loaded && len < sizeof list; s++) {
    const int id = eoskit_eos.material[s].mat_id;
    const int w = snprintf(list + len, sizeof list - len, "%s%d %s", s > 1 ? "; " : "", id,
                           eoskit_swift_material_name(id));
    if (w > 0) len += (size_t)w;
  }
  io_write_attribute_s(h_grpsph, "Equation of state", "Planetary");
  io_write_attribute_s(h_grpsph, "Equation of state library", "eoskit " EOSKIT_VERSION);
  io_write_attribute_s(h_grpsph, "Equation of state sound speed",
                       e->soundspeed_swift ? "swift" : "thermodynamic");
  io_write_attribute_s(h_grpsph, "Equation of state materials", list);
  snprintf(list, sizeof list, "%016llx", e->fingerprint);
  io_write_attribute_s(h_grpsph, "Equation of state fingerprint", list);
}
#endif

#endif /* EOSKIT_SWIFT_EQUATION_OF_STATE_H */
