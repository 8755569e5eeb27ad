/* eoskit: the batch API of the planetary EoS (C99 and C++17, header-inline).
 *
 * Evaluates one function for arrays of (rho, u): out[i] = f(rho[i], u[i],
 * mat_id[i]) for i < n, with exactly the result of the scalar function
 * gas_<f>() (the loops call the same inlined family kernels).  Two forms per
 * function:
 *
 *   eos_batch_<f>_block(n, rho, u, mat_id, out)    one MaterialID for all
 *   eos_batch_<f>(n, rho, u, mat_ids, out)         per-particle MaterialIDs
 *
 * The per-particle form groups the particles by material in chunks of
 * EOS_BATCH_CHUNK: a chunk whose particles all have the same material runs
 * the family loop in place; otherwise the chunk is counting-sorted by
 * material slot, gathered into contiguous buffers, evaluated with one
 * family loop per material (no per-particle dispatch) and scattered back.
 * The family loops are plain counted loops over contiguous arrays with the
 * parameter struct hoisted, which the compiler vectorises where the kernel
 * allows it (ideal gas; the branch-free parts of Tillotson) and which
 * stream through the tables otherwise.
 *
 * Every function is stamped out by the one macro EOS_BATCH_DEFINE below
 * from the family kernels <family>_<f>(a, b, params): nothing is written
 * per function.  Inputs and outputs may not overlap.  n = 0 is allowed. */
#ifndef EOSKIT_PLANETARY_BATCH_H
#define EOSKIT_PLANETARY_BATCH_H

#include <stddef.h>

#include "equation_of_state.h"

/* Particles grouped at a time by the per-particle form (stack buffers of
 * 4 * EOS_BATCH_CHUNK * 4 bytes). */
#define EOS_BATCH_CHUNK 512

#if defined(__GNUC__) && !defined(__clang__)
#define EOS_BATCH_IVDEP _Pragma("GCC ivdep")
#elif defined(__clang__)
#define EOS_BATCH_IVDEP _Pragma("clang loop vectorize(enable)")
#else
#define EOS_BATCH_IVDEP
#endif

/* One family loop: out[i] = <family>_<kernel>(a[i], b[i], p). */
#define EOS_BATCH_FAMILY_LOOP(family, kernel, params, n, a, b, out) \
  do {                                                              \
    const struct family##_params *p_ = (params);                    \
    size_t j_; /* not i_: the caller's loop index (-Wshadow) */    \
    EOS_BATCH_IVDEP                                                 \
    for (j_ = 0; j_ < (n); ++j_) (out)[j_] = family##_##kernel((a)[j_], (b)[j_], p_); \
  } while (0)

/* Stamps out eos_batch_<kernel>_block, eos_batch_<kernel>_material (one
 * loaded material) and eos_batch_<kernel> from the family kernels. */
