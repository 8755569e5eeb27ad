/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the planetary multi-material equation of state
 * (--with-equation-of-state=planetary).
 *
 * SWIFT's functions with a trailing MaterialID.  The material is looked up
 * once (ID -> loaded slot) and the family's kernel is called through one
 * dispatch macro, EOS_PLANETARY_DISPATCH; there is no per-function switch
 * over materials.  A material that eos_init() did not load gives NaN, so a
 * missing material can never pass for a number. */
#ifndef EOSKIT_PLANETARY_EQUATION_OF_STATE_H
#define EOSKIT_PLANETARY_EQUATION_OF_STATE_H

#include <math.h>

#include "../../eos.h"
#include "families.def"

/* MaterialIDs, SWIFT's numbering, from the registry. */
enum eos_planetary_material_id {
#define EOS_MATERIAL(id, symbol, ...) eos_planetary_id_##symbol = id,
#include "materials.def"
#undef EOS_MATERIAL
};

/* Every MaterialID is below this (type * 100 + index, type <= 9). */
#define eos_planetary_max_id 1000

/* Material families (families.def): each has its own kernels and parameter
 * struct. */
enum eos_planetary_family {
  eos_family_none = 0, /* slot 0: the material is not loaded */
#define EOS_FAMILY_ENUM_(token, unused) eos_family_##token,
  EOS_PLANETARY_FAMILIES(EOS_FAMILY_ENUM_, ~)
#undef EOS_FAMILY_ENUM_
  eos_family_count
};

/* One loaded material: its family and the data its kernels read. */
struct eos_material {
  int family;
  int mat_id;
  union {
#define EOS_FAMILY_MEMBER_(token, unused) struct token##_params token;
    EOS_PLANETARY_FAMILIES(EOS_FAMILY_MEMBER_, ~)
#undef EOS_FAMILY_MEMBER_
  } p;
};

#define eos_planetary_max_loaded 64

struct eoskit_parameters {
  /* MaterialID -> index into material[]; 0 means not loaded. */
  unsigned char slot[eos_planetary_max_id];
  /* material[0] is the sentinel of unloaded IDs (family none). */
  struct eos_material material[eos_planetary_max_loaded + 1];
  int num_loaded;
};

#ifdef __cplusplus
extern "C" {
#endif

/* The parameters eos_init() fills (defined in the library).  Both names
 * carry eoskit's prefix: SWIFT, which this module can replace
 * (doc/swift.md), has its own `struct eos_parameters eos`. */
extern struct eoskit_parameters eoskit_eos;

#ifdef __cplusplus
}
#endif

/* The loaded material of an ID (the unloaded sentinel for any other ID). */
EOS_INLINE const struct eos_material *eos_planetary_material(int mat_id) {
  const unsigned int id = (unsigned int)mat_id;
  const int slot = id < (unsigned int)eos_planetary_max_id ? eoskit_eos.slot[id] : 0;
  return &eoskit_eos.material[slot];
}

/* The single dispatch: the loaded material's family kernel
 * <family>_<kernel>(a, b, params), one case per entry of families.def. */
#define EOS_PLANETARY_CASE_(token, kernel) \
  case eos_family_##token:                  \
    return token##_##kernel(a_, b_, &m_->p.token);
#define EOS_PLANETARY_DISPATCH_OR(kernel, mat_id, a, b, unloaded) \
  do {                                                               \
    const float a_ = (a), b_ = (b);                                  \
    const struct eos_material *m_ = eos_planetary_material(mat_id);  \
    switch (m_->family) {                                            \
      EOS_PLANETARY_FAMILIES(EOS_PLANETARY_CASE_, kernel)            \
      default:                                                       \
        return (unloaded);                                           \
    }                                                                \
  } while (0)
/* A material that is not loaded gives NaN. */
#define EOS_PLANETARY_DISPATCH(kernel, mat_id, a, b) \
  EOS_PLANETARY_DISPATCH_OR(kernel, mat_id, a, b, (float)NAN)

/* The same for the four-argument kernels. */
#define EOS_PLANETARY_CASE4_(token, kernel) \
  case eos_family_##token:                   \
    return token##_##kernel(a_, b_, c_, d_, &m_->p.token);
#define EOS_PLANETARY_DISPATCH4(kernel, mat_id, a, b, c, d)           \
  do {                                                               \
    const float a_ = (a), b_ = (b), c_ = (c), d_ = (d);              \
    const struct eos_material *m_ = eos_planetary_material(mat_id);  \
    switch (m_->family) {                                            \
      EOS_PLANETARY_FAMILIES(EOS_PLANETARY_CASE4_, kernel)           \
      default:                                                       \
        return (float)NAN;                                           \
    }                                                                \
  } while (0)

/* u(rho, s). */
EOS_INLINE float gas_internal_energy_from_entropy(
    float density, float entropy, enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH(internal_energy_from_entropy, mat_id, density, entropy);
}

