/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: what each equation-of-state module's C++ side provides.
 *
 * Exactly one module is compiled into the library (the configured one): its
 * init.cpp, under src/equation_of_state/<eos>/, implements these functions
 * and defines the global `eos` the kernels read. */
#ifndef EOSKIT_EOS_MODULE_HPP
#define EOSKIT_EOS_MODULE_HPP

#include <ostream>
#include <string>
#include <utility>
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

/* What a family documents about its outputs (doc/stress.md checks it).  A
 * NaN input gives a NaN output in every family (doc/stress.md "NaN inputs");
 * finite inputs are always covered. */
struct OutputPolicy {
  /* A finite output (and c_s > 0) for every non-NaN float input, +-inf
   * included (clamped into the domain). */
  bool finite_for_every_non_nan_input = false;
};

/* The domain of a loaded material, internal units. */
struct MaterialDomain {
  /* A typical state where every function is well defined and its inverses
   * unique (the probe state of eoskit info). */
  double rho_ref = 1, u_ref = 1e5;
  /* Physical domain used for random states and round trips. */
  double rho_lo = 1e-3, rho_hi = 1e3, u_lo = 1e-1, u_hi = 1e11;
  /* The table's own range, when there is one. */
  bool has_rho_table = false, has_u_table = false;
  double trho_lo = 0, trho_hi = 0, tu_lo = 0, tu_hi = 0;
  /* Documented clamp ranges of the inverses. */
  bool has_rho_clamp = false, has_u_clamp = false;
  double crho_lo = 0, crho_hi = 0, cu_lo = 0, cu_hi = 0;
  /* rho(P, u) searches within a factor 10 of rho_ref. */
  bool rho_Pu_factor10 = false;
  /* Scale of the entropy (for absolute tolerances). */
  double s_scale = 1;
};

/* The domain of a material without a table of its own: four decades either
 * side of the reference state. */
inline MaterialDomain domain_around(double rho_ref, double u_ref) {
  MaterialDomain d;
  d.rho_ref = rho_ref;
  d.u_ref = u_ref;
  d.rho_lo = rho_ref * 1e-4;
  d.rho_hi = rho_ref * 1e4;
  d.u_lo = u_ref * 1e-4;
  d.u_hi = u_ref * 1e4;
  return d;
}

/* A line across which a formula changes branch or a table has an edge or a
 * node: the functions are continuous there (or documented not to be), and
 * the stress engine probes them across it. */
struct Seam {
  std::string where;         /* e.g. "u = u_iv (cold -> hybrid)" */
  int crossing;              /* 0: crossed in rho, 1: in the second argument */
  bool in_temperature;       /* the second argument is T (else u) */
  /* (value crossed, the other argument) per probe. */
  std::vector<std::pair<double, float>> points;
};

/* Everything a tool needs to know about a loaded material's family. */
struct MaterialDescription {
  OutputPolicy policy;
  MaterialDomain domain;
  std::vector<Seam> seams;
  /* Parameters printed under the material by eos_print, one per line. */
  std::string details;
};

namespace module {

/* Fills the global `eos` from the parameters, in internal units. */
void init(const Parameters &params, const UnitSystem &units, const eos_init_options &options);
/* The module's parameters, one per line, for eos_print and eoskit info. */
void print(std::ostream &out);
void clean();
/* Every material the build supports, and whether it is loaded now. */
std::vector<MaterialInfo> materials();
/* The policy, domain and seams of a loaded material (throws eoskit::Error
 * EOS_EMATERIAL for one that is not loaded). */
MaterialDescription describe(int mat_id);

}  // namespace module
}  // namespace eoskit

#endif /* EOSKIT_EOS_MODULE_HPP */
