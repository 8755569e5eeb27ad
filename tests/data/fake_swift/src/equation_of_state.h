/* eoskit's tests, fake SWIFT tree: SWIFT's src/equation_of_state.h picks the
 * configured equation of state; the fake has only the planetary one. */
#ifndef SWIFT_EQUATION_OF_STATE_H
#define SWIFT_EQUATION_OF_STATE_H
#include "config.h"
#if defined(EOS_PLANETARY)
#include "./equation_of_state/planetary/equation_of_state.h"
#else
#error "fake SWIFT tree: only EOS_PLANETARY"
#endif
#endif
