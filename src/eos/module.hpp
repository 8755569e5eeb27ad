/* eoskit: what each equation-of-state module's C++ side provides.
 *
 * Exactly one module is compiled into the library (the configured one): its
 * init.cpp, under src/equation_of_state/<eos>/, implements these functions
 * and defines the global `eos` the kernels read. */
#ifndef EOSKIT_EOS_MODULE_HPP
#define EOSKIT_EOS_MODULE_HPP

#include <ostream>
#include <string>
#include <vector>

#include "eos.h"

namespace eoskit {

class Parameters;
class UnitSystem;

/* A material the build supports (the non-planetary builds have one: 0). */
struct MaterialInfo {
  int id;
  std::string name;
  std::string family;
  std::string source;
  /* A typical state, SI (kg/m^3, J/kg), used to probe the functions. */
  double rho_ref_si;
  double u_ref_si;
  bool loaded;
  /* Requested but not built (eos_init_options.allow_partial): the reason. */
  std::string error = {};
};

namespace module {

/* Fills the global `eos` from the parameters, in internal units. */
void init(const Parameters &params, const UnitSystem &units, const eos_init_options &options);
/* The module's parameters, one per line, for eos_print and eoskit info. */
void print(std::ostream &out);
void clean();
/* Every material the build supports, and whether it is loaded now. */
std::vector<MaterialInfo> materials();

}  // namespace module
}  // namespace eoskit

#endif /* EOSKIT_EOS_MODULE_HPP */
