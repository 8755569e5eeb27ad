/* eoskit's tests, fake SWIFT tree: SWIFT's ticks, getticks() and
 * clocks_from_ticks() (milliseconds). */
#ifndef SWIFT_CLOCKS_H
#define SWIFT_CLOCKS_H
typedef unsigned long long ticks;
ticks getticks(void);
double clocks_from_ticks(ticks tics);
#endif
