/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit sph: the SPH driver as a subcommand (see doc/sph.md). */
#ifndef EOSKIT_CLI_SPH_COMMAND_HPP
#define EOSKIT_CLI_SPH_COMMAND_HPP

#include <iosfwd>
#include <string>

namespace eoskit::cli {

struct SphCliOptions {
  int threads = 0;            /* OpenMP threads (0: OMP_NUM_THREADS or all cores) */
  bool quiet = false;         /* no progress lines */
  std::string output_dir;     /* snapshot folder ("": the current directory) */
  std::string tables;         /* EoS table folder ("": EoS:table_directory or none) */
  std::string demo;           /* --demo NAME: a built-in scene (sph::demo_names()); "" with no
                                 parameter file: the default demo (sod) */
  int demo_resolution = 0;    /* built-in demo: left particles per unit length (0: default) */
  bool no_snapshots = false;  /* run without writing snapshots */
  bool restart = false;       /* continue from the checkpoint (Restarts:subdir/basename.rst) */
};

/* eoskit sph: runs the SWIFT-style parameter file `params_file`, or the
 * built-in demo opt.demo (sod when params_file and opt.demo are both "").
 * A parameter file and a demo together, an unknown demo name (the message
 * lists the valid ones) and --restart without a file are errors.  Progress
 * and the summary go to `out`, errors to `err`.  Returns the exit status (0
 * on success). */
int run_sph(const std::string &params_file, const SphCliOptions &opt, std::ostream &out,
            std::ostream &err);

}  // namespace eoskit::cli

#endif /* EOSKIT_CLI_SPH_COMMAND_HPP */
