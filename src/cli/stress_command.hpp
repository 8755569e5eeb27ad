/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit stress: the stress suite of src/stress/ as a subcommand. */
#ifndef EOSKIT_CLI_STRESS_COMMAND_HPP
#define EOSKIT_CLI_STRESS_COMMAND_HPP

#include <cstdint>
#include <iosfwd>
#include <string>

namespace eoskit::cli {

struct StressOptions {
  bool long_mode = false; /* --long: >= 1e7 random points per family */
  std::string params;     /* --params FILE ("" for defaults) */
  std::string tables;     /* --tables DIR ("" for none) */
  std::string materials;  /* --materials IDS: "100,101,300-303" ("" for all) */
  std::uint64_t seed = 1; /* --seed N */
  unsigned threads = 0;   /* --threads N (0: all cores) */
};

/* Runs the stress suite and prints its tables to `out`.  Returns 0 when no
 * policy violation was found, 1 when one was, 2 when the run could not be
 * made (bad --materials, a requested material that cannot be loaded, or a
 * parameter file that does not initialise). */
int run_stress(const StressOptions &opt, std::ostream &out, std::ostream &err);

}  // namespace eoskit::cli

#endif /* EOSKIT_CLI_STRESS_COMMAND_HPP */
