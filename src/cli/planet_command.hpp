/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit planet: profiles, particles and impact initial conditions from a
 * YAML file (see doc/planets.md). */
#ifndef EOSKIT_CLI_PLANET_COMMAND_HPP
#define EOSKIT_CLI_PLANET_COMMAND_HPP

#include <iosfwd>
#include <string>

namespace eoskit::cli {

struct PlanetCliOptions {
  std::string output_dir;      /* folder of every output ("": the current directory) */
  std::string tables;          /* EoS table folder ("": EoS:table_directory or none) */
  std::string check_particles; /* an IC file to compare with the profile ("": none) */
  long particles = -1;         /* overrides Particles:number / Impact:number (-1: no) */
  int threads = 0;             /* OpenMP threads of the density check (0: default) */
  bool check = false;          /* SPH density error of the particles made */
  bool no_plot = false;        /* skip the PNG */
};

/* Runs `eoskit planet FILE`.  The summary and progress go to `out`, errors
 * to `err`.  Returns the exit status (0 on success). */
int run_planet(const std::string &file, const PlanetCliOptions &opt, std::ostream &out,
               std::ostream &err);

}  // namespace eoskit::cli

#endif /* EOSKIT_CLI_PLANET_COMMAND_HPP */
