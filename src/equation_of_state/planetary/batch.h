/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the batch API of the planetary EoS (C99 and C++17, header-inline).
 *
 * Evaluates one function for arrays of (rho, u): out[i] = f(rho[i], u[i],
 * mat_id[i]) for i < n, with exactly the result of the scalar function
 * gas_<f>() (the loops call the same inlined family kernels).  Three forms
 * per function:
 *
 *   eos_batch_<f>(n, rho, u, mat_ids, out)          per-particle MaterialIDs
 *   eos_batch_<f>_block(n, rho, u, mat_id, out)     one MaterialID for all
 *   eos_batch_<f>_material(n, rho, u, &m, out)      one loaded material
 *
 * The per-particle form groups the particles by material in chunks of
 * EOS_BATCH_CHUNK: a chunk whose particles all have the same material runs
 * the family loop in place; otherwise the chunk is counting-sorted by
 * material slot, gathered into contiguous buffers, evaluated with one
 * family loop per material (no per-particle dispatch) and scattered back.
 * The family loops are plain counted loops over contiguous arrays with the
 * parameter struct hoisted, which the compiler vectorises where the kernel
 * allows it; a family whose scalar kernel branches writes a branch-free
 * batch kernel of its own with the same bits (EOS_PLANETARY_BATCH_KERNELS in
 * families.def: Tillotson's P, the resampled SESAME functions).
 *
 * The generic parts are ordinary inline functions taking the function as
 * an enum constant (folded away when inlined); the only stamped-out code is
 * one loop per (family, function) and one line per public function.
 * Inputs and outputs may not overlap.  n = 0 is allowed. */
#ifndef EOSKIT_PLANETARY_BATCH_H
#define EOSKIT_PLANETARY_BATCH_H

#include <stddef.h>

#include "equation_of_state.h"

/* Particles grouped at a time by the per-particle form (stack buffers of
 * about 15 * EOS_BATCH_CHUNK bytes). */
#define EOS_BATCH_CHUNK 512

/* The functions with a batch form, X(function, arg) each. */
#define EOS_BATCH_FUNCTIONS(X, arg)         \
  X(pressure_from_internal_energy, arg)     \
  X(soundspeed_from_internal_energy, arg)   \
  X(temperature_from_internal_energy, arg)  \
  X(entropy_from_internal_energy, arg)      \
  X(dP_drho_from_internal_energy, arg)      \
  X(dP_du_from_internal_energy, arg)        \
  X(gruneisen_parameter_from_internal_energy, arg) \
  X(bulk_modulus_from_internal_energy, arg) \
  X(specific_heat_from_internal_energy, arg)

enum eos_batch_function {
#define EOS_BATCH_ENUM_(function, unused) eos_batch_fn_##function,
  EOS_BATCH_FUNCTIONS(EOS_BATCH_ENUM_, ~)
#undef EOS_BATCH_ENUM_
  eos_batch_function_count
};

/* eos_batch_family_<token>(f, n, a, b, p, out): out[i] = <token>_<f>(a[i],
 * b[i], p), one plain loop per function. */
#define EOS_BATCH_LOOP_(function, token)                                 \
  case eos_batch_fn_##function:                                          \
    EOS_SIMD_LOOP                                                        \
    for (i = 0; i < n; ++i) out[i] = token##_##function(a[i], b[i], p);  \
    return;
/* A family's own batch kernel (EOS_PLANETARY_BATCH_KERNELS): the test is
 * of constants, so each family keeps only its own. */
#define EOS_BATCH_OWN_(own, function, token)                                         \
  if ((int)eos_family_##own == (int)eos_family_##token &&                            \
      f == eos_batch_fn_##function) {                                                \
    own##_batch_##function(n, a, b, (const struct own##_params *)(const void *)p, out); \
    return;                                                                          \
  }
#define EOS_BATCH_FAMILY_(token, unused)                                               \
  EOS_INLINE void eos_batch_family_##token(enum eos_batch_function f, size_t n,        \
                                           const float *a, const float *b,             \
                                           const struct token##_params *p, float *out) { \
    size_t i;                                                                          \
    EOS_PLANETARY_BATCH_KERNELS(EOS_BATCH_OWN_, token)                                 \
    switch (f) {                                                                       \
      EOS_BATCH_FUNCTIONS(EOS_BATCH_LOOP_, token)                                      \
      default:                                                                         \
        return;                                                                        \
    }                                                                                  \
  }
EOS_PLANETARY_FAMILIES(EOS_BATCH_FAMILY_, ~)
#undef EOS_BATCH_FAMILY_
#undef EOS_BATCH_OWN_
#undef EOS_BATCH_LOOP_

/* out[i] = f(a[i], b[i]) for one loaded material m (NaN if m is the
 * unloaded sentinel). */
