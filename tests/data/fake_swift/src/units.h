/* eoskit's tests, fake SWIFT tree: SWIFT's struct unit_system and the two
 * functions the adapter calls. */
#ifndef SWIFT_UNITS_H
#define SWIFT_UNITS_H
#include "parser.h"
struct unit_system {
  double UnitMass_in_cgs;
  double UnitLength_in_cgs;
  double UnitTime_in_cgs;
  double UnitCurrent_in_cgs;
  double UnitTemperature_in_cgs;
};
/* Reads <category>:UnitMass_in_cgs, UnitLength_in_cgs, UnitVelocity_in_cgs,
 * UnitCurrent_in_cgs, UnitTemp_in_cgs; time = length / velocity. */
void units_init_from_params(struct unit_system *us, struct swift_params *params,
                            const char *category);
int units_are_equal(const struct unit_system *a, const struct unit_system *b);
#endif
