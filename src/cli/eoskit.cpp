/* SPDX-License-Identifier: LGPL-3.0-or-later */
/* eoskit: the command-line program. */
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "commands.hpp"
#include "planet_command.hpp"
#include "sph_command.hpp"
#include "stress_command.hpp"
#include "eoskit_config.h"

namespace {

/* The end of every subcommand: standard output flushed and closed, so that
 * output lost to a full disk or a closed descriptor is an error (exit 1 with
 * a message), never a silent success. */
int finish_stdout(int status) {
  errno = 0;
  std::cout.flush();
  bool failed = !std::cout;
  int e = failed ? errno : 0; /* 0: an earlier write failed, its errno is gone */
  if (!failed && (std::fflush(stdout) != 0 || std::ferror(stdout))) failed = true, e = errno;
  /* Closing reports what a delayed write (NFS, a full disk) could not do;
   * EBADF: standard output was closed before eoskit started. */
  if (!failed && ::close(STDOUT_FILENO) != 0 && errno != EBADF) failed = true, e = errno;
  if (!failed) return status;
  std::cerr << "eoskit: cannot write standard output ("
            << (e ? std::strerror(e) : "a write failed") << ")" << std::endl;
  return status ? status : 1;
}

}  // namespace

int main(int argc, char **argv) {
  /* std::cin and std::cout with their own buffers (eval streams millions of
   * lines); nothing in eoskit writes to stdout through C stdio. */
  std::ios::sync_with_stdio(false);
  /* Named explicitly: argv[0] is libtool's src/.libs/eoskit in a build tree. */
  CLI::App app{"eoskit " EOSKIT_VERSION
                   ": SWIFT-style equations of state for SPH (configured: " EOSKIT_EOS_NAME
                   ", gamma = " EOSKIT_GAMMA_NAME ")",
               "eoskit"};
  app.set_version_flag("--version", std::string("eoskit ") + EOSKIT_VERSION + " (" +
                                        EOSKIT_EOS_NAME + ", gamma " + EOSKIT_GAMMA_NAME +
                                        ")");
  app.require_subcommand(1);

  eoskit::cli::InfoOptions info;
  auto *info_cmd = app.add_subcommand(
      "info", "Show the configured EoS, gamma, units, and every material with its functions");
  info_cmd->add_option("--params", info.params, "SWIFT-style YAML parameter file")
      ->check(CLI::ExistingFile);
  info_cmd->add_option("--tables", info.tables, "Folder holding the EoS tables")
      ->check(CLI::ExistingDirectory);

  bool materials_list = false;
  auto *materials_cmd = app.add_subcommand(
      "materials", "Print the material registry of this build as a Markdown table");
  materials_cmd->add_flag("--list", materials_list,
                          "One line per material (ID symbol kind family file bytes sha256), "
                          "the table list of get_eos_tables.sh");

  eoskit::cli::EvalOptions eval;
  auto *eval_cmd = app.add_subcommand(
      "eval",
      "Read 'MAT_ID RHO U' lines (SI: kg/m^3, J/kg) from standard input and print "
      "'MAT_ID RHO U P C_S T S' (SI: Pa, m/s, K, J/K/kg)");
  eval_cmd->add_option("--params", eval.params, "SWIFT-style YAML parameter file")
      ->check(CLI::ExistingFile);
  eval_cmd->add_option("--tables", eval.tables, "Folder holding the EoS tables")
      ->check(CLI::ExistingDirectory);
  eval_cmd->footer(
      "Blank lines and '#' comments are ignored; MAT_ID is 0 in the non-planetary builds.\n"
      "A malformed line (or a RHO or U outside the single-precision range) is reported on\n"
      "stderr with its line number and makes the exit status non-zero, but every good line\n"
      "is still answered; a material that cannot be loaded is reported once and its lines\n"
      "are not answered.  Answers are written as the input arrives.");

  eoskit::cli::SphCliOptions sph;
  std::string sph_params;
  auto *sph_cmd = app.add_subcommand(
      "sph",
      "Run the SPH driver (SWIFT's planetary SPH) on a SWIFT-style parameter file, or a "
      "built-in demo (--demo NAME; without a file or --demo: the Sod shock tube, --demo sod)");
  sph_cmd->add_option("params", sph_params, "SWIFT-style YAML parameter file")
      ->check(CLI::ExistingFile);
  sph_cmd->add_option("--threads,-j", sph.threads,
                      "OpenMP threads (default: OMP_NUM_THREADS or all cores)")
      ->check(CLI::NonNegativeNumber);
  sph_cmd->add_option("--output,-o", sph.output_dir,
                      "Folder for the snapshots (default: the current directory)");
  sph_cmd->add_option("--tables", sph.tables, "Folder holding the EoS tables")
      ->check(CLI::ExistingDirectory);
  sph_cmd->add_flag("--quiet,-q", sph.quiet, "No progress lines, only the summary");
  sph_cmd->add_flag("--no-snapshots", sph.no_snapshots, "Do not write snapshots");
  sph_cmd->add_flag("--restart", sph.restart,
                    "Continue the run from its checkpoint (Restarts:subdir/basename.rst below "
                    "--output)");
  sph_cmd->add_option("--demo", sph.demo,
                      "Run a built-in demo instead of a parameter file: sod (SWIFT's Sod "
                      "shock tube; the default without a file)");
  sph_cmd->add_option("--demo-resolution", sph.demo_resolution,
                      "Built-in demo: left-state particles per unit length (3D default 32, "
                      "1D 400)")
      ->check(CLI::PositiveNumber);

  eoskit::cli::StressOptions stress;
  auto *stress_cmd = app.add_subcommand(
      "stress",
      "Sweep and fuzz every function of every material; print NaN/inf/c_s/P/monotonicity "
      "counts, jumps at branch boundaries and table edges, and round-trip errors; exit 1 on "
      "any policy violation (doc/stress.md)");
  stress_cmd->add_flag("--long", stress.long_mode, "Full run: >= 1e7 random points per family");
  stress_cmd->add_option("--params", stress.params, "SWIFT-style YAML parameter file")
      ->check(CLI::ExistingFile);
  stress_cmd->add_option("--tables", stress.tables, "Folder holding the EoS tables")
      ->check(CLI::ExistingDirectory);
  stress_cmd->add_option("--materials", stress.materials,
                         "MaterialIDs, e.g. 100,101,300-303 (default: every material that loads)");
  stress_cmd->add_option("--seed", stress.seed, "Seed of the random points (default 1)");
  stress_cmd->add_option("--threads,-j", stress.threads, "Threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);

  eoskit::cli::PlanetCliOptions planet;
  std::string planet_file;
  auto *planet_cmd = app.add_subcommand(
      "planet",
      "Make a planet from a YAML file: its hydrostatic profile (TSV), a plot (PNG) and "
      "SWIFT initial conditions, or the initial conditions of a two-body impact "
      "(doc/planets.md; planetary build)");
  planet_cmd->add_option("file", planet_file, "planet or impact file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  planet_cmd->add_option("--output,-o", planet.output_dir,
                         "Folder for every output (default: the current directory)");
  planet_cmd->add_option("--tables", planet.tables, "Folder holding the EoS tables")
      ->check(CLI::ExistingDirectory);
  planet_cmd->add_option("--particles,-n", planet.particles,
                         "Number of particles (overrides Particles:number / Impact:number; "
                         "0: none)")
      ->check(CLI::NonNegativeNumber);
  planet_cmd->add_flag("--check", planet.check,
                       "Report the SPH density error of the particles against the profile");
  planet_cmd->add_option("--check-particles", planet.check_particles,
                         "Report the SPH density error of the particles of this IC file "
                         "(e.g. from WoMa/SEAGen) against the planet's profile")
      ->check(CLI::ExistingFile);
  planet_cmd->add_flag("--no-plot", planet.no_plot, "Do not make the PNG plot");
  planet_cmd->add_option("--threads,-j", planet.threads,
                         "OpenMP threads of the density check (default: all cores)")
      ->check(CLI::NonNegativeNumber);

  CLI11_PARSE(app, argc, argv);

  int status = 2;
  if (*info_cmd) status = eoskit::cli::run_info(std::cout, std::cerr, info);
  if (*materials_cmd)
    status = eoskit::cli::run_materials(std::cout, materials_list
                                                       ? eoskit::cli::MaterialsFormat::list
                                                       : eoskit::cli::MaterialsFormat::markdown);
  if (*eval_cmd) status = eoskit::cli::run_eval(std::cin, std::cout, std::cerr, eval);
  if (*stress_cmd) status = eoskit::cli::run_stress(stress, std::cout, std::cerr);
  if (*sph_cmd) status = eoskit::cli::run_sph(sph_params, sph, std::cout, std::cerr);
  if (*planet_cmd) status = eoskit::cli::run_planet(planet_file, planet, std::cout, std::cerr);
  return finish_stdout(status);
}