EOS_INLINE void eos_batch_material(enum eos_batch_function f, size_t n, const float *a,
                                   const float *b, const struct eos_material *m, float *out) {
  size_t i;
  switch (m->family) {
#define EOS_BATCH_CASE_(token, unused)                                    \
  case eos_family_##token:                                                \
    eos_batch_family_##token(f, n, a, b, &m->p.token, out);               \
    return;
    EOS_PLANETARY_FAMILIES(EOS_BATCH_CASE_, ~)
#undef EOS_BATCH_CASE_
    default:
      for (i = 0; i < n; ++i) out[i] = (float)NAN;
      return;
  }
}

/* The loaded slot of a MaterialID (0, the unloaded sentinel, for any
 * other). */
EOS_INLINE unsigned int eos_batch_slot(int mat_id) {
  const unsigned int id = (unsigned int)mat_id;
  return id < (unsigned int)eos_planetary_max_id ? eoskit_eos.slot[id] : 0u;
}

/* One chunk of at most EOS_BATCH_CHUNK particles with mixed materials:
 * counting sort by slot, gather, one family loop per material, scatter. */
EOS_INLINE void eos_batch_mixed_chunk(enum eos_batch_function f, size_t len, const float *a,
                                      const float *b, const int *mat_id, float *out) {
  unsigned short start[eos_planetary_max_loaded + 2];
  unsigned short fill[eos_planetary_max_loaded + 1];
  unsigned short order[EOS_BATCH_CHUNK];
  unsigned char slot[EOS_BATCH_CHUNK];
  float ga[EOS_BATCH_CHUNK], gb[EOS_BATCH_CHUNK], go[EOS_BATCH_CHUNK];
  size_t i;
  int s;
  for (s = 0; s < eos_planetary_max_loaded + 2; ++s) start[s] = 0;
  for (i = 0; i < len; ++i) {
    slot[i] = (unsigned char)eos_batch_slot(mat_id[i]);
    ++start[slot[i] + 1];
  }
  for (s = 1; s < eos_planetary_max_loaded + 2; ++s) start[s] += start[s - 1];
  for (s = 0; s <= eos_planetary_max_loaded; ++s) fill[s] = start[s];
  for (i = 0; i < len; ++i) {
    const unsigned short k = fill[slot[i]]++;
    order[k] = (unsigned short)i;
    ga[k] = a[i];
    gb[k] = b[i];
  }
  for (s = 0; s <= eos_planetary_max_loaded; ++s)
    if (start[s + 1] > start[s])
      eos_batch_material(f, (size_t)(start[s + 1] - start[s]), ga + start[s], gb + start[s],
                         &eoskit_eos.material[s], go + start[s]);
  for (i = 0; i < len; ++i) out[order[i]] = go[i];
}

/* out[i] = f(a[i], b[i], mat_id[i]) for i < n. */
EOS_INLINE void eos_batch_mixed(enum eos_batch_function f, size_t n, const float *a,
                                const float *b, const int *mat_id, float *out) {
  size_t c0, i;
  for (c0 = 0; c0 < n; c0 += EOS_BATCH_CHUNK) {
    const size_t len = (n - c0 < EOS_BATCH_CHUNK) ? n - c0 : EOS_BATCH_CHUNK;
    int same = 1;
    for (i = 1; i < len; ++i) same &= (mat_id[c0 + i] == mat_id[c0]);
    if (same)
      eos_batch_material(f, len, a + c0, b + c0, eos_planetary_material(mat_id[c0]), out + c0);
    else
      eos_batch_mixed_chunk(f, len, a + c0, b + c0, mat_id + c0, out + c0);
  }
}

/* The public forms, one line per function. */
#define EOS_BATCH_API_(function, unused)                                                    \
  EOS_INLINE void eos_batch_##function##_material(size_t n, const float *a, const float *b, \
                                                  const struct eos_material *m, float *out) { \
    eos_batch_material(eos_batch_fn_##function, n, a, b, m, out);                              \
  }                                                                                         \
  EOS_INLINE void eos_batch_##function##_block(size_t n, const float *a, const float *b,    \
                                               enum eos_planetary_material_id mat_id,       \
                                               float *out) {                                \
    eos_batch_material(eos_batch_fn_##function, n, a, b, eos_planetary_material(mat_id), out); \
  }                                                                                         \
  EOS_INLINE void eos_batch_##function(size_t n, const float *a, const float *b,            \
                                       const int *mat_id, float *out) {                     \
    eos_batch_mixed(eos_batch_fn_##function, n, a, b, mat_id, out);                            \
  }
EOS_BATCH_FUNCTIONS(EOS_BATCH_API_, ~)
#undef EOS_BATCH_API_

#endif /* EOSKIT_PLANETARY_BATCH_H */