#define EOS_BATCH_DEFINE(kernel)                                                          \
  EOS_INLINE void eos_batch_##kernel##_material(size_t n, const float *a, const float *b, \
                                                const struct eos_material *m, float *out) { \
    size_t i_;                                                                            \
    switch (m->family) {                                                                  \
      case eos_family_idg:                                                                \
        EOS_BATCH_FAMILY_LOOP(idg, kernel, &m->p.idg, n, a, b, out);                      \
        return;                                                                           \
      case eos_family_Til:                                                                \
        EOS_BATCH_FAMILY_LOOP(Til, kernel, &m->p.Til, n, a, b, out);                      \
        return;                                                                           \
      case eos_family_HM80:                                                               \
        EOS_BATCH_FAMILY_LOOP(HM80, kernel, &m->p.HM80, n, a, b, out);                    \
        return;                                                                           \
      case eos_family_SESAME:                                                             \
        EOS_BATCH_FAMILY_LOOP(SESAME, kernel, &m->p.SESAME, n, a, b, out);                \
        return;                                                                           \
      default:                                                                            \
        for (i_ = 0; i_ < n; ++i_) out[i_] = (float)NAN;                                  \
        return;                                                                           \
    }                                                                                     \
  }                                                                                       \
                                                                                          \
  EOS_INLINE void eos_batch_##kernel##_block(size_t n, const float *a, const float *b,    \
                                             enum eos_planetary_material_id mat_id,       \
                                             float *out) {                                \
    eos_batch_##kernel##_material(n, a, b, eos_planetary_material(mat_id), out);          \
  }                                                                                       \
                                                                                          \
  EOS_INLINE void eos_batch_##kernel(size_t n, const float *a, const float *b,            \
                                     const int *mat_id, float *out) {                     \
    size_t c0_;                                                                           \
    for (c0_ = 0; c0_ < n; c0_ += EOS_BATCH_CHUNK) {                                      \
      const size_t len_ = (n - c0_ < EOS_BATCH_CHUNK) ? n - c0_ : EOS_BATCH_CHUNK;        \
      const int *ids_ = mat_id + c0_;                                                     \
      size_t i_;                                                                          \
      int same_ = 1;                                                                      \
      for (i_ = 1; i_ < len_; ++i_) same_ &= (ids_[i_] == ids_[0]);                       \
      if (same_) {                                                                        \
        eos_batch_##kernel##_material(len_, a + c0_, b + c0_,                             \
                                      eos_planetary_material(ids_[0]), out + c0_);        \
        continue;                                                                         \
      }                                                                                   \
      {                                                                                   \
        /* Counting sort of the chunk by loaded slot, gather, evaluate, scatter. */       \
        unsigned short start_[eos_planetary_max_loaded + 2];                              \
        unsigned short order_[EOS_BATCH_CHUNK];                                           \
        unsigned char slot_[EOS_BATCH_CHUNK];                                             \
        float ga_[EOS_BATCH_CHUNK], gb_[EOS_BATCH_CHUNK], go_[EOS_BATCH_CHUNK];           \
        int s_;                                                                           \
        for (s_ = 0; s_ < eos_planetary_max_loaded + 2; ++s_) start_[s_] = 0;            \
        for (i_ = 0; i_ < len_; ++i_) {                                                   \
          const unsigned int id_ = (unsigned int)ids_[i_];                                \
          slot_[i_] = id_ < (unsigned int)eos_planetary_max_id ? eoskit_eos.slot[id_] : 0;\
          ++start_[slot_[i_] + 1];                                                        \
        }                                                                                 \
        for (s_ = 1; s_ < eos_planetary_max_loaded + 2; ++s_) start_[s_] += start_[s_ - 1]; \
        {                                                                                 \
          unsigned short fill_[eos_planetary_max_loaded + 1];                             \
          for (s_ = 0; s_ <= eos_planetary_max_loaded; ++s_) fill_[s_] = start_[s_];      \
          for (i_ = 0; i_ < len_; ++i_) {                                                 \
            const unsigned short k_ = fill_[slot_[i_]]++;                                 \
            order_[k_] = (unsigned short)i_;                                              \
            ga_[k_] = a[c0_ + i_];                                                        \
            gb_[k_] = b[c0_ + i_];                                                        \
          }                                                                               \
        }                                                                                 \
        for (s_ = 0; s_ <= eos_planetary_max_loaded; ++s_) {                              \
          const size_t lo_ = start_[s_], hi_ = start_[s_ + 1];                            \
          if (hi_ > lo_)                                                                  \
            eos_batch_##kernel##_material(hi_ - lo_, ga_ + lo_, gb_ + lo_,                \
                                          &eoskit_eos.material[s_], go_ + lo_);           \
        }                                                                                 \
        for (i_ = 0; i_ < len_; ++i_) out[c0_ + order_[i_]] = go_[i_];                    \
      }                                                                                   \
    }                                                                                     \
  }

EOS_BATCH_DEFINE(pressure_from_internal_energy)
EOS_BATCH_DEFINE(soundspeed_from_internal_energy)
EOS_BATCH_DEFINE(temperature_from_internal_energy)
EOS_BATCH_DEFINE(entropy_from_internal_energy)

#endif /* EOSKIT_PLANETARY_BATCH_H */
