/* eoskit's tests, fake SWIFT tree: SWIFT's planetary header includes
 * restart.h; nothing of it is used by the EoS. */
#ifndef SWIFT_RESTART_H
#define SWIFT_RESTART_H
#include <stdio.h>
#endif
