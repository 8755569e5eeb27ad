/* eoskit's tests, fake SWIFT tree: the global `eos`, defined as SWIFT's
 * src/equation_of_state.c defines it for EOS_PLANETARY on macOS (the
 * initialiser the adapter's struct eos_parameters must accept). */
#include "equation_of_state.h"

struct eos_parameters eos = {.Til_iron.rho_0 = -1.f};
