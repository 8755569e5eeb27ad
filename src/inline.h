/* eoskit: how the hot-path kernels are declared.  `static inline` is C99;
 * always_inline asks GCC/Clang to inline even at -O1, as SWIFT does. */
#ifndef EOSKIT_INLINE_H
#define EOSKIT_INLINE_H

#if defined(__GNUC__) || defined(__clang__)
#define EOS_INLINE __attribute__((always_inline)) static inline
#else
#define EOS_INLINE static inline
#endif

#endif /* EOSKIT_INLINE_H */
