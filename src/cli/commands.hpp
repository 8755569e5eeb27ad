/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the subcommands of the eoskit program, as functions so that the
 * tests can run them on strings. */
#ifndef EOSKIT_CLI_COMMANDS_HPP
#define EOSKIT_CLI_COMMANDS_HPP

#include <iosfwd>
#include <string>

namespace eoskit::cli {

struct EvalOptions {
  std::string params; /* parameter file ("" for defaults) */
  std::string tables; /* table folder ("" for none) */
};

/* eoskit eval: reads "MAT_ID RHO U" lines (SI) from `in` and writes
 * "MAT_ID RHO U P C_S T S" lines (SI, %.9g) to `out`.  Malformed lines are
 * reported on `err` with their line number; the good ones are still
 * answered.  Returns the exit status (0 when every line was answered). */
int run_eval(std::istream &in, std::ostream &out, std::ostream &err, const EvalOptions &opt);

struct InfoOptions {
  std::string params;
  std::string tables;
};

/* eoskit info: the configuration, the units and the material x function
 * matrix.  Returns the exit status. */
int run_info(std::ostream &out, std::ostream &err, const InfoOptions &opt);

/* eoskit materials: the material registry as Markdown tables (the source of
 * doc/materials.md), or (list) one line per material for get_eos_tables.sh
 * (examples/EoSTables/materials.list).  Returns the exit status. */
enum class MaterialsFormat { markdown, list };
int run_materials(std::ostream &out, MaterialsFormat format = MaterialsFormat::markdown);

}  // namespace eoskit::cli

#endif /* EOSKIT_CLI_COMMANDS_HPP */
