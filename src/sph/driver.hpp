/* eoskit SPH: the time integration loop.
 *
 * Kick-drift-kick leapfrog with one global time step: dt = min over the
 * particles of 2 CFL kernel_gamma h_i / v_sig_i (SWIFT's CFL condition),
 * limited to dt_max and shortened to land on snapshot times and t_end; a CFL
 * step below dt_min stops the run naming the particle and what sets its
 * signal velocity (SWIFT stops too).  Before the run, dt_min, dt_max and the
 * snapshot times are checked against the resolution of t (doubles near
 * |t|), so that t always advances and the first snapshot is found directly.
 * Internal energies may not drop by more than a factor 2 in one kick
 * (SWIFT's rule).  The state (rho, u, P, c, h, x, v) of every particle is
 * checked before the first density, after every drift and after every step: a
 * NaN or infinity stops the run with an eoskit::Error naming the step, the
 * particle (index, ID, MaterialID) and its state. */
#ifndef EOSKIT_SPH_DRIVER_HPP
#define EOSKIT_SPH_DRIVER_HPP

#include <functional>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "eos/parameters.hpp"
#include "eos/table_flags.hpp"
#include "eos/units.hpp"
#include "hydro.hpp"
#include "io/particles.hpp"

namespace eoskit::sph {

struct RunConfig {
  SphSettings sph;
  double h_min_ratio = 0.;   /* SPH:h_min_ratio: h_min = ratio x smallest initial h */
  double time_begin = 0.;    /* TimeIntegration:time_begin */
  double time_end = 0.;      /* TimeIntegration:time_end */
  double dt_min = 0.;        /* TimeIntegration:dt_min (0: 1e-10 of the run, at least the
                                resolution of t) */
  double dt_max = 0.;        /* TimeIntegration:dt_max (0: the whole run) */
  bool write_snapshots = true;
  std::string snapshot_basename = "snapshot"; /* Snapshots:basename */
  std::string snapshot_dir = ".";             /* output folder / Snapshots:subdir */
  double snapshot_first = 0.;                 /* Snapshots:time_first */
  double snapshot_delta = 0.;                 /* Snapshots:delta_time (0: the whole run) */
  bool quiet = false;                         /* no progress lines */
  double progress_interval = 1.;              /* seconds between progress lines */
  long max_steps = 0;                         /* 0: unlimited */
};

/* Reads SPH:, TimeIntegration: and Snapshots: (keys absent from the file keep
 * the values already in `defaults`; a present but invalid key is an error). */
RunConfig run_config_from_parameters(const Parameters &params, RunConfig defaults);

/* The keys run_config_from_parameters reads, by section (SPH,
 * TimeIntegration, Snapshots). */
const std::vector<std::pair<std::string, std::vector<std::string>>> &run_config_keys();

/* SPH:kernel ("wendland_C2" or "cubic_spline"). */
KernelType kernel_from_parameters(const Parameters &params, KernelType fallback);

struct RunSummary {
  long steps = 0;
  size_t particles = 0;
  double time_end = 0.;
  double wall_seconds = 0.;        /* the integration loop (incl. first force) */
  double updates_per_second = 0.;  /* particles x force evaluations / wall */
  double energy_begin = 0., energy_end = 0.;
  double energy_error = 0.;        /* |E_end - E_begin| / |E_begin| (kinetic + internal) */
  double eos_seconds = 0.;         /* P, c_s evaluation inside the steps */
  double eos_fraction = 0.;        /* eos_seconds / wall_seconds */
  double snapshot_seconds = 0.;
  int snapshots_written = 0;
  double mean_neighbours = 0.;
  double mean_h_iterations = 0.;
  int threads = 1;
  /* Particle states outside their materials' tables, counted at every
   * snapshot and at the end (flag_out_of_table). */
  OutOfTableCounts out_of_table;
};

/* Called with the path and the particles (P, s, T, rho, h filled) for each
 * snapshot; the default writes an HDF5 snapshot with io::write_snapshot. */
using SnapshotWriter = std::function<void(const std::string &path, const io::ParticleSet &,
                                          const io::SimHeader &)>;

/* The out-of-table flags of every particle at density rho[i]
 * (gas_out_of_table_from_internal_energy) into p.table_flags, each state
 * counted into counts. */
void flag_out_of_table(io::ParticleSet &p, const std::vector<double> &rho,
                       OutOfTableCounts &counts);

/* Runs the particles from config.time_begin to config.time_end.  On return
 * the particles hold the final state (x, v, u, h, rho; P, s, T).  Progress
 * lines go to `progress` (unless quiet). */
RunSummary run(io::ParticleSet &particles, io::SimHeader &header, const RunConfig &config,
               std::ostream &progress, const SnapshotWriter &writer);

/* Total kinetic + internal energy. */
double total_energy(const io::ParticleSet &p);

/* Throws eoskit::Error (EOS_EDOM) naming the first particle with a NaN or
 * infinite rho, u, P, c_s, h, x or v.  `where` says when ("step 12, t = 0.1").
 * Fields not computed yet (f empty, before the first density) are skipped. */
void check_finite(const io::ParticleSet &p, const HydroFields &f, const std::string &where);

/* Prints the summary block. */
void print_summary(std::ostream &out, const RunSummary &s);

}  // namespace eoskit::sph

#endif /* EOSKIT_SPH_DRIVER_HPP */