/* P(rho, s). */
EOS_INLINE float gas_pressure_from_entropy(float density, float entropy,
                                           enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH(pressure_from_entropy, mat_id, density, entropy);
}

/* s(rho, P). */
EOS_INLINE float gas_entropy_from_pressure(float density, float pressure,
                                           enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH(entropy_from_pressure, mat_id, density, pressure);
}

/* c_s(rho, s). */
EOS_INLINE float gas_soundspeed_from_entropy(float density, float entropy,
                                             enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH(soundspeed_from_entropy, mat_id, density, entropy);
}

/* s(rho, u). */
EOS_INLINE float gas_entropy_from_internal_energy(
    float density, float u, enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH(entropy_from_internal_energy, mat_id, density, u);
}

/* P(rho, u). */
EOS_INLINE float gas_pressure_from_internal_energy(
    float density, float u, enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH(pressure_from_internal_energy, mat_id, density, u);
}

/* u(rho, P). */
EOS_INLINE float gas_internal_energy_from_pressure(
    float density, float pressure, enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH(internal_energy_from_pressure, mat_id, density, pressure);
}

/* c_s(rho, u). */
EOS_INLINE float gas_soundspeed_from_internal_energy(
    float density, float u, enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH(soundspeed_from_internal_energy, mat_id, density, u);
}

/* c_s(rho, P). */
EOS_INLINE float gas_soundspeed_from_pressure(float density, float pressure,
                                              enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH(soundspeed_from_pressure, mat_id, density, pressure);
}

/* T(rho, u). */
EOS_INLINE float gas_temperature_from_internal_energy(
    float density, float u, enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH(temperature_from_internal_energy, mat_id, density, u);
}

/* P(rho, T). */
EOS_INLINE float gas_pressure_from_density_and_temperature(
    float density, float temperature, enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH(pressure_from_density_and_temperature, mat_id, density,
                         temperature);
}

/* rho(P, T). */
EOS_INLINE float gas_density_from_pressure_and_temperature(
    float pressure, float temperature, enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH(density_from_pressure_and_temperature, mat_id, pressure,
                         temperature);
}

/* rho(P, u): the density at which the material has pressure P at internal
 * energy u (SWIFT's semantics).  Where several densities give P, the root
 * nearest rho_ref is chosen (the search starts there); rho_sph, the
 * particle's SPH density, is returned unchanged where no density can give P
 * (P or u non-positive). */
EOS_INLINE float gas_density_from_pressure_and_internal_energy(
    float pressure, float u, float rho_ref, float rho_sph,
    enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH4(density_from_pressure_and_internal_energy, mat_id, pressure, u,
                          rho_ref, rho_sph);
}

/* The physical specific entropy s(rho, u): in the planetary build this is
 * the same as gas_entropy_from_internal_energy(). */
EOS_INLINE float gas_specific_entropy_from_internal_energy(
    float density, float u, enum eos_planetary_material_id mat_id) {
  return gas_entropy_from_internal_energy(density, u, mat_id);
}

/* u(rho, T): the internal energy at which P(rho, T) evaluates P(rho, u). */
EOS_INLINE float gas_internal_energy_from_density_and_temperature(
    float density, float temperature, enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH(internal_energy_from_density_and_temperature, mat_id, density,
                         temperature);
}

/* dP/drho|_u. */
EOS_INLINE float gas_dP_drho_from_internal_energy(float density, float u,
                                                  enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH(dP_drho_from_internal_energy, mat_id, density, u);
}

/* dP/du|_rho. */
EOS_INLINE float gas_dP_du_from_internal_energy(float density, float u,
                                                enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH(dP_du_from_internal_energy, mat_id, density, u);
}

/* The Grueneisen parameter Gamma = (1/rho) dP/du|_rho. */
EOS_INLINE float gas_gruneisen_parameter_from_internal_energy(
    float density, float u, enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH(gruneisen_parameter_from_internal_energy, mat_id, density, u);
}

/* The isentropic bulk modulus K_s = rho c_s^2. */
EOS_INLINE float gas_bulk_modulus_from_internal_energy(float density, float u,
                                                       enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH(bulk_modulus_from_internal_energy, mat_id, density, u);
}

/* The specific heat capacity c_v = du/dT|_rho. */
EOS_INLINE float gas_specific_heat_from_internal_energy(float density, float u,
                                                        enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH(specific_heat_from_internal_energy, mat_id, density, u);
}

/* Where (rho, u) lies against the material's table: 0 inside, else
 * eos_table_flag bits (eos_table_not_loaded for a material eos_init() did
 * not load). */
EOS_INLINE int gas_out_of_table_from_internal_energy(float density, float u,
                                                     enum eos_planetary_material_id mat_id) {
  EOS_PLANETARY_DISPATCH_OR(out_of_table_from_internal_energy, mat_id, density, u,
                            (int)eos_table_not_loaded);
}

/* The batch (array) forms of the functions above. */
#include "batch.h"

#endif /* EOSKIT_PLANETARY_EQUATION_OF_STATE_H */
