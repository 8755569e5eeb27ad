/* eoskit's tests, fake SWIFT tree: SWIFT's INLINE. */
#ifndef SWIFT_INLINE_H
#define SWIFT_INLINE_H
#define INLINE inline
#endif
