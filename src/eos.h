/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the library's C entry points (initialisation, units, printing).
 *
 * The kernels in equation_of_state.h read the global that eos_init() fills
 * (`eos`; `eoskit_eos` in the planetary build); call eos_init() once before
 * any gas_*() function and eos_clean() at the end.  Everything here has C
 * linkage and returns an eos_status code where it can fail (see eos_errno.h
 * for the error handler). */
#ifndef EOSKIT_EOS_H
#define EOSKIT_EOS_H

#include <stddef.h>
#include <stdio.h>

#include "eos_errno.h"

#ifdef __cplusplus
extern "C" {
#endif

/* SWIFT's InternalUnitSystem: the five base units in cgs. */
struct eos_unit_system {
  double UnitMass_in_cgs;
  double UnitLength_in_cgs;
  double UnitVelocity_in_cgs;
  double UnitCurrent_in_cgs;
  double UnitTemp_in_cgs;
};

/* Quantities the library converts between internal units and SI. */
enum eos_quantity {
  eos_quantity_mass = 0,
  eos_quantity_length,
  eos_quantity_time,
  eos_quantity_velocity,
  eos_quantity_temperature,
  eos_quantity_density,          /* kg/m^3 */
  eos_quantity_specific_energy,  /* J/kg */
  eos_quantity_pressure,         /* Pa */
  eos_quantity_specific_entropy, /* J/K/kg */
  eos_quantity_count
};

/* Where a state (rho, u) lies against the table of its material, as
 * gas_out_of_table_from_internal_energy() returns it: 0 inside, else these
 * bits.  The functions still answer outside (SWIFT's extrapolation); the
 * flags let a caller count and report such states.  Always 0 in the
 * ideal-gas and isothermal builds (no table). */
enum eos_table_flag {
  eos_table_density_low = 1,  /* rho below the table's density range */
  eos_table_density_high = 2, /* rho above it */
  eos_table_energy_low = 4,   /* u below the table's u range at that rho */
  eos_table_energy_high = 8,  /* u above it */
  eos_table_not_loaded = 16   /* planetary: the material is not loaded */
};

/* One "Section:key" = value pair of a host code's own parameter parser
 * (SWIFT's struct swift_params), for eos_init_options.parameters. */
struct eos_parameter {
  const char *key;   /* "Section:key" */
  const char *value; /* the text of the value, as the host read it */
  int used;          /* set by eos_init_with_options(): 1 if eoskit read the key */
};

/* Options of eos_init_with_options(); zero-initialise, then set what you need. */
struct eos_init_options {
  /* SWIFT-style YAML parameter file (EoS: and InternalUnitSystem: are read,
   * other sections ignored); NULL: defaults and SI internal units. */
  const char *parameter_file;
  /* Planetary: folder in which tables are found by their standard names when
   * the parameter file names no path; NULL: none. */
  const char *table_directory;
  /* Planetary: the MaterialIDs the run contains.  Only these materials are
   * built or loaded.  NULL: the EoS:planetary_use_* flags decide. */
  const int *material_ids;
  size_t num_material_ids;
  /* Non-zero: report on stderr what is loaded and how long it took. */
  int verbose;
  /* Planetary: folder of the HDF5 cache of prepared materials (created by
   * the caller; read-only or missing: built as without a cache).  NULL:
   * EoS:table_cache_directory if set, else no cache. */
  const char *cache_directory;
  /* Planetary: non-zero: a material that cannot be built (a missing table,
   * a bad parameter file) does not fail the initialisation; it is left
   * unloaded (its functions give NaN) and eos_material_error() gives the
   * reason.  0: the first failure fails eos_init_with_options and nothing is
   * loaded. */
  int allow_partial;
  /* Parameters from a host's parser instead of a file (parameter_file must
   * then be NULL): read exactly as the same keys in a file would be, and
   * each pair's `used` says whether eoskit read it.  parameters_name names
   * them in messages (e.g. the host's parameter file); NULL: "(host)". */
  struct eos_parameter *parameters;
  size_t num_parameters;
  const char *parameters_name;
  /* The internal units; NULL: InternalUnitSystem: of the parameters. */
  const struct eos_unit_system *units;
};

/* Initialises the configured equation of state from a parameter file (NULL
 * for the defaults).  Returns EOS_SUCCESS or an error code; EOS_ESTATE if
 * the EoS is already initialised.
 *
 * Threads: eos_init*() and eos_clean() are serialised.  Of several
 * concurrent eos_init*() calls exactly one succeeds; the others wait for it
 * and return EOS_ESTATE (or, if it failed, the next one tries).  The gas_*()
 * kernels read the global the initialisation fills without any lock or
 * atomic (the hot path stays free of them), so they may run on any number of
 * threads at once, but not while eos_init*() or eos_clean() runs:
 * eos_clean() frees the tables a kernel may be reading.  Initialise before
 * the threads start evaluating and clean after they have stopped, as SWIFT
 * does. */
int eoskit_init(const char *parameter_file);

/* As eos_init(), with the options above. */
int eos_init_with_options(const struct eos_init_options *options);

/* Why material mat_id could not be built by the last eos_init_with_options()
 * with allow_partial set; NULL when it was built, not requested, or the
 * initialisation was not partial. */
const char *eos_material_error(int mat_id);

/* Non-zero once eos_init*() has succeeded (and until eos_clean()). */
int eos_is_initialised(void);

/* Prints the equation of state, its parameters and the units to `stream`. */
void eoskit_print(FILE *stream);

/* SWIFT's short names of eoskit_init() and eoskit_print().  A host that has
 * its own eos_init() and eos_print() (SWIFT's planetary interface, see
 * doc/swift.md) defines EOSKIT_HOST_EOS_NAMES before including eoskit's
 * headers and calls the eoskit_ names. */
#ifndef EOSKIT_HOST_EOS_NAMES
int eos_init(const char *parameter_file);
void eos_print(FILE *stream);
#endif

/* Frees everything eos_init*() allocated; the EoS may then be initialised
 * again.  Waits for an eos_init*() in progress; must not run while another
 * thread may call a gas_*() kernel (see eos_init). */
void eos_clean(void);

/* The internal unit system in use (SI until eos_init*() sets it). */
const struct eos_unit_system *eos_internal_units(void);

/* Factor f with  value_SI = f * value_internal  for quantity q. */
double eos_internal_to_si(enum eos_quantity q);

#ifdef __cplusplus
}
#endif

#endif /* EOSKIT_EOS_H */
