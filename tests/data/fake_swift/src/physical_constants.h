/* eoskit's tests, fake SWIFT tree: SWIFT's struct phys_const (two of its
 * fields; eos_init receives it and eoskit does not read it). */
#ifndef SWIFT_PHYSICAL_CONSTANTS_H
#define SWIFT_PHYSICAL_CONSTANTS_H
struct phys_const {
  double const_boltzmann_k;
  double const_proton_mass;
};
#endif
